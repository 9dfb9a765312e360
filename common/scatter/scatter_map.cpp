#include "scatter/scatter_map.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "core/io/xml_escape.hpp"
#include "core/plot/svg_chart.hpp"

namespace covernet::core {

namespace {
struct Frame {
  double min_x, max_x, min_y, max_y, scale, margin;
  double px(double x) const { return margin + (x - min_x) * scale; }
  double py(double y) const { return margin + (max_y - y) * scale; }  // y up
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

std::string scatter_map_svg(const std::vector<ScatterPoint>& candidates,
                            const std::vector<ScatterPoint>& homes, const std::vector<ScatterDrop>& drops,
                            const std::string& title) {
  Frame f{std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(),
          1.0,
          50.0};
  auto include = [&](double x, double y) {
    f.min_x = std::min(f.min_x, x);
    f.max_x = std::max(f.max_x, x);
    f.min_y = std::min(f.min_y, y);
    f.max_y = std::max(f.max_y, y);
  };
  for (const auto& c : candidates) include(c.x(), c.y());
  for (const auto& h : homes) include(h.x(), h.y());
  for (const auto& d : drops) include(d.landed.x, d.landed.y);
  const double span = std::max({f.max_x - f.min_x, f.max_y - f.min_y, 1e-9});
  f.min_x -= 0.05 * span;
  f.max_x += 0.05 * span;
  f.min_y -= 0.05 * span;
  f.max_y += 0.05 * span;
  f.scale = 600.0 / std::max(f.max_x - f.min_x, f.max_y - f.min_y);
  const double width = 2 * f.margin + (f.max_x - f.min_x) * f.scale;
  const double height = 2 * f.margin + (f.max_y - f.min_y) * f.scale + 30.0;

  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(width) + "\" height=\"" +
                    num(height) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + num(f.margin) + "\" y=\"28\" font-size=\"16\">" + xml_escape(title) + "</text>\n";
  const auto& palette = chart_palette();
  svg += "<g id=\"candidates\" fill=\"#bbbbbb\">\n";
  for (const auto& c : candidates) {
    svg += "<circle cx=\"" + num(f.px(c.x())) + "\" cy=\"" + num(f.py(c.y())) + "\" r=\"3\"/>\n";
  }
  svg += "</g>\n<g id=\"homes\" fill=\"none\" stroke=\"black\">\n";
  for (const auto& h : homes) {
    svg += "<rect x=\"" + num(f.px(h.x()) - 6) + "\" y=\"" + num(f.py(h.y()) - 6) +
           "\" width=\"12\" height=\"12\"/>\n";
  }
  svg += "</g>\n<g id=\"drops\">\n";
  for (const auto& d : drops) {
    const std::string colour = palette[d.sensor % palette.size()];
    const double tx = f.px(d.target.x), ty = f.py(d.target.y);
    const double lx = f.px(d.landed.x), ly = f.py(d.landed.y);
    svg += "<line x1=\"" + num(tx) + "\" y1=\"" + num(ty) + "\" x2=\"" + num(lx) + "\" y2=\"" + num(ly) +
           "\" stroke=\"" + colour + "\" stroke-dasharray=\"3 2\"/>\n";
    svg += "<path d=\"M" + num(tx - 5) + " " + num(ty - 5) + "L" + num(tx + 5) + " " + num(ty + 5) + "M" +
           num(tx - 5) + " " + num(ty + 5) + "L" + num(tx + 5) + " " + num(ty - 5) + "\" stroke=\"" + colour +
           "\" stroke-width=\"2\"/>\n";
    svg += "<circle cx=\"" + num(lx) + "\" cy=\"" + num(ly) + "\" r=\"5\" fill=\"" + colour + "\"/>\n";
    svg += "<text x=\"" + num(lx + 7) + "\" y=\"" + num(ly - 7) + "\">" + std::to_string(d.sensor + 1) +
           "</text>\n";
  }
  svg += "</g>\n<text x=\"" + num(f.margin) + "\" y=\"" + num(height - 12) +
         "\">grey dots: candidates; squares: homes; crosses: targets; numbered discs: landings "
         "(sensor)</text>\n";
  svg += "</svg>\n";
  return svg;
}

}  // namespace covernet::core
