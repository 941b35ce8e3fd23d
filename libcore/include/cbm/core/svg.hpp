#pragma once
// The toolkit's one SVG writer for plots and pictures (section and strength pictures, fan plots,
// response, aeroelastic, airframe and Monte-Carlo pictures): an axes box mapping data to pixels,
// lines, polygons, text, ticks, and the groups, definitions and clips of pictures that draw one
// thing twice (a section and its enlarged detail). Offers: Svg (the canvas), Axes, AxesStyle,
// Paint, TextStyle, Group, ticks(), tick_label(), padded(), escape().
#include <sstream>
#include <string>
#include <vector>

namespace cbm::plot {

/// Text options beyond position and content.
struct TextStyle {
  int size = 12;                 // [px]
  std::string anchor = "start";  // start | middle | end
  std::string colour = "#000";
  double rotate = 0.0;  // [deg], about the anchor point
  bool bold = false;
  bool halo = false;  // white outline, so a label stays legible over lines
};

/// Fill and outline of a shape. Colours are SVG colours; "none" draws nothing.
struct Paint {
  std::string fill = "none";
  std::string stroke = "none";  // for a polygon or line, "" gives none (the enclosing group's applies)
  double fill_opacity = 1.0;    // [-]
  double stroke_width = 1.0;    // [px]
  std::string dash = "";        // stroke-dasharray, e.g. "4,3"; "" solid
  bool fixed_width = false;     // the stroke keeps its width in an enlarged copy (non-scaling-stroke)
};

/// A group's attributes; empty ones are left out (the group then inherits them).
struct Group {
  std::string id = "";           // to be drawn again with Svg::use (inside defs)
  std::string stroke = "";       // for the shapes inside that give none
  double stroke_width = -1.0;    // [px]; < 0: none given
  double stroke_opacity = -1.0;  // [-]; < 0: none given
  bool round_joins = false;
  std::string transform = "";  // an SVG transform list, e.g. "translate(10,20) scale(2)"
  std::string clip = "";       // id of a clip path (Svg::clip_rect)
};

struct Axes {
  double x0, y0, w, h;            // pixel box
  double xmin, xmax, ymin, ymax;  // data range
  /// Pixel x of data x (linear over the box) [px].
  double px(double x) const { return x0 + (x - xmin) / (xmax - xmin) * w; }
  /// Pixel y of data y, upward in the data, downward on the page [px].
  double py(double y) const { return y0 + h - (y - ymin) / (ymax - ymin) * h; }
};

/// Text as SVG character data: & < > " ' escaped (rotor names and labels are user text).
std::string escape(const std::string& s);

/// "Nice" tick values covering [lo, hi]: multiples of 1, 2, 2.5 or 5 times a power of ten, about
/// `target` intervals.
std::vector<double> ticks(double lo, double hi, int target = 6);
/// A tick value as text: 1.2e+07 style for large or small magnitudes, plain (6 digits) otherwise.
std::string tick_label(double v);
/// [lo, hi] widened by `margin` of its span on each side (a degenerate range around its value).
std::pair<double, double> padded(double lo, double hi, double margin = 0.05);

/// The look of an axes box. The default is that of the toolkit's full-size plots; compact() that of
/// small panels in a grid (the Monte-Carlo pictures): smaller grey tick labels in short numbers,
/// a grey frame on a white panel.
struct AxesStyle {
  int x_ticks = 6, y_ticks = 6;  // about how many intervals
  bool x_tick_labels = true;     // false for a panel stacked above another on the same x axis
  int tick_size = 11;            // [px]
  std::string tick_colour = "#000";
  bool short_numbers = false;  // tick_label() instead of {:g}
  std::string grid = "#e0e0e0", frame = "#000", background = "none";
  int xlabel_size = 13, ylabel_size = 12;                                            // [px]
  double xtick_dy = 16, ytick_dx = 6, ytick_dy = 4, xlabel_dy = 34, ylabel_dx = 42;  // offsets from the box [px]
  /// The compact style with about x_ticks and y_ticks intervals.
  static AxesStyle compact(int x_ticks, int y_ticks);
};

class Svg {
 public:
  Svg(double width, double height);
  /// A line from (x1, y1) to (x2, y2) [px] in `colour`, `width` [px] wide; `dash`: stroke-dasharray, "" solid.
  void line(double x1, double y1, double x2, double y2, const std::string& colour, double width = 1.0,
            const std::string& dash = "");
  /// A line with paint.stroke, stroke_width, dash and fixed_width (no stroke attributes when
  /// paint.stroke is "": the enclosing group's apply).
  void line(double x1, double y1, double x2, double y2, const Paint& paint);
  void polyline(const std::vector<std::pair<double, double>>& pts, const std::string& colour, double width = 1.5,
                const std::string& dash = "");
  void circle(double x, double y, double r, const std::string& colour);
  void text(double x, double y, const std::string& s, int size = 12, const std::string& anchor = "start",
            const std::string& colour = "#000", double rotate = 0.0);
  void text(double x, double y, const std::string& s, const TextStyle& style);  // s is plain text (escaped here)
  void rect(double x, double y, double w, double h, const std::string& stroke, const std::string& fill = "none");
  /// A rectangle; a negative width or height draws nothing (clamped to 0).
  void rect(double x, double y, double w, double h, const Paint& paint);
  /// Closed, filled polygon (disk plots); stroke "none" draws no outline.
  void polygon(const std::vector<std::pair<double, double>>& pts, const std::string& fill, const std::string& stroke = "none");
  /// A polygon with a paint; fewer than three points draw nothing. With an empty paint.stroke no
  /// stroke is given (the enclosing group's applies).
  void polygon(const std::vector<std::pair<double, double>>& pts, const Paint& paint);
  /// A circle; its stroke drawn when paint.stroke is not "none".
  void circle(double x, double y, double r, const Paint& paint);
  /// A cross of half-size r at (x, y) (a marker) [px].
  void cross(double x, double y, double r, const std::string& colour, double width);
  /// Frame, grid, ticks and axis labels; y_ticks: about how many y ticks; x_tick_labels false for a
  /// panel stacked above another on the same x axis.
  void axes(const Axes& a, const std::string& xlabel, const std::string& ylabel, int y_ticks = 6, bool x_tick_labels = true);
  void axes(const Axes& a, const std::string& xlabel, const std::string& ylabel, const AxesStyle& style);
  void clip_begin(const Axes& a);
  void clip_end();
  /// Groups, definitions drawn later with use(id), and named clip rectangles (the section pictures
  /// draw the mesh once and show it twice, whole and enlarged).
  void group_begin(const Group& g);
  void group_end();
  void defs_begin();
  void defs_end();
  void clip_rect(const std::string& id, double x, double y, double w, double h);
  void use(const std::string& id);
  /// A <title> (the picture's name, shown by viewers).
  void title(const std::string& s);
  std::string str() const;

 private:
  std::ostringstream body_;
  double width_, height_;
  int clips_ = 0;
};

}  // namespace cbm::plot
