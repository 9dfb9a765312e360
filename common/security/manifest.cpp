#include "security/manifest.hpp"

#include <nlohmann/json.hpp>

#include "security/file_text.hpp"
#include "security/key_material_layout.hpp"
#include "security/security_error.hpp"

namespace covernet::security {

std::string manifest_json(const Manifest& m) {
  nlohmann::ordered_json j;
  j["scenario"] = m.scenario;
  j["domain_range"] = {{"min", m.domains.min}, {"max", m.domains.max}};
  j["not_before"] = utc_timestamp(m.validity.not_before);
  j["not_after"] = utc_timestamp(m.validity.not_after);
  j["processes"] = nlohmann::ordered_json::array();
  for (const ManifestProcess& p : m.processes) {
    j["processes"].push_back({{"id", p.id}, {"role", p.role}, {"subject", p.subject}});
  }
  return j.dump(2) + "\n";
}

namespace {
std::time_t utc_time(const std::string& text) {
  std::tm tm{};
  if (strptime(text.c_str(), "%Y-%m-%dT%H:%M:%SZ", &tm) == nullptr) {
    throw SecurityError("'" + text + "' is no UTC time");
  }
  return timegm(&tm);
}
}  // namespace

Manifest read_manifest(const std::filesystem::path& dir) {
  const std::filesystem::path file = layout::manifest(dir);
  const std::string text = read_file_text(file);
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    Manifest m;
    m.scenario = j.at("scenario").get<std::string>();
    m.domains = {j.at("domain_range").at("min").get<int>(), j.at("domain_range").at("max").get<int>()};
    m.validity = {utc_time(j.at("not_before").get<std::string>()),
                  utc_time(j.at("not_after").get<std::string>())};
    for (const nlohmann::json& p : j.at("processes")) {
      m.processes.push_back({p.at("id").get<std::string>(), p.at("role").get<std::string>(),
                             p.at("subject").get<std::string>()});
    }
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw SecurityError(file.string() + " is not a key-material manifest: " + e.what());
  } catch (const SecurityError& e) {
    throw SecurityError(file.string() + ": " + e.what());
  }
}

}  // namespace covernet::security
