// Airfoil coordinate files (Selig, Lednicer), inline coordinates and the NACA 4-digit generator.
#include "cbm/cbm/airfoil.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "cbm/error.hpp"

namespace cbm::section {
namespace {
// Airfoil coordinates closer than this [normalised chord] are one point repeated (files repeat the
// leading or trailing-edge point; real neighbours are 1e-4 apart at least) [-].
constexpr double kRepeatedPoint = 1e-12;

struct NumberLine {
  int line = 0;  // 1-based line number in the file
  double a = 0.0, b = 0.0;
};

bool parse_pair(const std::string& text, double& a, double& b) {
  std::istringstream in(text);
  if (!(in >> a >> b)) return false;
  std::string rest;
  return !(in >> rest) && std::isfinite(a) && std::isfinite(b);
}

// Drops exact consecutive repeats (some files repeat the leading-edge point) and checks the result.
Airfoil finish(Airfoil af, const std::string& source) {
  std::vector<Eigen::Vector2d> clean;
  for (const auto& p : af.points)
    if (clean.empty() || (p - clean.back()).norm() > kRepeatedPoint) clean.push_back(p);  // a repeated point
  // Three points already make a closed outline (corners are kept, FORMATS.md section 1): a box
  // given as its four corners is a valid section.
  if (clean.size() < 3) throw InputError(source, "airfoil", "fewer than 3 distinct coordinate points");
  for (const auto& p : clean)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) throw InputError(source, "airfoil", "coordinate is not a finite number");
  // Selig order runs TE -> suction side -> LE -> pressure side: the points start and end near x = 1
  // and the suction side lies above the pressure side.
  double xmin = clean.front().x(), xmax = clean.front().x();
  for (const auto& p : clean) xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x());
  const double span = xmax - xmin;
  if (span <= 0.0) throw InputError(source, "airfoil", "all points have the same x");
  if (clean.front().x() < xmax - 0.05 * span || clean.back().x() < xmax - 0.05 * span)
    throw InputError(source, "airfoil",
                     "points must start and end at the trailing edge (Selig order: TE, suction side, LE, pressure side)");
  af.points = std::move(clean);
  return af;
}

}  // namespace

Airfoil parse_airfoil(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  std::vector<NumberLine> numbers;
  std::vector<int> blank_after;  // index into numbers where a blank line separates blocks
  Airfoil af;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const bool blank = line.find_first_not_of(" \t") == std::string::npos;
    if (blank) {
      blank_after.push_back(static_cast<int>(numbers.size()));
      continue;
    }
    NumberLine nl;
    nl.line = lineno;
    if (parse_pair(line, nl.a, nl.b)) {
      numbers.push_back(nl);
    } else if (numbers.empty() && af.name.empty()) {
      af.name = line.substr(line.find_first_not_of(" \t"));
    } else {
      throw InputError(source, "line " + std::to_string(lineno), "expected two numbers 'x y', got '" + line + "'");
    }
  }
  if (numbers.empty()) throw InputError(source, "airfoil", "no coordinates");
  // Lednicer: the first pair gives the point counts of the upper and lower surfaces (both > 1),
  // then the upper surface LE -> TE and the lower surface LE -> TE.
  if (numbers[0].a > 1.5 && numbers[0].b > 1.5) {
    const auto nu = static_cast<std::size_t>(std::lround(numbers[0].a));
    const auto nl = static_cast<std::size_t>(std::lround(numbers[0].b));
    if (numbers.size() != 1 + nu + nl)
      throw InputError(source, "Lednicer header (line " + std::to_string(numbers[0].line) + ")",
                       "announces " + std::to_string(nu) + " + " + std::to_string(nl) + " points, file has " +
                           std::to_string(numbers.size() - 1));
    for (std::size_t i = nu; i >= 1; --i) af.points.emplace_back(numbers[i].a, numbers[i].b);
    for (std::size_t i = 1 + nu; i < numbers.size(); ++i) af.points.emplace_back(numbers[i].a, numbers[i].b);
  } else {
    for (const auto& n : numbers) af.points.emplace_back(n.a, n.b);
  }
  if (af.name.empty()) af.name = source;
  return finish(std::move(af), source);
}

Airfoil read_airfoil(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(path, "airfoil", "cannot open file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_airfoil(ss.str(), path);
}

Airfoil make_airfoil(const std::string& name, const std::vector<double>& x, const std::vector<double>& y,
                     const std::string& source) {
  if (x.size() != y.size()) throw InputError(source, "airfoil " + name, "x and y have different lengths");
  Airfoil af;
  af.name = name;
  for (std::size_t i = 0; i < x.size(); ++i) af.points.emplace_back(x[i], y[i]);
  return finish(std::move(af), source);
}

Airfoil naca4(const std::string& digits, int n_per_side) {
  if (digits.size() != 4 || digits.find_first_not_of("0123456789") != std::string::npos)
    throw InputError("naca4", digits, "expected four digits");
  if (n_per_side < 4) throw InputError("naca4", digits, "need at least 4 points per side");
  const double m = (digits[0] - '0') / 100.0;
  const double p = (digits[1] - '0') / 10.0;
  const double t = std::stoi(digits.substr(2)) / 100.0;
  if (t <= 0.0) throw InputError("naca4", digits, "zero thickness");
  // Camber needs its chordwise position: "2012" puts the maximum camber at the leading edge.
  if (m > 0.0 && p <= 0.0) throw InputError("naca4", digits, "camber without its position (second digit 0)");
  auto surface = [&](double x, int side) -> Eigen::Vector2d {
    // Closed trailing edge: last thickness coefficient -0.1036 instead of -0.1015.
    const double yt =
        5.0 * t * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
    double yc = 0.0, dyc = 0.0;
    if (m > 0.0 && p > 0.0) {
      if (x < p) {
        yc = m / (p * p) * (2 * p * x - x * x);
        dyc = 2 * m / (p * p) * (p - x);
      } else {
        yc = m / ((1 - p) * (1 - p)) * (1 - 2 * p + 2 * p * x - x * x);
        dyc = 2 * m / ((1 - p) * (1 - p)) * (p - x);
      }
    }
    const double th = std::atan(dyc);
    return {x - side * yt * std::sin(th), yc + side * yt * std::cos(th)};
  };
  Airfoil af;
  af.name = "NACA " + digits;
  for (int i = n_per_side; i >= 0; --i) {
    const double x = 0.5 * (1.0 - std::cos(std::numbers::pi * i / n_per_side));
    af.points.push_back(surface(x, +1));
  }
  for (int i = 1; i <= n_per_side; ++i) {
    const double x = 0.5 * (1.0 - std::cos(std::numbers::pi * i / n_per_side));
    af.points.push_back(surface(x, -1));
  }
  // Exactly closed trailing edge: the last point equals the first one; drop the duplicate.
  af.points.pop_back();
  af.points.push_back(af.points.front());
  return af;
}

}  // namespace cbm::section
