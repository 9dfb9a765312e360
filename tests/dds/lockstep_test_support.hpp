#pragma once
// What the in-process lockstep restart tests share: the run's clock key, as
// the launcher would make it, a temporary folder for the agents' logs, and
// one agent "process" (participant, host and its thread).

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "core/dtn/store_batch.hpp"
#include "core/lockstep/published_steps_log.hpp"
#include "dds/lockstep_agent_host.hpp"
#include "dds/mac_key.hpp"
#include "dds/participant.hpp"

namespace covernet::test {

inline const dds::MacKey& lockstep_run_key() {
  static const dds::MacKey key = dds::MacKey::random();
  return key;
}

struct LockstepTempDir {
  LockstepTempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "covernet-lockstep-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp");
    path = pattern;
  }
  ~LockstepTempDir() { std::filesystem::remove_all(path); }
  LockstepTempDir(const LockstepTempDir&) = delete;
  LockstepTempDir& operator=(const LockstepTempDir&) = delete;
  std::filesystem::path path;
};

// An agent `Agent(id, args...)` hosted on its own participant until the
// incarnation is destroyed, which deletes the participant: its writers'
// histories go, as a killed process's do. A host that ends with an error (a
// test's "kill") just leaves its thread: the incarnation is then dead.
template <class Agent>
class Incarnation {
 public:
  template <class... AgentArgs>
  Incarnation(const std::string& id, core::PublishedStepsLog* log,
              const std::vector<core::Batchable*>& stores, AgentArgs&&... agent_args)
      : participant_(std::make_unique<dds::Participant>(
            dds::ParticipantOptions{.name = dds::participant_name_for(id)})),
        agent_(id, std::forward<AgentArgs>(agent_args)...),
        host_(*participant_, agent_, dds::ClockMode::lockstep, lockstep_run_key().derive(id)) {
    host_.keep_published_steps(log, stores);
    host_.stop_when(&stop_);
    thread_ = std::thread([this] {
      try {
        host_.run();
      } catch (const std::runtime_error&) {
      }
    });
  }
  ~Incarnation() {
    stop_ = true;
    thread_.join();
  }
  Incarnation(const Incarnation&) = delete;
  Incarnation& operator=(const Incarnation&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::unique_ptr<dds::Participant> participant_;
  Agent agent_;
  dds::LockstepAgentHost host_;
  std::thread thread_;
};

}  // namespace covernet::test
