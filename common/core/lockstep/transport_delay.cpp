#include "core/lockstep/transport_delay.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/dtn/contact_model.hpp"

namespace covernet::core {

TransportDelayModel::TransportDelayModel(std::uint64_t seed, double repair_round_s)
    : seed_(seed), repair_round_s_(repair_round_s) {}

TransportDelay TransportDelayModel::delay(const std::string& link, const TransportImpairment& impairment,
                                          std::uint64_t message_key, std::size_t bytes, double now_s) {
  if (!(impairment.packet_loss >= 0.0 && impairment.packet_loss < 1.0)) {
    throw std::invalid_argument("packet loss on " + link + " must be in [0, 1)");
  }
  TransportDelay d;
  const std::uint64_t base = mix64(seed_ ^ mix64(stable_hash(link) ^ mix64(message_key)));
  while (d.repairs < kMaxRepairs) {
    // Uniform in [0, 1) from the top 53 bits.
    const double u = static_cast<double>(mix64(base + d.repairs) >> 11) * 0x1.0p-53;
    if (u >= impairment.packet_loss) break;
    ++d.repairs;
  }
  double through = now_s;
  if (impairment.bandwidth > 0.0) {
    double& free_at = link_free_at_[link];
    through = std::max(now_s, free_at) + static_cast<double>(bytes) / impairment.bandwidth;
    free_at = through;
  }
  d.seconds = (through - now_s) + d.repairs * repair_round_s_;
  return d;
}

}  // namespace covernet::core
