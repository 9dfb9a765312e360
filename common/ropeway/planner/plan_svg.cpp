#include "ropeway/planner/plan_svg.hpp"

#include <algorithm>
#include <cstdio>

#include "core/io/xml_escape.hpp"

namespace covernet::core {

std::string plan_svg(const std::vector<Vec3>& points, const RopePlan& plan, const std::string& title) {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  bool first = true;
  const auto extend = [&](Vec3 p) {
    if (first) {
      x0 = x1 = p.x;
      y0 = y1 = p.y;
      first = false;
    }
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  };
  for (const Vec3& p : points) extend(p);
  for (const MergedPoint& m : plan.merged_points) extend(m.position);
  const double span = std::max({x1 - x0, y1 - y0, 1e-6});
  const double plot = 640.0, margin = 40.0, top = 56.0;
  const double scale = plot / span;
  const double width = (x1 - x0) * scale + 2 * margin;
  const double height = (y1 - y0) * scale + margin + top;
  const auto sx = [&](double x) { return margin + (x - x0) * scale; };
  const auto sy = [&](double y) { return top + (y1 - y) * scale; };
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\">\n",
                width, height, width, height);
  out += buf;
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"22\" font-size=\"15\">", margin);
  out += buf + xml_escape(title) + "</text>\n";
  std::snprintf(buf, sizeof buf,
                "<text x=\"%.1f\" y=\"40\" font-size=\"11\" fill=\"#555\">plan view, 1 m = %.2f px; "
                "blue: ropes, orange: merged points (hollow: empty), black: monitoring points</text>\n",
                margin, scale);
  out += buf;
  out += "<g stroke=\"#c8c8c8\" stroke-width=\"0.8\">\n";
  for (const MergedPoint& m : plan.merged_points) {
    for (std::size_t s : m.members) {
      std::snprintf(buf, sizeof buf, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n",
                    sx(points[s].x), sy(points[s].y), sx(m.position.x), sy(m.position.y));
      out += buf;
    }
  }
  out += "</g>\n<g stroke=\"#1f5fa8\" stroke-width=\"2.2\">\n";
  for (const Rope& r : plan.ropes) {
    const Vec3 a = plan.merged_points[r.a].position, b = plan.merged_points[r.b].position;
    std::snprintf(buf, sizeof buf, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"/>\n", sx(a.x),
                  sy(a.y), sx(b.x), sy(b.y));
    out += buf;
  }
  out += "</g>\n<g fill=\"black\">\n";
  for (const Vec3& p : points) {
    std::snprintf(buf, sizeof buf, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"2\"/>\n", sx(p.x), sy(p.y));
    out += buf;
  }
  out += "</g>\n<g stroke=\"#d9711c\" stroke-width=\"1.5\">\n";
  for (const MergedPoint& m : plan.merged_points) {
    std::snprintf(buf, sizeof buf, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%s\" fill=\"%s\"/>\n",
                  sx(m.position.x), sy(m.position.y), m.members.empty() ? "3.5" : "4.5",
                  m.members.empty() ? "white" : "#f28e2b");
    out += buf;
  }
  out += "</g>\n</svg>\n";
  return out;
}

}  // namespace covernet::core
