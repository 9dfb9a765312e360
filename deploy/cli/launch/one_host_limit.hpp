#pragma once
// How many processes `covernet run` can start on this one machine, and the
// refusal, before anything starts, of a mission that needs more. The
// launcher starts one process per agent and has the clock's participant itself.

#include <cstddef>
#include <string>

namespace covernet::cli {

// DDS participants one host can run per domain: participant ids 0..119. The
// RTPS port formula (7400 + 250 * domain + 10 + 2 * id, and + 11) fits no
// more below the next domain's ports, and the default profile's discovery
// reaches exactly these (maxInitialPeersRange 120 in
// deploy/fastdds/covernet-localhost.xml; a test keeps the two equal).
inline constexpr std::size_t kParticipantsPerHost = 120;

// The processes a run of `agents` agents has on the bus: one per agent and the clock.
std::size_t run_processes(std::size_t agents);

// The most processes one machine can hold: kParticipantsPerHost, or with
// --netns (one namespace, hence one network stack, each) the hosts the
// namespace subnet has addresses for.
std::size_t one_host_limit(bool netns);

// "" if a run of `agents` agents fits on this machine, else what the
// refusal says: the count, the limit, and the way out (several hosts with a
// Discovery Server and `covernet run --no-spawn`, docs/deploy.md).
std::string too_large_for_one_host(std::size_t agents, bool netns);

// With a host plan (--hosts), each host of it must fit on its own: "" if its
// `agents`, with the launcher's clock and the Discovery Server if they run
// there, fit in one host's participant ids, else the refusal naming the host and the count.
std::string host_over_limit(const std::string& host, std::size_t agents, bool clock, bool discovery_server);

}  // namespace covernet::cli
