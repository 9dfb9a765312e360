#include "core/dashboard/dashboard_state.hpp"

#include <algorithm>

namespace covernet::core {

DashboardState::DashboardState(std::string mode) {
  state_ = {{"mode", std::move(mode)},
            {"seq", 0},
            {"t", 0.0},
            {"finished", false},
            {"mission", nullptr},
            {"agents", nlohmann::json::object()},
            {"counters", nlohmann::json::object()},
            {"mscr", nullptr},
            {"mscr_history", nlohmann::json::array()},
            {"blocks", nlohmann::json::array()},
            {"links", nlohmann::json::object()},
            {"link_quality", nlohmann::json::object()},
            {"link_quality_history", nlohmann::json::object()},
            {"drops", nlohmann::json::array()},
            {"coverage", nullptr},
            {"coverage_history", nlohmann::json::array()},
            {"point_coverage", nullptr},
            {"lost", nlohmann::json::array()},
            {"latest", nlohmann::json::object()}};
}

void DashboardState::apply(const DashboardEvent& e) {
  const nlohmann::json& f = e.fields;
  state_["seq"] = e.seq;
  state_["t"] = std::max(state_["t"].get<double>(), e.t);
  if (e.kind == "mission") {
    state_["mission"] = f.value("mission", nlohmann::json(nullptr));
    // A restarted scatter station announces its mission again and then
    // replays every drop it restored: start the list over.
    state_["drops"] = nlohmann::json::array();
    state_["coverage_history"] = nlohmann::json::array();
    state_["lost"] = nlohmann::json::array();
  } else if (e.kind == "telemetry") {
    const std::string id = f.value("agent", "");
    nlohmann::json& a = state_["agents"][id];
    a["role"] = f.value("role", "");
    a["activity"] = f.value("activity", "");
    a["segment"] = f.value("segment", nlohmann::json(nullptr));
    if (!a.contains("track")) a["track"] = nlohmann::json::array();
    nlohmann::json& track = a["track"];
    const nlohmann::json& s = a["segment"];
    if (s.is_object()) track.push_back({s.value("t0", 0.0), s["from"][0], s["from"][1]});
    if (track.size() > kTrackPoints) track.erase(track.begin());
  } else if (e.kind == "counters") {
    state_["counters"][f.value("agent", "")] = f.value("counters", nlohmann::json::object());
  } else if (e.kind == "mscr") {
    state_["mscr"] = {{"t", e.t},
                      {"mscr", f.value("mscr", 0.0)},
                      {"r", f.value("r", nlohmann::json::array())},
                      {"delivered", f.value("delivered", 0)}};
    nlohmann::json row = nlohmann::json::array({e.t, f.value("mscr", 0.0)});
    for (const auto& r : f.value("r", nlohmann::json::array())) row.push_back(r);
    state_["mscr_history"].push_back(std::move(row));
  } else if (e.kind == "block") {
    state_["blocks"].push_back({f.value("col", 0), f.value("row", 0), e.t});
  } else if (e.kind == "link") {
    const std::string a = f.value("a", "");
    const std::string b = f.value("b", "");
    state_["links"][a + "|" + b] = {{"a", a}, {"b", b}, {"up", f.value("up", false)}, {"t", e.t}};
  } else if (e.kind == "link_quality") {
    const std::string key = f.value("a", "") + "|" + f.value("b", "");
    nlohmann::json q = f;
    q["t"] = e.t;
    state_["link_quality"][key] = q;
    nlohmann::json& history = state_["link_quality_history"][key];
    if (!history.is_array()) history = nlohmann::json::array();
    history.push_back({e.t, f.value("packet_loss", nlohmann::json()), f.value("delay_p50", nlohmann::json()),
                       f.value("delay_p95", nlohmann::json())});
    if (history.size() > kLinkHistoryPoints) history.erase(history.begin());
  } else if (e.kind == "drop") {
    nlohmann::json d = f;
    d["t"] = e.t;
    state_["drops"].push_back(std::move(d));
  } else if (e.kind == "coverage") {
    const nlohmann::json h = f.value("h", nlohmann::json::array());
    state_["coverage"] = {{"t", e.t}, {"h", h}, {"observations", f.value("observations", 0)}};
    nlohmann::json row = nlohmann::json::array({e.t});
    for (const auto& v : h) row.push_back(v);
    state_["coverage_history"].push_back(std::move(row));
  } else if (e.kind == "points") {
    state_["point_coverage"] = {{"t", e.t}, {"c", f.value("c", nlohmann::json::array())}};
  } else if (e.kind == "camera_lost") {
    state_["lost"].push_back({{"camera", f.value("camera", "")}, {"t", e.t}});
  } else if (e.kind == "end") {
    state_["finished"] = true;
  } else {
    // A kind this build does not fold (a later panel's): keep its latest event
    // so a snapshot still carries it.
    nlohmann::json j = f;
    j["t"] = e.t;
    state_["latest"][e.kind] = std::move(j);
  }
}

}  // namespace covernet::core
