#include "ropeway/planner/ropeway_figure.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>

#include "core/io/atomic_file.hpp"
#include "ropeway/planner/monitoring_points_csv.hpp"
#include "ropeway/planner/plan_svg.hpp"
#include "ropeway/planner/ropeway_maps.hpp"

namespace covernet::core {

namespace {
constexpr std::array<double, 4> kQs{1.0, 0.75, 0.5, 0.25};

// Tables 2 and 3 of the paper, per map and method, in kQs order.
PaperRopeRow paper_row(const std::string& map, const std::string& method, std::size_t qi) {
  static const std::map<std::string, std::array<PaperRopeRow, 4>> table{
      {"map1-grid/proposed",
       {{{16, 15, 1.0, 1.1}, {18, 17, 1.0, 2.9}, {44, 43, 0.975, 5.6}, {98, 97, 1.0, 10.0}}}},
      {"map1-grid/kmeans",
       {{{18, 17, 0.796, 1.3}, {21, 20, 0.824, 3.0}, {52, 51, 0.696, 6.4}, {98, 97, 1.0, 10.0}}}},
      {"map2-trail/proposed",
       {{{9, 8, 1.0, 1.2}, {12, 11, 1.0, 2.8}, {24, 23, 1.0, 5.9}, {63, 62, 0.984, 9.4}}}},
      {"map2-trail/kmeans",
       {{{14, 13, 0.837, 1.6}, {18, 17, 0.867, 3.2}, {37, 36, 0.883, 6.9}, {91, 90, 0.976, 9.8}}}},
  };
  return table.at(map + "/" + method).at(qi);
}

std::vector<Vec3> map_points(const std::string& map) {
  return map == "map1-grid" ? ropeway_grid_map() : ropeway_trail_map();
}

std::string q_label(double q) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%g", q);
  return buf;
}

std::string plan_stem(const RopewayFigureRow& r) {
  return "ropes-" + r.map + "-" + r.method + "-q" + q_label(r.q);
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  write_file_atomically(path, text);
}
}  // namespace

std::vector<RopewayFigureRow> run_ropeway_figure(unsigned threads) {
  std::vector<RopewayFigureRow> rows;
  for (const std::string map : {"map1-grid", "map2-trail"}) {
    const auto points = map_points(map);
    for (std::size_t qi = 0; qi < kQs.size(); ++qi) {
      for (const std::string method : {"proposed", "kmeans"}) {
        RopeParameters p;
        p.q = kQs[qi];
        rows.push_back(
            {map, method, kQs[qi], make_plan_report(method, points, p, threads), paper_row(map, method, qi)});
      }
    }
  }
  return rows;
}

std::string ropeway_figure_csv(const std::vector<RopewayFigureRow>& rows) {
  std::string out =
      "map,method,q,n_merged,n_ropes,n_cameras,angle_rate,movable_mean,movable_min,constraints_ok,"
      "paper_merged,paper_ropes,paper_angle_rate,paper_movable_mean\n";
  char buf[256];
  for (const auto& r : rows) {
    const PlanMetrics& m = r.report.metrics;
    std::snprintf(buf, sizeof buf, "%s,%s,%g,%zu,%zu,%zu,%.4f,%.3f,%.3f,%s,%d,%d,%.3f,%.1f\n", r.map.c_str(),
                  r.method.c_str(), r.q, m.n_merged, m.n_ropes, m.n_cameras, m.angle_rate, m.movable_mean,
                  m.movable_min, r.report.violations.empty() ? "true" : "false", r.paper.merged,
                  r.paper.ropes, r.paper.angle_rate, r.paper.movable_mean);
    out += buf;
  }
  return out;
}

std::string ropeway_figure_markdown(const std::vector<RopewayFigureRow>& rows) {
  std::string out;
  char buf[512];
  std::string current;
  for (const auto& r : rows) {
    if (r.map != current) {
      current = r.map;
      out += std::string(out.empty() ? "" : "\n") + "### " +
             (r.map == "map1-grid" ? "Map 1 (grid, paper Table 2)" : "Map 2 (game trail, paper Table 3)") +
             "\n\n| q | method | merged points (paper) | ropes = cameras (paper) | angle rate (paper) | "
             "movable mean [m] (paper) | movable min [m] | (1-q) r_d [m] | constraints |\n"
             "|---|---|---:|---:|---:|---:|---:|---:|---|\n";
    }
    const PlanMetrics& m = r.report.metrics;
    std::snprintf(buf, sizeof buf,
                  "| %g | %s | %zu (%d) | %zu (%d) | %.1f %% (%.1f %%) | %.2f (%.1f) | %.2f | %.2f | %s |\n",
                  r.q, r.method.c_str(), m.n_merged, r.paper.merged, m.n_ropes, r.paper.ropes,
                  100.0 * m.angle_rate, 100.0 * r.paper.angle_rate, m.movable_mean, r.paper.movable_mean,
                  m.movable_min, (1.0 - r.q) * r.report.params.rd,
                  r.report.violations.empty() ? "ok" : "VIOLATED");
    out += buf;
  }
  return out;
}

std::vector<std::filesystem::path> write_ropeway_figure(const std::filesystem::path& dir,
                                                        const std::vector<RopewayFigureRow>& rows) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> written;
  const auto put = [&](const std::string& name, const std::string& text) {
    write_file(dir / name, text);
    written.push_back(dir / name);
  };
  put("ropes-tables.csv", ropeway_figure_csv(rows));
  put("ropes-tables.md", ropeway_figure_markdown(rows));
  put("map1-grid.csv", monitoring_points_csv(ropeway_grid_map()));
  put("map2-trail.csv", monitoring_points_csv(ropeway_trail_map()));
  for (const auto& r : rows) {
    const auto points = map_points(r.map);
    const PlanMetrics& m = r.report.metrics;
    char title[256];
    std::snprintf(title, sizeof title, "%s, %s, q = %g: %zu merged points, %zu ropes, angle rate %.1f %%",
                  r.map.c_str(), r.method.c_str(), r.q, m.n_merged, m.n_ropes, 100.0 * m.angle_rate);
    put(plan_stem(r) + ".svg", plan_svg(points, r.report.plan, title));
    put(plan_stem(r) + ".json", plan_json(r.report).dump(1) + "\n");
  }
  return written;
}

}  // namespace covernet::core
