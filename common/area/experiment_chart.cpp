#include "area/experiment_chart.hpp"

#include <cstdio>
#include <stdexcept>

#include "core/plot/svg_chart.hpp"

namespace covernet::core {

namespace {
constexpr int kWidth = 800;
constexpr int kHeight = 500;

// One chart's SVG as a nested element at vertical offset y, with its clip
// path renamed so that two charts in one document do not share an id.
std::string nested(const std::string& svg, int y, const std::string& suffix) {
  std::string body = svg.substr(svg.find("<svg"));
  const std::string id = "covernet-plot-area";
  for (std::size_t at = body.find(id); at != std::string::npos;
       at = body.find(id, at + id.size() + suffix.size())) {
    body.insert(at + id.size(), suffix);
  }
  return body.replace(0, 4, "<svg x=\"0\" y=\"" + std::to_string(y) + "\"");
}
// The legend says whether the setting lost anything: a delay is only a delay
// if every report still arrived.
std::string delivery_note(const SettingResult& row) {
  char text[96];
  if (row.all_delivered) {
    std::snprintf(text, sizeof text, ": all %.0f reports delivered", row.generated);
  } else {
    std::snprintf(text, sizeof text, ": %.1f of %.1f reports delivered", row.delivered, row.generated);
  }
  return text;
}
}  // namespace

ExperimentAxis experiment_axis(const std::vector<std::string>& keys,
                               const std::vector<std::vector<std::string>>& values_per_setting) {
  ExperimentAxis axis;
  if (keys.size() == 1) {
    axis.label = keys.front();
    try {
      for (const std::vector<std::string>& v : values_per_setting) {
        std::size_t used = 0;
        axis.x.push_back(std::stod(v.at(0), &used));
        if (used != v.at(0).size()) throw std::invalid_argument("not a number");
      }
      return axis;
    } catch (const std::exception&) {
      axis.x.clear();
    }
  }
  axis.label = "setting (see experiment.md)";
  for (std::size_t i = 0; i < values_per_setting.size(); ++i) axis.x.push_back(static_cast<double>(i));
  return axis;
}

std::string experiment_svg(const std::vector<SettingResult>& rows, const std::vector<MscrTimeline>& curves,
                           const ExperimentAxis& axis, const std::string& title) {
  if (curves.size() != rows.size() || axis.x.size() != rows.size()) {
    throw std::invalid_argument("experiment_svg: one curve and one x per setting");
  }
  LineChart mscr;
  mscr.title = title + " — MSCR per setting";
  mscr.x_label = "sim time [s]";
  mscr.y_label = "MSCR";
  mscr.x_range.min = 0.0;
  mscr.y_range = AxisRange{0.0, 1.0};
  for (std::size_t s = 0; s < rows.size(); ++s) {
    std::vector<double> t{0.0};
    std::vector<double> q{0.0};
    for (const MscrRow& row : curves[s].rows()) {
      t.push_back(row.t);
      q.push_back(row.mscr);
    }
    mscr.add_series(rows[s].label + delivery_note(rows[s]), t, q, Interpolation::step);
  }
  mscr.add_reference_line(0.5, "0.5");

  LineChart delay;
  delay.title = "Delay against " + (rows.empty() ? std::string() : rows.front().label);
  delay.x_label = axis.label;
  delay.y_label = "delay [sim s]";
  delay.legend = LegendPosition::top_left;
  for (const auto& [name, pick] : {std::pair<const char*, std::optional<double> SettingResult::*>{
                                       "t_mscr_0.5", &SettingResult::delay_05},
                                   {"t_mscr_1.0", &SettingResult::delay_10}}) {
    std::vector<double> x;
    std::vector<double> y;
    for (std::size_t s = 0; s < rows.size(); ++s) {
      if (!(rows[s].*pick)) continue;  // never reached: no point
      x.push_back(axis.x[s]);
      y.push_back(*(rows[s].*pick));
    }
    Series& series = delay.add_series(std::string("delay of ") + name, x, y);
    series.markers = true;
  }
  delay.add_reference_line(0.0);

  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(kWidth) + "\" height=\"" +
         std::to_string(2 * kHeight) + "\" viewBox=\"0 0 " + std::to_string(kWidth) + " " +
         std::to_string(2 * kHeight) + "\">\n";
  out += nested(mscr.to_svg(), 0, "-mscr");
  out += nested(delay.to_svg(), kHeight, "-delay");
  out += "</svg>\n";
  return out;
}

}  // namespace covernet::core
