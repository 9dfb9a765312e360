#include "core/dashboard/link_packets.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace covernet::core {

nlohmann::json to_json(const std::vector<LinkPackets>& links) {
  nlohmann::json out = nlohmann::json::array();
  for (const LinkPackets& l : links) {
    out.push_back(
        {{"link", l.link}, {"a", l.a}, {"b", l.b}, {"packets_sent", l.sent}, {"packets_dropped", l.dropped}});
  }
  return out;
}

std::vector<LinkPackets> link_packets_from_json(const nlohmann::json& j) {
  if (!j.is_array()) throw std::runtime_error("link packets: a JSON array expected");
  std::vector<LinkPackets> links;
  try {
    for (const nlohmann::json& l : j) {
      links.push_back({l.at("link").get<std::string>(), l.at("a").get<std::string>(),
                       l.at("b").get<std::string>(), l.at("packets_sent").get<std::uint64_t>(),
                       l.at("packets_dropped").get<std::uint64_t>()});
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("link packets: ") + e.what());
  }
  return links;
}

void write_link_packets(const std::filesystem::path& path, const std::vector<LinkPackets>& links) {
  std::filesystem::create_directories(path.parent_path());
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out << to_json(links).dump() << "\n";
    if (!out) throw std::runtime_error("cannot write " + partial.string());
  }
  std::filesystem::rename(partial, path);
}

std::vector<LinkPackets> read_link_packets(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return link_packets_from_json(nlohmann::json::parse(text.str()));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

nlohmann::json with_packets(nlohmann::json links, const std::vector<LinkPackets>& packets) {
  for (nlohmann::json& l : links) {
    const std::string a = l.value("a", "");
    const std::string b = l.value("b", "");
    for (const LinkPackets& p : packets) {
      if (!((p.a == a && p.b == b) || (p.a == b && p.b == a))) continue;
      l["link"] = p.link;
      l["packets_sent"] = p.sent;
      l["packets_dropped"] = p.dropped;
      l["packet_loss"] = p.sent == 0
                             ? nlohmann::json()
                             : nlohmann::json(static_cast<double>(p.dropped) / static_cast<double>(p.sent));
    }
  }
  return links;
}

}  // namespace covernet::core
