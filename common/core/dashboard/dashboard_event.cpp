#include "core/dashboard/dashboard_event.hpp"

#include <stdexcept>

namespace covernet::core {

std::string to_json_line(const DashboardEvent& event) {
  nlohmann::json j = event.fields.is_object() ? event.fields : nlohmann::json::object();
  j["seq"] = event.seq;
  j["kind"] = event.kind;
  j["t"] = event.t;
  return j.dump();
}

DashboardEvent event_from_json_line(const std::string& line) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number past double (1e400): both bad input.
    throw std::invalid_argument(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) throw std::invalid_argument("not a JSON object");
  if (!j.contains("seq") || !j["seq"].is_number_unsigned())
    throw std::invalid_argument("'seq' missing or not a count");
  if (!j.contains("kind") || !j["kind"].is_string() || j["kind"].get<std::string>().empty()) {
    throw std::invalid_argument("'kind' missing or not a name");
  }
  if (!j.contains("t") || !j["t"].is_number()) throw std::invalid_argument("'t' missing or not a number");
  DashboardEvent e;
  e.seq = j["seq"].get<std::uint64_t>();
  e.kind = j["kind"].get<std::string>();
  e.t = j["t"].get<double>();
  j.erase("seq");
  j.erase("kind");
  j.erase("t");
  e.fields = std::move(j);
  return e;
}

}  // namespace covernet::core
