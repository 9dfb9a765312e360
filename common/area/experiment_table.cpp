#include "area/experiment_table.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <stdexcept>

#include "core/step/agent_roles.hpp"

namespace covernet::core {

const std::vector<std::string>& experiment_hops() {
  static const std::vector<std::string> hops{kSnRole, kGnRole, kGatewayRole};
  return hops;
}

const std::vector<std::string>& experiment_link_kinds() {
  static const std::vector<std::string> kinds{"sn_gn", "gn_gateway", "gateway_ground"};
  return kinds;
}

namespace {

using LinkFigures = SettingResult::LinkFigures;

// One run's figures for the links of `kind`; unset where its summary has none.
LinkFigures link_figures(const nlohmann::json& run, const std::string& kind) {
  LinkFigures f;
  if (!run.contains("links") || !run.at("links").is_array()) return f;
  double sent = 0.0;
  double dropped = 0.0;
  bool packets = true;
  bool any = false;
  for (const nlohmann::json& l : run.at("links")) {
    if (l.value("link", "") != kind) continue;
    any = true;
    const nlohmann::json& s = l.contains("packets_sent") ? l.at("packets_sent") : nlohmann::json();
    const nlohmann::json& d = l.contains("packets_dropped") ? l.at("packets_dropped") : nlohmann::json();
    if (s.is_number() && d.is_number()) {
      sent += s.get<double>();
      dropped += d.get<double>();
    } else {
      packets = false;
    }
    f.retransmissions = f.retransmissions.value_or(0.0) + l.value("retransmissions", 0.0);
    f.duplicates = f.duplicates.value_or(0.0) + l.value("duplicates", 0.0);
    if (l.contains("delay_p95") && l.at("delay_p95").is_number()) {
      f.delay_p95 = std::max(f.delay_p95.value_or(0.0), l.at("delay_p95").get<double>());
    }
  }
  if (any && packets && sent > 0.0) f.packet_loss = dropped / sent;
  return f;
}

// Adds `v` to the sum in `total`; a repeat without it leaves the mean unset for good.
void accumulate(std::optional<double>& total, bool& complete, const std::optional<double>& v) {
  if (!v) {
    complete = false;
    total.reset();  // an earlier repeat's sum must not pass for the mean
  }
  if (complete) total = total.value_or(0.0) + *v;
}

double number(const nlohmann::json& j, const std::string& key) {
  if (!j.contains(key) || !j.at(key).is_number())
    throw std::runtime_error("summary.json has no number '" + key + "'");
  return j.at(key).get<double>();
}

std::optional<double> optional_number(const nlohmann::json& j, const std::string& key) {
  if (!j.contains(key)) throw std::runtime_error("summary.json has no '" + key + "'");
  if (j.at(key).is_null()) return std::nullopt;
  return number(j, key);
}

// The hop an agent id belongs to for the peak columns; empty if none.
std::string hop_of(const std::string& id) {
  if (id.rfind(kSnRole, 0) == 0) return kSnRole;
  if (id.rfind(kGnRole, 0) == 0) return kGnRole;
  if (id == kGatewayId) return kGatewayRole;
  return {};
}

std::optional<double> difference(const std::optional<double>& a, const std::optional<double>& b) {
  if (!a || !b) return std::nullopt;
  return *a - *b;
}

std::string format(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}
std::string format(const std::optional<double>& v) { return v ? format(*v) : ""; }
// Wall time for people: centiseconds are all a noisy machine can vouch for.
std::string format_wall(double seconds) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f", seconds);
  return buffer;
}

}  // namespace

std::vector<SettingResult> tabulate_experiment(const std::vector<std::string>& labels,
                                               const std::vector<std::vector<nlohmann::json>>& summaries,
                                               const std::string& loss_kind) {
  if (labels.size() != summaries.size())
    throw std::invalid_argument("tabulate_experiment: one label per setting");
  std::vector<SettingResult> rows;
  for (std::size_t s = 0; s < labels.size(); ++s) {
    SettingResult row;
    row.label = labels[s];
    row.loss_kind = loss_kind;
    row.repeats = summaries[s].size();
    if (row.repeats == 0) throw std::invalid_argument("tabulate_experiment: setting without runs");
    double t05 = 0.0;
    double t10 = 0.0;
    bool all05 = true;
    bool all10 = true;
    for (const std::string& hop : experiment_hops()) row.peak_held[hop] = 0.0;
    std::map<std::string, std::array<bool, 4>> complete;
    for (const std::string& kind : experiment_link_kinds()) {
      row.links[kind] = {};
      complete[kind] = {true, true, true, true};
    }
    for (const nlohmann::json& run : summaries[s]) {
      for (const std::string& kind : experiment_link_kinds()) {
        const LinkFigures f = link_figures(run, kind);
        LinkFigures& total = row.links[kind];
        std::array<bool, 4>& c = complete[kind];
        accumulate(total.packet_loss, c[0], f.packet_loss);
        accumulate(total.retransmissions, c[1], f.retransmissions);
        accumulate(total.duplicates, c[2], f.duplicates);
        accumulate(total.delay_p95, c[3], f.delay_p95);
      }
      row.generated += number(run, "generated");
      row.delivered += number(run, "delivered");
      row.all_delivered = row.all_delivered && number(run, "delivered") == number(run, "generated");
      row.duplicates_dropped += number(run, "duplicates_dropped");
      row.retransmissions += number(run, "retransmissions");
      row.wall_s += number(run, "wall_s");
      std::map<std::string, double> peak;
      if (!run.contains("agents") || !run.at("agents").is_object())
        throw std::runtime_error("summary.json has no 'agents'");
      for (const auto& [id, counters] : run.at("agents").items()) {
        const std::string hop = hop_of(id);
        if (!hop.empty()) peak[hop] = std::max(peak[hop], number(counters, "peak_held"));
      }
      for (const auto& [hop, v] : peak) row.peak_held[hop] += v;
      const std::optional<double> a = optional_number(run, "t_mscr_0.5");
      const std::optional<double> b = optional_number(run, "t_mscr_1.0");
      all05 = all05 && a.has_value();
      all10 = all10 && b.has_value();
      if (a) t05 += *a;
      if (b) t10 += *b;
    }
    const double n = static_cast<double>(row.repeats);
    row.generated /= n;
    row.delivered /= n;
    row.duplicates_dropped /= n;
    row.retransmissions /= n;
    row.wall_s /= n;
    for (auto& [hop, v] : row.peak_held) v /= n;
    for (auto& [kind, f] : row.links) {
      for (std::optional<double>* v : {&f.packet_loss, &f.retransmissions, &f.duplicates, &f.delay_p95}) {
        if (*v) **v /= n;
      }
    }
    if (all05) row.t_mscr_05 = t05 / n;
    if (all10) row.t_mscr_10 = t10 / n;
    rows.push_back(std::move(row));
  }
  for (SettingResult& row : rows) {
    row.delay_05 = difference(row.t_mscr_05, rows.front().t_mscr_05);
    row.delay_10 = difference(row.t_mscr_10, rows.front().t_mscr_10);
  }
  return rows;
}

std::string experiment_csv(const std::vector<SettingResult>& rows) {
  std::string out = "setting,loss_kind,repeats,generated,delivered,duplicates_dropped,retransmissions";
  for (const std::string& hop : experiment_hops()) out += ",peak_held_" + hop;
  out += ",t_mscr_0.5,t_mscr_1.0,delay_0.5,delay_1.0,wall_s";
  for (const std::string& k : experiment_link_kinds()) {
    out += "," + k + "_packet_loss," + k + "_retransmissions," + k + "_duplicates," + k + "_delay_p95";
  }
  out += "\n";
  for (const SettingResult& r : rows) {
    // Labels hold commas when several keys are swept: quote them.
    out += "\"" + r.label + "\"," + r.loss_kind + "," + std::to_string(r.repeats) + "," +
           format(r.generated) + "," + format(r.delivered) + "," + format(r.duplicates_dropped) + "," +
           format(r.retransmissions);
    for (const std::string& hop : experiment_hops()) out += "," + format(r.peak_held.at(hop));
    out += "," + format(r.t_mscr_05) + "," + format(r.t_mscr_10) + "," + format(r.delay_05) + "," +
           format(r.delay_10) + "," + format(r.wall_s);
    for (const std::string& k : experiment_link_kinds()) {
      const LinkFigures& f = r.links.at(k);
      out += "," + format(f.packet_loss) + "," + format(f.retransmissions) + "," + format(f.duplicates) +
             "," + format(f.delay_p95);
    }
    out += "\n";
  }
  return out;
}

std::string experiment_markdown(const std::vector<SettingResult>& rows, const std::string& scenario) {
  auto cell = [](const std::optional<double>& v) { return v ? format(*v) : std::string("never"); };
  std::string out = "# Experiment: " + scenario + "\n\n";
  out += "Means over the repeats of each setting. Delays are against the first setting (`" +
         (rows.empty() ? std::string() : rows.front().label) +
         "`). Times in sim seconds; peak held = bundles buffered at peak per hop (SN: the fullest SN; GN: "
         "the fullest GN).\n\n";
  out +=
      "| setting | loss | repeats | generated | delivered | duplicates dropped | retransmissions | "
      "peak held SN | peak held GN | peak held gateway | t_mscr_0.5 | t_mscr_1.0 | delay 0.5 | delay 1.0 | "
      "wall [s] |\n";
  out += "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const SettingResult& r : rows) {
    out += "| `" + r.label + "` | " + r.loss_kind + " | " + std::to_string(r.repeats) + " | " +
           format(r.generated) + " | " + format(r.delivered) + " | " + format(r.duplicates_dropped) + " | " +
           format(r.retransmissions);
    for (const std::string& hop : experiment_hops()) out += " | " + format(r.peak_held.at(hop));
    out += " | " + cell(r.t_mscr_05) + " | " + cell(r.t_mscr_10) + " | " + cell(r.delay_05) + " | " +
           cell(r.delay_10) + " | " + format_wall(r.wall_s) + " |\n";
  }
  out +=
      "\nPer link kind (`covernet run` only; packet loss with `--netns`): real packets dropped / sent, "
      "bundles retransmitted and duplicates summed over the kind's links, the largest delay p95 of a bundle "
      "on one of them [sim s].\n\n";
  out += "| setting |";
  for (const std::string& k : experiment_link_kinds()) {
    out += " " + k + " loss | " + k + " retrans. | " + k + " dup. | " + k + " delay p95 |";
  }
  out += "\n|---|";
  for (std::size_t i = 0; i < experiment_link_kinds().size() * 4; ++i) out += "---:|";
  out += "\n";
  auto blank = [](const std::optional<double>& v) { return v ? format(*v) : std::string("–"); };
  for (const SettingResult& r : rows) {
    out += "| `" + r.label + "` |";
    for (const std::string& k : experiment_link_kinds()) {
      const LinkFigures& f = r.links.at(k);
      out += " " + blank(f.packet_loss) + " | " + blank(f.retransmissions) + " | " + blank(f.duplicates) +
             " | " + blank(f.delay_p95) + " |";
    }
    out += "\n";
  }
  out +=
      "\nLoss kinds: `emulated` = the scenario's link loss, drawn per bundle transmission in sim time "
      "(identical in `sim` and `run`); `netns` = real packet loss on the DDS transport.\n";
  return out;
}

}  // namespace covernet::core
