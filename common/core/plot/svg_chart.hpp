#pragma once
// Dependency-free SVG line charts for MSCR-against-time curves and experiment
// figures. Output is deterministic (same chart -> byte-identical SVG) so that
// figures can be diffed and checked in.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace covernet::core {

// step holds each y until the next x (a counter that jumps when a report
// arrives); straight joins the points directly.
enum class Interpolation { straight, step };

// An unset end fits the data: rounded out to the next tick, or, when a series
// draws markers or error bars, widened by 4% so that none sits on the frame.
struct AxisRange {
  std::optional<double> min;
  std::optional<double> max;
};

// A vertical bar from low to high (absolute y values, not offsets), so it can
// show a standard deviation, a confidence interval or a min/max alike.
struct ErrorBar {
  double low = 0.0;
  double high = 0.0;
};

struct Series {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
  Interpolation interpolation = Interpolation::straight;
  std::string colour;  // any SVG colour; empty picks the palette entry for its index
  std::string dash;    // SVG stroke-dasharray such as "6 3"; empty is solid
  bool line = true;    // false with markers gives a scatter plot
  bool markers = false;
  std::vector<ErrorBar> errors;  // empty, or one per point
};

struct ReferenceLine {
  double y = 0.0;
  std::string label;  // drawn at the right end; may be empty
  std::string colour = "#8c8c8c";
  std::string dash = "5 4";
};

enum class LegendPosition { none, top_left, top_right, bottom_left, bottom_right };

struct LineChart {
  std::string title;
  std::string x_label;
  std::string y_label;
  AxisRange x_range;
  AxisRange y_range;
  std::vector<Series> series;
  std::vector<ReferenceLine> reference_lines;
  LegendPosition legend = LegendPosition::bottom_right;
  int width = 800;
  int height = 500;

  // The reference stays valid until the next series is added.
  Series& add_series(std::string name, std::vector<double> x, std::vector<double> y,
                     Interpolation interpolation = Interpolation::straight);
  void add_reference_line(double y, std::string label = {});

  // Standalone SVG document. Throws std::invalid_argument if a series' x, y
  // and errors differ in length, a fixed range is empty or not finite, or the
  // size is too small to hold the plot. Non-finite points are skipped.
  std::string to_svg() const;
  // Writes to_svg() to path; throws std::runtime_error if that fails.
  void save_svg(const std::string& path) const;
};

// Colour-blind-friendly default colours (Tableau 10), used in order.
const std::vector<std::string>& chart_palette();

// A tick spacing of 1, 2 or 5 x 10^k giving at most about target intervals
// over [lo, hi]. Requires finite lo < hi and target >= 1.
double nice_tick_step(double lo, double hi, int target = 5);
// The multiples of nice_tick_step(lo, hi, target) inside [lo, hi], ascending;
// the ends count as inside within rounding error.
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

// Indices of the points a polyline through (x, y) needs to look the same:
// always the first and last; for step, every point whose y differs from the
// previous point's; for straight, every point not exactly collinear with (and
// between) its kept predecessor and its successor, which among other things
// collapses runs of equal y. Exact comparisons: callers round first.
std::vector<std::size_t> essential_points(const std::vector<double>& x, const std::vector<double>& y,
                                          Interpolation interpolation);

}  // namespace covernet::core
