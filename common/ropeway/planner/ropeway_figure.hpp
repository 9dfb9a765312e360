#pragma once
// The paper's Tables 2-3 (docs/model.md#rope-placement): both methods at q = 1, 0.75, 0.5, 0.25
// on both maps, with the paper's figures alongside; written as
// ropes-tables.csv, ropes-tables.md, one plan view SVG and plan JSON per
// plan, and the two maps' CSVs.

#include <filesystem>
#include <string>
#include <vector>

#include "ropeway/planner/plan_json.hpp"

namespace covernet::core {

struct PaperRopeRow {
  int merged = 0;
  int ropes = 0;
  double angle_rate = 0.0;  // share, 0..1
  double movable_mean = 0.0;
};

struct RopewayFigureRow {
  std::string map;     // "map1-grid" or "map2-trail"
  std::string method;  // "proposed" or "kmeans"
  double q = 0.0;
  PlanReport report;
  PaperRopeRow paper;
};

std::vector<RopewayFigureRow> run_ropeway_figure(unsigned threads = 0);

std::string ropeway_figure_csv(const std::vector<RopewayFigureRow>& rows);
std::string ropeway_figure_markdown(const std::vector<RopewayFigureRow>& rows);

// Creates dir; returns the files written. Throws std::runtime_error on I/O failure.
std::vector<std::filesystem::path> write_ropeway_figure(const std::filesystem::path& dir,
                                                        const std::vector<RopewayFigureRow>& rows);

}  // namespace covernet::core
