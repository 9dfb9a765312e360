#include "area/area_figure_output.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

#include "area/area_figure_chart.hpp"
#include "area/area_thresholds.hpp"
#include "area/mission_summary.hpp"

namespace covernet::core {

std::vector<std::filesystem::path> write_area_figure(const std::filesystem::path& dir,
                                                     const std::vector<AreaFigureRun>& runs) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> written;
  for (ConnectionMode mode : area_figure_modes()) {
    const auto path = dir / ("area-" + short_name(mode) + ".svg");
    area_mscr_chart(runs, mode).save_svg(path.string());
    written.push_back(path);
  }
  const std::vector<AreaThresholdRow> rows = area_threshold_rows(runs);
  written.push_back(dir / "area-thresholds.csv");
  write_text_file(written.back(), area_thresholds_csv(rows));
  written.push_back(dir / "area-thresholds.md");
  write_text_file(written.back(), area_thresholds_markdown(rows));

  for (const AreaFigureRun& run : runs) {
    const std::string folder = (dir / run.name).string();
    prepare_run_folder(folder, /*force=*/true);
    write_run_folder(folder, run.result.summary, run.result.timeline);
  }
  return written;
}

}  // namespace covernet::core
