#include "core/plot/svg_chart.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

using covernet::core::essential_points;
using covernet::core::Interpolation;
using covernet::core::LineChart;
using covernet::core::nice_tick_step;
using covernet::core::nice_ticks;
using covernet::core::Series;

namespace {

bool name_char(char c, bool first) {
  return std::isalpha(static_cast<unsigned char>(c)) ||
         (!first && (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == ':'));
}

// Tag body after its name: (space name="value")* with no '<' in a value.
bool attributes_ok(const std::string& tag, std::size_t i) {
  while (i < tag.size()) {
    if (tag[i] != ' ') return false;
    while (i < tag.size() && tag[i] == ' ') ++i;
    if (i == tag.size()) return true;
    if (!name_char(tag[i], true)) return false;
    while (i < tag.size() && name_char(tag[i], false)) ++i;
    if (tag.compare(i, 2, "=\"") != 0) return false;
    const std::size_t close = tag.find('"', i + 2);
    if (close == std::string::npos) return false;
    if (tag.find('<', i + 2) < close) return false;
    i = close + 1;
  }
  return true;
}

// A light XML check: tags balance, attributes are quoted, and every '&' starts
// one of the five predefined entities. Returns the first problem, or "".
// (Hand-written: std::regex recurses per character and overflows the stack on
// a long path attribute.)
std::string xml_problem(const std::string& doc) {
  for (std::size_t amp = doc.find('&'); amp != std::string::npos; amp = doc.find('&', amp + 1)) {
    bool entity = false;
    for (const char* e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"}) {
      entity = entity || doc.compare(amp, std::strlen(e), e) == 0;
    }
    if (!entity) return "unescaped '&' at " + std::to_string(amp);
  }
  std::vector<std::string> open;
  std::size_t i = 0;
  if (doc.rfind("<?xml", 0) == 0) i = doc.find("?>") + 2;
  bool root_seen = false;
  while (i < doc.size()) {
    const std::size_t lt = doc.find('<', i);
    const std::string text = doc.substr(i, lt == std::string::npos ? std::string::npos : lt - i);
    if (text.find('>') != std::string::npos) return "raw '>' in text: " + text;
    if (open.empty() && text.find_first_not_of(" \n") != std::string::npos) {
      return "text outside the root: " + text;
    }
    if (lt == std::string::npos) break;
    const std::size_t gt = doc.find('>', lt);
    if (gt == std::string::npos) return "unterminated tag";
    std::string tag = doc.substr(lt + 1, gt - lt - 1);
    if (tag.find('<') != std::string::npos) return "'<' inside tag: " + tag;
    i = gt + 1;
    if (!tag.empty() && tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return "mismatched </" + name + ">";
      open.pop_back();
      continue;
    }
    const bool self_closing = !tag.empty() && tag.back() == '/';
    if (self_closing) tag.pop_back();
    std::size_t name_end = 0;
    while (name_end < tag.size() && name_char(tag[name_end], name_end == 0)) ++name_end;
    if (name_end == 0) return "bad tag name: " + tag;
    if (!attributes_ok(tag, name_end)) return "badly formed attributes: " + tag;
    if (open.empty()) {
      if (root_seen) return "second root element";
      root_seen = true;
    }
    if (!self_closing) open.push_back(tag.substr(0, name_end));
  }
  if (!open.empty()) return "unclosed <" + open.back() + ">";
  if (!root_seen) return "no root";
  return "";
}

std::size_t count(const std::string& haystack, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t p = haystack.find(needle); p != std::string::npos; p = haystack.find(needle, p + 1)) ++n;
  return n;
}

LineChart mscr_chart() {
  LineChart chart;
  chart.title = "MSCR vs time — full_fixed";
  chart.x_label = "time [s]";
  chart.y_label = "MSCR Q";
  chart.y_range = {0.0, 1.0};
  chart.add_series("bfs", {0, 10, 20, 30}, {0.0, 0.2, 0.5, 1.0}, Interpolation::step);
  chart.add_series("xy_sweep", {0, 15, 30}, {0.0, 0.4, 1.0});
  chart.series.back().dash = "6 3";
  chart.add_reference_line(0.85, "0.85");
  chart.add_reference_line(1.0);
  return chart;
}

}  // namespace

TEST(SvgChart, NiceTicksUseOneTwoFiveSteps) {
  EXPECT_EQ(nice_ticks(0.0, 1.0), (std::vector<double>{0.0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  EXPECT_EQ(nice_ticks(0.0, 3456.0), (std::vector<double>{0, 1000, 2000, 3000}));
  EXPECT_EQ(nice_ticks(0.0, 100.0), (std::vector<double>{0, 20, 40, 60, 80, 100}));
  EXPECT_EQ(nice_ticks(-3.0, 7.0), (std::vector<double>{-2, 0, 2, 4, 6}));
  EXPECT_EQ(nice_ticks(0.0, 1.0, 10),
            (std::vector<double>{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0}));
  EXPECT_EQ(nice_tick_step(0.0, 0.0007), 0.0002);
  EXPECT_EQ(nice_tick_step(0.0, 2.4e7), 5e6);
  EXPECT_EQ(nice_tick_step(0.0, 2.6e7), 1e7);  // 5.2e6 per interval rounds up
  EXPECT_EQ(nice_tick_step(1.0, 1.5), 0.1);
  for (double span : {0.003, 0.7, 1.0, 7.3, 42.0, 999.0, 12345.0}) {
    for (int target : {2, 5, 8}) {
      const double step = nice_tick_step(0.0, span, target);
      const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
      EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                  std::abs(mantissa - 5) < 1e-9)
          << span << " " << target << " -> " << step;
      EXPECT_LE(span / step, target * (1 + 1e-9)) << span << " " << target;
      EXPECT_GT(span / step, target / 5.0 - 1e-9) << span << " " << target;
    }
  }
  EXPECT_THROW(nice_ticks(1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(nice_ticks(2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(nice_ticks(0.0, INFINITY), std::invalid_argument);
  EXPECT_THROW(nice_ticks(0.0, 1.0, 0), std::invalid_argument);
}

TEST(SvgChart, XmlCheckCatchesBrokenDocuments) {
  EXPECT_EQ(xml_problem("<svg a=\"1\"><g/></svg>"), "");
  EXPECT_NE(xml_problem("<svg><g></svg>"), "");
  EXPECT_NE(xml_problem("<svg><text>a & b</text></svg>"), "");
  EXPECT_NE(xml_problem("<svg x=1/>"), "");
  EXPECT_NE(xml_problem("<svg/><svg/>"), "");
  EXPECT_NE(xml_problem("<svg><text>a > b</text></svg>"), "");
}

TEST(SvgChart, OutputIsWellFormedAndNamesSeries) {
  const std::string svg = mscr_chart().to_svg();
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find(">bfs</text>"), std::string::npos);
  EXPECT_NE(svg.find(">xy_sweep</text>"), std::string::npos);
  EXPECT_NE(svg.find(">MSCR vs time — full_fixed</text>"), std::string::npos);
  EXPECT_NE(svg.find(">time [s]</text>"), std::string::npos);
  EXPECT_NE(svg.find(">MSCR Q</text>"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray=\"6 3\""), std::string::npos);
  // Two reference lines, dashed grey by default, one labelled.
  EXPECT_EQ(count(svg, "stroke=\"#8c8c8c\" stroke-width=\"1\" stroke-dasharray=\"5 4\""), 2u);
  EXPECT_NE(svg.find(">0.85</text>"), std::string::npos);
  // Fixed y range [0, 1]: ticks every 0.2, all labels with the step's decimals.
  for (const char* label : {">0.0<", ">0.2<", ">0.4<", ">0.6<", ">0.8<", ">1.0<"}) {
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  }
  // Default palette colours in series order.
  EXPECT_NE(svg.find("stroke=\"#4e79a7\""), std::string::npos);
  EXPECT_NE(svg.find("stroke=\"#f28e2b\""), std::string::npos);
}

TEST(SvgChart, EscapesMarkupInAllText) {
  LineChart chart;
  chart.title = "<script>&";
  chart.x_label = "x < 1 & y";
  chart.y_label = "\"q\"";
  auto& s = chart.add_series("p<q & r", {0, 1}, {0, 1});
  s.colour = "url(\"#x\")";  // hostile attribute value
  chart.add_reference_line(0.5, "<half>");
  const std::string svg = chart.to_svg();
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(svg.find("p<q"), std::string::npos);
  EXPECT_NE(svg.find("p&lt;q &amp; r"), std::string::npos);
  EXPECT_NE(svg.find("&lt;script&gt;&amp;"), std::string::npos);
  EXPECT_NE(svg.find("x &lt; 1 &amp; y"), std::string::npos);
  EXPECT_NE(svg.find("&lt;half&gt;"), std::string::npos);
  EXPECT_NE(svg.find("url(&quot;#x&quot;)"), std::string::npos);
}

TEST(SvgChart, IsDeterministic) {
  const std::string a = mscr_chart().to_svg();
  const std::string b = mscr_chart().to_svg();
  EXPECT_EQ(a, b);
  LineChart c = mscr_chart();
  c.series[0].y[2] = 0.51;
  EXPECT_NE(c.to_svg(), a);
}

TEST(SvgChart, AutoRangeRoundsOutToTicks) {
  LineChart chart;
  chart.add_series("s", {0, 3456}, {0.13, 0.87});
  const std::string svg = chart.to_svg();
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_NE(svg.find(">4000<"), std::string::npos) << "x axis rounded up to the next tick";
  EXPECT_NE(svg.find(">0<"), std::string::npos);
  EXPECT_EQ(svg.find(">5000<"), std::string::npos);

  // Markers get a margin instead, so the axis stops short of the next tick.
  chart.series[0].markers = true;
  const std::string scatter = chart.to_svg();
  EXPECT_EQ(scatter.find(">4000<"), std::string::npos);
  EXPECT_EQ(scatter.find(">-1000<"), std::string::npos);
  EXPECT_NE(scatter.find(">3000<"), std::string::npos);
  EXPECT_NE(scatter.find(">0<"), std::string::npos);
}

TEST(SvgChart, FlatAndEmptyChartsStillRender) {
  LineChart empty;
  EXPECT_EQ(xml_problem(empty.to_svg()), "");
  LineChart flat;
  flat.add_series("flat", {1, 2, 3}, {5, 5, 5});
  EXPECT_EQ(xml_problem(flat.to_svg()), "");
  LineChart single;
  single.add_series("one", {7}, {0.5});
  single.series[0].markers = true;
  EXPECT_EQ(xml_problem(single.to_svg()), "");
  LineChart gaps;
  gaps.add_series("nan", {0, 1, 2, 3}, {0, NAN, 1, INFINITY});
  EXPECT_EQ(xml_problem(gaps.to_svg()), "");
}

TEST(SvgChart, ErrorBarsAndMarkers) {
  LineChart chart;
  auto& s = chart.add_series("scatter", {1, 2, 3}, {0.5, 0.6, 0.7});
  s.line = false;
  s.markers = true;
  s.errors = {{0.4, 0.6}, {0.55, 0.65}, {0.6, 0.8}};
  const std::string svg = chart.to_svg();
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(count(svg, "<circle"), 4u) << "three points and a legend swatch";
  EXPECT_EQ(count(svg, "h6"), 6u) << "two caps per error bar";
  EXPECT_EQ(count(svg, "stroke-width=\"2\""), 0u) << "no line for a scatter series";
}

TEST(SvgChart, RejectsInconsistentInput) {
  LineChart chart;
  chart.add_series("bad", {0, 1, 2}, {0, 1});
  EXPECT_THROW(chart.to_svg(), std::invalid_argument);
  LineChart errors;
  errors.add_series("bad", {0, 1}, {0, 1}).errors = {{0, 1}};
  EXPECT_THROW(errors.to_svg(), std::invalid_argument);
  LineChart range;
  range.y_range = {1.0, 0.0};
  EXPECT_THROW(range.to_svg(), std::invalid_argument);
  LineChart tiny;
  tiny.width = 50;
  EXPECT_THROW(tiny.to_svg(), std::invalid_argument);
}

TEST(SvgChart, StepReductionKeepsFirstLastAndEveryChange) {
  const std::vector<double> x = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  const std::vector<double> y = {0, 0, 0, 1, 1, 2, 2, 2, 2};
  EXPECT_EQ(essential_points(x, y, Interpolation::step), (std::vector<std::size_t>{0, 3, 5, 8}));
  EXPECT_EQ(essential_points({0}, {3}, Interpolation::step), (std::vector<std::size_t>{0}));
  EXPECT_EQ(essential_points({}, {}, Interpolation::step), (std::vector<std::size_t>{}));
  // A value that goes back down is a change too.
  EXPECT_EQ(essential_points({0, 1, 2, 3}, {1, 2, 1, 1}, Interpolation::step),
            (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(SvgChart, StraightReductionDropsOnlyCollinearPoints) {
  // Equal-y run, then a sloped collinear run, then a corner.
  const std::vector<double> x = {0, 1, 2, 3, 4, 5, 6, 7};
  const std::vector<double> y = {0, 0, 0, 1, 2, 3, 3, 0};
  EXPECT_EQ(essential_points(x, y, Interpolation::straight), (std::vector<std::size_t>{0, 2, 5, 6, 7}));
  // Doubling back along the same line is not collinear "between" and stays.
  EXPECT_EQ(essential_points({0, 2, 1}, {0, 0, 0}, Interpolation::straight),
            (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_THROW(essential_points({0, 1}, {0}, Interpolation::straight), std::invalid_argument);
}

TEST(SvgChart, LargeStepSeriesStaysSmall) {
  // 30k samples of an MSCR-like staircase with ~340 distinct values.
  std::vector<double> t, q;
  for (int i = 0; i < 30000; ++i) {
    t.push_back(i * 0.5);
    q.push_back(std::floor(i / 88.0) / 341.0);
  }
  LineChart chart;
  chart.y_range = {0.0, 1.0};
  chart.add_series("bfs", t, q, Interpolation::step);
  chart.add_series("straight", t, q);
  const std::string svg = chart.to_svg();
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_LT(svg.size(), 60'000u);
}

// Why #6: a NUL in the scenario name made mscr.svg invalid XML.
TEST(SvgChart, ControlCharactersNeverReachTheXml) {
  LineChart chart;
  chart.title = std::string("area\0name\x01", 10);
  chart.add_series("MSCR", {0.0, 1.0}, {0.0, 1.0}, Interpolation::step);
  const std::string svg = chart.to_svg();
  for (char c : svg) {
    EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t' && c != '\r')
        << "control character " << static_cast<int>(c);
  }
  EXPECT_NE(svg.find("area\xEF\xBF\xBDname"), std::string::npos);
  EXPECT_EQ(xml_problem(svg), "");
}
