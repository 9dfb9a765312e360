#pragma once
// Real packet loss without privileges: a process whose $COVERNET_TRANSPORT_LOSS
// names peers ("ID:FRACTION,ID:FRACTION", ID a peer's DDS participant id) sends
// over Fast DDS's test UDPv4 transport, which drops that fraction of the UDP
// packets addressed to those peers' ports (data, heartbeats, acks and
// discovery alike; DDS retransmits). Participant ids are fixed by
// $COVERNET_PARTICIPANT_ID so the launcher knows every peer's ports.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace covernet::dds {

inline constexpr const char* kParticipantIdEnv = "COVERNET_PARTICIPANT_ID";
inline constexpr const char* kTransportLossEnv = "COVERNET_TRANSPORT_LOSS";

using TransportLoss = std::map<std::uint32_t, double>;  // peer participant id -> fraction dropped

// Throws ConfigError naming the text for anything but "ID:FRACTION[,...]" with
// ids below 120 and fractions in [0, 1).
TransportLoss parse_transport_loss(const std::string& text);
std::string format_transport_loss(const TransportLoss& loss);

// The UDP ports participant `id` of `domain` listens on for unicast
// (metatraffic, user data), by the RTPS port formula.
std::pair<std::uint16_t, std::uint16_t> unicast_ports(std::uint32_t domain, std::uint32_t id);

// From the environment; nullopt when unset. Throws ConfigError when malformed.
std::optional<std::uint32_t> participant_id_from_env();
std::optional<TransportLoss> transport_loss_from_env();

}  // namespace covernet::dds
