#include "core/plot/svg_chart.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/io/atomic_file.hpp"
#include "core/io/xml_escape.hpp"

namespace covernet::core {

namespace {

constexpr const char* kFont = "system-ui, -apple-system, 'Segoe UI', Roboto, Helvetica, Arial, sans-serif";
constexpr double kTickFont = 11.0;
constexpr double kLegendFont = 12.0;
// Pixel coordinates are rounded to hundredths and clamped so that the exact
// collinearity test in essential_points works on integers well below 2^53;
// a point this far outside the plot is clipped anyway.
constexpr double kMaxCentipixels = 1e7;

// 1, 2 or 5 x 10^exponent, kept symbolic so tick values k * step can be
// computed as correctly rounded decimals (0.3, not 0.30000000000000004).
struct TickStep {
  int mantissa = 1;
  int exponent = 0;
  double value() const { return multiple(1); }
  double multiple(long long k) const {
    const double scaled = static_cast<double>(k) * mantissa;
    return exponent >= 0 ? scaled * std::pow(10.0, exponent) : scaled / std::pow(10.0, -exponent);
  }
};

TickStep choose_step(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi) || target < 1) {
    throw std::invalid_argument("svg chart: ticks need finite lo < hi and target >= 1");
  }
  const double raw = (hi - lo) / target;
  int exponent = static_cast<int>(std::floor(std::log10(raw)));
  const double normalised = raw / std::pow(10.0, exponent);
  // The slack keeps 0.2 from becoming 5 because log10 rounded it to 2.0000000001.
  constexpr double slack = 1.0 + 1e-9;
  int mantissa = 10;
  for (int m : {1, 2, 5}) {
    if (normalised <= m * slack) {
      mantissa = m;
      break;
    }
  }
  if (mantissa == 10) {
    mantissa = 1;
    ++exponent;
  }
  return {mantissa, exponent};
}

std::vector<double> ticks_with(double lo, double hi, TickStep step) {
  const double s = step.value();
  const double eps = 1e-9;
  const auto first = static_cast<long long>(std::ceil(lo / s - eps));
  const auto last = static_cast<long long>(std::floor(hi / s + eps));
  std::vector<double> ticks;
  for (long long k = first; k <= last; ++k) ticks.push_back(step.multiple(k));
  return ticks;
}

std::string chars(double v, std::chars_format format, int precision) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, v, format, precision);
  return std::string(buf, result.ptr);
}

std::string shortest(double v) {
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

// Every label on an axis gets the step's decimals (0.0, 0.2, ..., 1.0).
std::string tick_label(double v, TickStep step) {
  if (v == 0.0) v = 0.0;  // no "-0"
  if (std::abs(v) >= 1e6 || step.exponent < -6) return shortest(v);
  return chars(v, std::chars_format::fixed, std::max(0, -step.exponent));
}

// Centipixels to "12.3": exact, locale-free, no trailing zeros.
std::string centi(long long c) {
  std::string out = c < 0 ? "-" : "";
  const unsigned long long a =
      c < 0 ? static_cast<unsigned long long>(-c) : static_cast<unsigned long long>(c);
  out += std::to_string(a / 100);
  const unsigned long long frac = a % 100;
  if (frac != 0) {
    out += '.';
    out += static_cast<char>('0' + frac / 10);
    if (frac % 10 != 0) out += static_cast<char>('0' + frac % 10);
  }
  return out == "-0" ? "0" : out;
}

long long to_centi(double px) {
  return std::llround(std::clamp(px * 100.0, -kMaxCentipixels, kMaxCentipixels));
}

std::string num(double px) { return centi(to_centi(px)); }

// Rough text width for layout; SVG cannot measure text, so the legend box and
// margins use an average glyph width, counting UTF-8 code points.
double text_width(const std::string& s, double font_size) {
  std::size_t glyphs = 0;
  for (unsigned char c : s) glyphs += (c & 0xC0) != 0x80 ? 1 : 0;
  return 0.58 * font_size * static_cast<double>(glyphs);
}

struct Axis {
  double lo = 0.0;
  double hi = 1.0;
  TickStep step;
  std::vector<double> ticks;
};

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};

// Free ends are rounded out to the next tick, which suits lines; markers and
// error bars would sit on the frame there, so they get a small margin instead.
Axis resolve_axis(const AxisRange& range, Extent data, int target, bool margin, const char* name) {
  for (const std::optional<double>& end : {range.min, range.max}) {
    if (end && !std::isfinite(*end)) {
      throw std::invalid_argument(std::string("svg chart: ") + name + " range must be finite");
    }
  }
  if (range.min && range.max && !(*range.min < *range.max)) {
    throw std::invalid_argument(std::string("svg chart: ") + name + " range needs min < max");
  }
  if (data.empty()) data = {0.0, 1.0};
  double lo = range.min.value_or(data.lo);
  double hi = range.max.value_or(data.hi);
  if (!(lo < hi)) {
    // Flat data or data beyond a fixed end: open up the free end(s).
    const double pad = std::max(1.0, std::abs(range.min ? lo : hi) * 0.5);
    if (range.min) {
      hi = lo + pad;
    } else if (range.max) {
      lo = hi - pad;
    } else {
      lo -= pad / 2;
      hi += pad / 2;
    }
  }
  Axis axis;
  if (margin) {
    const double m = 0.04 * (hi - lo);
    if (!range.min) lo -= m;
    if (!range.max) hi += m;
    axis.step = choose_step(lo, hi, target);
  } else {
    axis.step = choose_step(lo, hi, target);
    const double s = axis.step.value();
    if (!range.min) lo = axis.step.multiple(static_cast<long long>(std::floor(lo / s + 1e-9)));
    if (!range.max) hi = axis.step.multiple(static_cast<long long>(std::ceil(hi / s - 1e-9)));
  }
  axis.lo = lo;
  axis.hi = hi;
  axis.ticks = ticks_with(lo, hi, axis.step);
  return axis;
}

struct Frame {
  double left, top, width, height;
  Axis x, y;
  double px(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * width; }
  double py(double v) const { return top + height - (v - y.lo) / (y.hi - y.lo) * height; }
};

std::string attr(const std::string& name, const std::string& value) {
  return " " + name + "=\"" + xml_escape(value) + "\"";
}

std::string series_colour(const Series& s, std::size_t index) {
  if (!s.colour.empty()) return s.colour;
  const auto& palette = chart_palette();
  return palette[index % palette.size()];
}

void check_series(const Series& s) {
  if (s.x.size() != s.y.size()) {
    throw std::invalid_argument("svg chart: series '" + s.name + "' has " + std::to_string(s.x.size()) +
                                " x values but " + std::to_string(s.y.size()) + " y values");
  }
  if (!s.errors.empty() && s.errors.size() != s.y.size()) {
    throw std::invalid_argument("svg chart: series '" + s.name + "' needs no error bars or one per point");
  }
}

// The series' finite points in centipixels, with their original indices.
struct PixelPoints {
  std::vector<double> x, y;
  std::vector<std::size_t> index;
};

PixelPoints to_pixels(const Series& s, const Frame& f) {
  PixelPoints p;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
    p.x.push_back(static_cast<double>(to_centi(f.px(s.x[i]))));
    p.y.push_back(static_cast<double>(to_centi(f.py(s.y[i]))));
    p.index.push_back(i);
  }
  return p;
}

std::string line_path(const PixelPoints& p, Interpolation interpolation) {
  const std::vector<std::size_t> keep = essential_points(p.x, p.y, interpolation);
  if (keep.empty()) return {};
  auto c = [](double v) { return centi(static_cast<long long>(v)); };
  std::string d = "M" + c(p.x[keep[0]]) + "," + c(p.y[keep[0]]);
  double last_y = p.y[keep[0]];
  for (std::size_t k = 1; k < keep.size(); ++k) {
    const std::size_t i = keep[k];
    if (interpolation == Interpolation::step) {
      d += "H" + c(p.x[i]);
      if (p.y[i] != last_y) d += "V" + c(p.y[i]);
    } else {
      d += (k == 1 ? "L" : " ") + c(p.x[i]) + "," + c(p.y[i]);
    }
    last_y = p.y[i];
  }
  return d;
}

}  // namespace

const std::vector<std::string>& chart_palette() {
  static const std::vector<std::string> palette = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f",
                                                   "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};
  return palette;
}

double nice_tick_step(double lo, double hi, int target) { return choose_step(lo, hi, target).value(); }

std::vector<double> nice_ticks(double lo, double hi, int target) {
  return ticks_with(lo, hi, choose_step(lo, hi, target));
}

std::vector<std::size_t> essential_points(const std::vector<double>& x, const std::vector<double>& y,
                                          Interpolation interpolation) {
  if (x.size() != y.size()) throw std::invalid_argument("essential_points: x and y differ in length");
  const std::size_t n = x.size();
  std::vector<std::size_t> keep;
  if (n == 0) return keep;
  if (interpolation == Interpolation::step) {
    for (std::size_t i = 0; i < n; ++i) {
      if (i == 0 || i + 1 == n || y[i] != y[i - 1]) keep.push_back(i);
    }
    return keep;
  }
  for (std::size_t i = 0; i < n; ++i) {
    // The last kept point is redundant when it lies on the segment from the
    // one before it to the new point, going the same way.
    while (keep.size() >= 2) {
      const std::size_t a = keep[keep.size() - 2];
      const std::size_t b = keep.back();
      const double abx = x[b] - x[a], aby = y[b] - y[a];
      const double bcx = x[i] - x[b], bcy = y[i] - y[b];
      if (abx * bcy - aby * bcx != 0.0 || abx * bcx + aby * bcy < 0.0) break;
      keep.pop_back();
    }
    keep.push_back(i);
  }
  return keep;
}

Series& LineChart::add_series(std::string name, std::vector<double> x, std::vector<double> y,
                              Interpolation interpolation) {
  Series s;
  s.name = std::move(name);
  s.x = std::move(x);
  s.y = std::move(y);
  s.interpolation = interpolation;
  series.push_back(std::move(s));
  return series.back();
}

void LineChart::add_reference_line(double value, std::string label) {
  ReferenceLine line;
  line.y = value;
  line.label = std::move(label);
  reference_lines.push_back(std::move(line));
}

std::string LineChart::to_svg() const {
  if (width < 200 || height < 150) {
    throw std::invalid_argument("svg chart: size must be at least 200 x 150");
  }
  Extent xs, ys;
  bool margin = false;
  for (const Series& s : series) {
    check_series(s);
    margin = margin || s.markers || !s.errors.empty();
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xs.add(s.x[i]);
      ys.add(s.y[i]);
      if (!s.errors.empty()) {
        ys.add(s.errors[i].low);
        ys.add(s.errors[i].high);
      }
    }
  }
  for (const ReferenceLine& r : reference_lines) ys.add(r.y);

  // Layout: the y ticks depend only on the height, the left margin on the y
  // tick labels, the x ticks on the remaining width.
  const double top = title.empty() ? 20.0 : 48.0;
  const double bottom = x_label.empty() ? 36.0 : 58.0;
  const double plot_h = height - top - bottom;
  Frame f{0, top, 0, plot_h, {}, {}};
  f.y = resolve_axis(y_range, ys, std::max(2, static_cast<int>(plot_h / 70)), margin, "y");
  double label_w = 0.0;
  for (double t : f.y.ticks) label_w = std::max(label_w, text_width(tick_label(t, f.y.step), kTickFont));
  f.left = std::ceil(label_w + 16.0 + (y_label.empty() ? 0.0 : 24.0));
  const double right = 24.0;
  f.width = width - f.left - right;
  if (f.width < 80 || plot_h < 60) throw std::invalid_argument("svg chart: too small for its labels");
  f.x = resolve_axis(x_range, xs, std::max(2, static_cast<int>(f.width / 110)), margin, "x");

  const double plot_right = f.left + f.width;
  const double plot_bottom = f.top + f.height;
  std::string o;
  o.reserve(8192);
  o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) + "\" height=\"" +
       std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) + " " + std::to_string(height) +
       "\"" + attr("font-family", kFont) + " font-size=\"12\">\n";
  o += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  o += "<defs><clipPath id=\"covernet-plot-area\"><rect x=\"" + num(f.left - 2) + "\" y=\"" + num(f.top - 2) +
       "\" width=\"" + num(f.width + 4) + "\" height=\"" + num(f.height + 4) + "\"/></clipPath></defs>\n";
  if (!title.empty()) {
    o += "<text x=\"" + num(f.left + f.width / 2) +
         "\" y=\"28\" text-anchor=\"middle\" font-size=\"16\" font-weight=\"600\" fill=\"#222222\">" +
         xml_escape(title) + "</text>\n";
  }

  // Grid and tick labels.
  o += "<g stroke=\"#e6e6e6\" stroke-width=\"1\" shape-rendering=\"crispEdges\">\n";
  for (double t : f.x.ticks) {
    o += "<line x1=\"" + num(f.px(t)) + "\" y1=\"" + num(f.top) + "\" x2=\"" + num(f.px(t)) + "\" y2=\"" +
         num(plot_bottom) + "\"/>\n";
  }
  for (double t : f.y.ticks) {
    o += "<line x1=\"" + num(f.left) + "\" y1=\"" + num(f.py(t)) + "\" x2=\"" + num(plot_right) + "\" y2=\"" +
         num(f.py(t)) + "\"/>\n";
  }
  o += "</g>\n";
  o += "<g stroke=\"#555555\" stroke-width=\"1\" shape-rendering=\"crispEdges\">\n";
  o += "<line x1=\"" + num(f.left) + "\" y1=\"" + num(plot_bottom) + "\" x2=\"" + num(plot_right) +
       "\" y2=\"" + num(plot_bottom) + "\"/>\n";
  o += "<line x1=\"" + num(f.left) + "\" y1=\"" + num(f.top) + "\" x2=\"" + num(f.left) + "\" y2=\"" +
       num(plot_bottom) + "\"/>\n";
  for (double t : f.x.ticks) {
    o += "<line x1=\"" + num(f.px(t)) + "\" y1=\"" + num(plot_bottom) + "\" x2=\"" + num(f.px(t)) +
         "\" y2=\"" + num(plot_bottom + 4) + "\"/>\n";
  }
  for (double t : f.y.ticks) {
    o += "<line x1=\"" + num(f.left - 4) + "\" y1=\"" + num(f.py(t)) + "\" x2=\"" + num(f.left) + "\" y2=\"" +
         num(f.py(t)) + "\"/>\n";
  }
  o += "</g>\n";
  o += "<g fill=\"#444444\" font-size=\"11\">\n";
  for (double t : f.x.ticks) {
    o += "<text x=\"" + num(f.px(t)) + "\" y=\"" + num(plot_bottom + 18) + "\" text-anchor=\"middle\">" +
         tick_label(t, f.x.step) + "</text>\n";
  }
  for (double t : f.y.ticks) {
    o += "<text x=\"" + num(f.left - 8) + "\" y=\"" + num(f.py(t)) + "\" dy=\"0.35em\" text-anchor=\"end\">" +
         tick_label(t, f.y.step) + "</text>\n";
  }
  o += "</g>\n";
  if (!x_label.empty()) {
    o += "<text x=\"" + num(f.left + f.width / 2) + "\" y=\"" + num(plot_bottom + 42) +
         "\" text-anchor=\"middle\" font-size=\"13\" fill=\"#333333\">" + xml_escape(x_label) + "</text>\n";
  }
  if (!y_label.empty()) {
    const std::string cy = num(f.top + f.height / 2);
    o += "<text transform=\"translate(18," + cy +
         ") rotate(-90)\" text-anchor=\"middle\" "
         "font-size=\"13\" fill=\"#333333\">" +
         xml_escape(y_label) + "</text>\n";
  }

  // Reference lines sit under the data.
  for (const ReferenceLine& r : reference_lines) {
    if (!std::isfinite(r.y) || r.y < f.y.lo || r.y > f.y.hi) continue;
    const std::string y = num(f.py(r.y));
    o += "<line x1=\"" + num(f.left) + "\" y1=\"" + y + "\" x2=\"" + num(plot_right) + "\" y2=\"" + y + "\"" +
         attr("stroke", r.colour) + " stroke-width=\"1\"" +
         (r.dash.empty() ? std::string() : attr("stroke-dasharray", r.dash)) + "/>\n";
    if (!r.label.empty()) {
      o += "<text x=\"" + num(plot_right - 6) + "\" y=\"" + num(f.py(r.y) - 4) +
           "\" text-anchor=\"end\" font-size=\"11\"" + attr("fill", r.colour) + ">" + xml_escape(r.label) +
           "</text>\n";
    }
  }

  o += "<g clip-path=\"url(#covernet-plot-area)\">\n";
  for (std::size_t si = 0; si < series.size(); ++si) {
    const Series& s = series[si];
    const std::string colour = series_colour(s, si);
    const PixelPoints p = to_pixels(s, f);
    if (s.line && !p.x.empty()) {
      o += "<path" + attr("d", line_path(p, s.interpolation)) + " fill=\"none\"" + attr("stroke", colour) +
           " stroke-width=\"2\" stroke-linejoin=\"round\"" +
           (s.dash.empty() ? std::string() : attr("stroke-dasharray", s.dash)) + "/>\n";
    }
    if (!s.errors.empty() && !p.x.empty()) {
      std::string d;
      for (std::size_t k = 0; k < p.x.size(); ++k) {
        const ErrorBar& e = s.errors[p.index[k]];
        if (!std::isfinite(e.low) || !std::isfinite(e.high)) continue;
        const long long x = static_cast<long long>(p.x[k]);
        const long long lo = to_centi(f.py(e.low));
        const long long hi = to_centi(f.py(e.high));
        d += "M" + centi(x) + "," + centi(lo) + "V" + centi(hi) + "M" + centi(x - 300) + "," + centi(lo) +
             "h6M" + centi(x - 300) + "," + centi(hi) + "h6";
      }
      if (!d.empty())
        o += "<path" + attr("d", d) + " fill=\"none\"" + attr("stroke", colour) + " stroke-width=\"1.2\"/>\n";
    }
    if (s.markers && !p.x.empty()) {
      o += "<g" + attr("fill", colour) + " stroke=\"#ffffff\" stroke-width=\"1\">\n";
      for (std::size_t k = 0; k < p.x.size(); ++k) {
        o += "<circle cx=\"" + centi(static_cast<long long>(p.x[k])) + "\" cy=\"" +
             centi(static_cast<long long>(p.y[k])) + "\" r=\"3.5\"/>\n";
      }
      o += "</g>\n";
    }
  }
  o += "</g>\n";

  // Legend in a plot corner, on a translucent card so lines beneath stay visible.
  std::vector<std::size_t> named;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (!series[i].name.empty()) named.push_back(i);
  }
  if (legend != LegendPosition::none && !named.empty()) {
    constexpr double pad = 8.0, row = 18.0, swatch = 26.0, gap = 6.0, inset = 10.0;
    double name_w = 0.0;
    for (std::size_t i : named) name_w = std::max(name_w, text_width(series[i].name, kLegendFont));
    const double box_w = std::ceil(pad + swatch + gap + name_w + pad);
    const double box_h = pad * 2 + row * static_cast<double>(named.size()) - 4;
    const bool at_left = legend == LegendPosition::top_left || legend == LegendPosition::bottom_left;
    const bool at_top = legend == LegendPosition::top_left || legend == LegendPosition::top_right;
    const double bx = at_left ? f.left + inset : plot_right - inset - box_w;
    const double by = at_top ? f.top + inset : plot_bottom - inset - box_h;
    o += "<g font-size=\"12\">\n";
    o += "<rect x=\"" + num(bx) + "\" y=\"" + num(by) + "\" width=\"" + num(box_w) + "\" height=\"" +
         num(box_h) + "\" rx=\"4\" fill=\"#ffffff\" fill-opacity=\"0.88\" stroke=\"#cccccc\"/>\n";
    for (std::size_t k = 0; k < named.size(); ++k) {
      const Series& s = series[named[k]];
      const std::string colour = series_colour(s, named[k]);
      const double cy = by + pad + row * static_cast<double>(k) + 7;
      const double x0 = bx + pad;
      if (s.line) {
        o += "<line x1=\"" + num(x0) + "\" y1=\"" + num(cy) + "\" x2=\"" + num(x0 + swatch) + "\" y2=\"" +
             num(cy) + "\"" + attr("stroke", colour) + " stroke-width=\"2\"" +
             (s.dash.empty() ? std::string() : attr("stroke-dasharray", s.dash)) + "/>\n";
      }
      if (s.markers || !s.line) {
        o += "<circle cx=\"" + num(x0 + swatch / 2) + "\" cy=\"" + num(cy) + "\" r=\"3.5\"" +
             attr("fill", colour) + " stroke=\"#ffffff\" stroke-width=\"1\"/>\n";
      }
      o += "<text x=\"" + num(x0 + swatch + gap) + "\" y=\"" + num(cy) +
           "\" dy=\"0.35em\" fill=\"#333333\">" + xml_escape(s.name) + "</text>\n";
    }
    o += "</g>\n";
  }
  o += "</svg>\n";
  return o;
}

void LineChart::save_svg(const std::string& path) const { write_file_atomically(path, to_svg()); }

}  // namespace covernet::core
