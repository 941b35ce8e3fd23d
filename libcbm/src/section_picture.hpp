#pragma once
// Private: what the section picture (section_svg.cpp) and the strength picture (strength_svg.cpp)
// draw alike, on the toolkit's one SVG writer: the page frame of a section (x3 up on the page, so
// text is never mirrored), the mesh defined once and shown twice (whole and enlarged), its outline
// and webs, scale bars.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cbm/cbm/section_builder.hpp"
#include "cbm/core/svg.hpp"

namespace cbm::section::detail {

/// Page coordinates of a section: x2 to the right, x3 up, `scale` pixels per metre.
struct SectionFrame {
  Eigen::Vector2d lo, hi;  // bounding box of the mesh and the outer curve [m]
  double margin = 0.0;     // left edge of the drawing [px]
  double top = 0.0;        // top edge of the drawing [px]
  double scale = 1.0;      // [px/m]
  double X(double x2) const { return margin + (x2 - lo.x()) * scale; }
  double Y(double x3) const { return top + (hi.y() - x3) * scale; }
  double width() const { return (hi.x() - lo.x()) * scale; }   // [px]
  double height() const { return (hi.y() - lo.y()) * scale; }  // [px]
};

/// The frame that fits the section's width into width_px less a margin on both sides.
SectionFrame section_frame(const SectionModel& model, double width_px, double margin, double top);

/// The elements (their corners) filled by fill(e), in a group that draws their edges `mesh_px` wide
/// (0: no edges) in #222 at `mesh_opacity`.
void draw_elements(plot::Svg& svg, const SectionMesh& mesh, const SectionFrame& f,
                   const std::function<std::string(std::size_t)>& fill, double mesh_px, double mesh_opacity);
/// The outer curve as a closed black line; fixed_width keeps it thin in the enlarged copy.
void draw_outline(plot::Svg& svg, const SectionModel& model, const SectionFrame& f, double width, bool fixed_width);
/// The webs as dashed black lines.
void draw_webs(plot::Svg& svg, const SectionModel& model, const SectionFrame& f, double width, bool fixed_width);

/// The definitions `ids`, clipped to `clip`, drawn k times larger with the page point (x0, y0) at
/// (ox, oy): an enlarged detail of the drawing. `k_text` is the enlargement k as written.
void draw_enlarged(plot::Svg& svg, const std::vector<std::string>& ids, const std::string& clip, double x0, double y0,
                   const std::string& k_text, double ox, double oy);

/// A horizontal scale bar of `px` pixels from (x, y) with its label to the right.
void scale_bar(plot::Svg& svg, double x, double y, double px, const std::string& label);

/// 1, 2 or 5 times a power of ten, at most `target` (a scale bar's length).
double nice_length(double target);
/// A length for a scale bar: "0.50 m", "20 mm", "0.5 mm".
std::string length_label(double metres);

}  // namespace cbm::section::detail
