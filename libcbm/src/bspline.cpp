// The only translation unit that includes OpenCASCADE (compile time, and OCC stays private).
#include "bspline.hpp"

#include <string>

#include <Geom2dAPI_Interpolate.hxx>
#include <Geom2d_BSplineCurve.hxx>
#include <Standard_Failure.hxx>
#include <TColgp_HArray1OfPnt2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Vec2d.hxx>

#include "cbm/error.hpp"

namespace cbm::section::detail {
namespace {
// OpenCASCADE's confusion tolerance for the interpolation points: points closer than this are
// coincident (it rejects them); far below any airfoil point spacing [m].
constexpr double kCoincidentPoints = 1e-12;
}  // namespace

struct BSpline2d::Impl {
  Handle(Geom2d_BSplineCurve) curve;
};

BSpline2d::BSpline2d(const std::vector<Eigen::Vector2d>& points, const std::string& source, bool periodic) {
  if (points.size() < 3) throw InputError(source, "outer curve", "fewer than 3 points");
  Handle(TColgp_HArray1OfPnt2d) pts = new TColgp_HArray1OfPnt2d(1, static_cast<int>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) pts->SetValue(static_cast<int>(i) + 1, gp_Pnt2d(points[i].x(), points[i].y()));
  auto impl = std::make_shared<Impl>();
  try {
    // Chord-length parametrisation (OCC default); tolerance only rejects coincident points.
    Geom2dAPI_Interpolate interp(pts, periodic ? Standard_True : Standard_False, kCoincidentPoints);
    interp.Perform();
    if (!interp.IsDone()) throw InputError(source, "outer curve", "B-spline interpolation failed");
    impl->curve = interp.Curve();
  } catch (const Standard_Failure& f) {
    throw InputError(source, "outer curve",
                     std::string("B-spline interpolation failed (repeated points?): ") + f.GetMessageString());
  }
  impl_ = impl;
}

double BSpline2d::first() const { return impl_->curve->FirstParameter(); }
double BSpline2d::last() const { return impl_->curve->LastParameter(); }

Eigen::Vector2d BSpline2d::value(double u) const {
  const gp_Pnt2d p = impl_->curve->Value(u);
  return {p.X(), p.Y()};
}

Eigen::Vector2d BSpline2d::derivative(double u) const {
  gp_Pnt2d p;
  gp_Vec2d v;
  impl_->curve->D1(u, p, v);
  return {v.X(), v.Y()};
}

}  // namespace cbm::section::detail
