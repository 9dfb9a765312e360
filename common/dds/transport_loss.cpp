#include "dds/transport_loss.hpp"

#include <cstdlib>
#include <sstream>

#include "dds/error.hpp"

namespace covernet::dds {

namespace {
constexpr std::uint32_t kMaxParticipantId = 119;  // the port formula's room per domain

std::uint32_t parse_id(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  unsigned long v = 0;
  try {
    v = std::stoul(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || v > kMaxParticipantId || text[0] == '-' || text[0] == '+') {
    throw ConfigError(what + ": '" + text + "' is not a participant id in [0, " +
                      std::to_string(kMaxParticipantId) + "]");
  }
  return static_cast<std::uint32_t>(v);
}
}  // namespace

TransportLoss parse_transport_loss(const std::string& text) {
  const std::string what = std::string("$") + kTransportLossEnv + "='" + text + "'";
  TransportLoss loss;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto colon = item.find(':');
    if (colon == std::string::npos) throw ConfigError(what + ": expected ID:FRACTION, got '" + item + "'");
    const std::uint32_t id = parse_id(item.substr(0, colon), what);
    const std::string f = item.substr(colon + 1);
    std::size_t used = 0;
    double fraction = -1.0;
    try {
      fraction = std::stod(f, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != f.size() || !(fraction >= 0.0 && fraction < 1.0)) {
      throw ConfigError(what + ": loss '" + f + "' is not a fraction in [0, 1)");
    }
    if (!loss.emplace(id, fraction).second) throw ConfigError(what + ": peer " + std::to_string(id) + " twice");
  }
  if (loss.empty()) throw ConfigError(what + ": no peers");
  return loss;
}

std::string format_transport_loss(const TransportLoss& loss) {
  std::ostringstream s;
  for (const auto& [id, fraction] : loss) s << (s.tellp() > 0 ? "," : "") << id << ':' << fraction;
  return s.str();
}

std::pair<std::uint16_t, std::uint16_t> unicast_ports(std::uint32_t domain, std::uint32_t id) {
  // PB 7400, DG 250, PG 2, d1 10 (metatraffic unicast), d3 11 (user unicast).
  const std::uint32_t base = 7400 + 250 * domain + 2 * id;
  return {static_cast<std::uint16_t>(base + 10), static_cast<std::uint16_t>(base + 11)};
}

std::optional<std::uint32_t> participant_id_from_env() {
  const char* env = std::getenv(kParticipantIdEnv);
  if (env == nullptr || *env == '\0') return std::nullopt;
  return parse_id(env, std::string("$") + kParticipantIdEnv);
}

std::optional<TransportLoss> transport_loss_from_env() {
  const char* env = std::getenv(kTransportLossEnv);
  if (env == nullptr || *env == '\0') return std::nullopt;
  return parse_transport_loss(env);
}

}  // namespace covernet::dds
