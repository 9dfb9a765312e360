#include "core/dtn/contact_model.hpp"

namespace covernet::core {

std::uint64_t stable_hash(const std::string& s) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

bool ContactModel::in_outage(const LinkSpec& link, double t) {
  for (const Outage& o : link.outages) {
    if (t >= o.start && t < o.end) return true;
  }
  return false;
}

bool ContactModel::up(const LinkSpec& link, double t, Vec3 a, Vec3 b) {
  if (in_outage(link, t)) return false;
  if (link.range == std::numeric_limits<double>::infinity()) return true;
  const Vec3 d = a - b;
  return dot(d, d) <= link.range * link.range;
}

std::uint64_t ContactModel::first_step_up(const LinkSpec& link, double dt, std::uint64_t from,
                                          std::uint64_t limit) {
  std::uint64_t s = from;
  while (s < limit && in_outage(link, static_cast<double>(s) * dt)) ++s;
  return s;
}

bool ContactModel::lost(const LinkSpec& link, const std::string& from, const std::string& to,
                        std::uint64_t message_key, std::uint64_t step) const {
  if (link.loss <= 0.0) return false;
  if (link.loss >= 1.0) return true;
  std::uint64_t h = mix64(seed_ ^ stable_hash(from));
  h = mix64(h ^ stable_hash(to));
  h = mix64(h ^ message_key);
  h = mix64(h ^ step);
  // 53 high bits -> uniform double in [0, 1)
  const double u = static_cast<double>(h >> 11) * 0x1.0p-53;
  return u < link.loss;
}

}  // namespace covernet::core
