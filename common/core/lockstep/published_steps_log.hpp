#pragma once
// What a process published in its last two steps: the encoded envelopes and
// step-done reports, as opaque bytes, in a SQLite file of its own. A process
// killed after publishing takes its writers' histories with it, so a peer
// that was restarting at that moment never receives those envelopes; the
// process's successor reads this log and publishes them (and its last report)
// again. Two steps, because a receiver consumes the envelopes of step p in
// the next executed step k, and the sender may have finished k too by then.
// Written after the agent's step and before its store writes become durable
// (the host holds the store's commit until then), so that every committed
// step is logged; a step logged but not committed is run again after a
// restart, and its new version replaces the logged one.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace covernet::core {

struct LoggedStep {
  std::uint64_t step = 0;
  std::vector<std::string> envelopes;  // encoded, in publishing order
  std::string report;                  // encoded step-done report
  friend bool operator==(const LoggedStep&, const LoggedStep&) = default;
};

class PublishedStepsLog {
 public:
  static constexpr std::int32_t kApplicationId = 0x434e5053;  // "CNPS"
  static constexpr std::int32_t kSchemaVersion = 1;
  static constexpr std::size_t kStepsKept = 2;

  // Opens (or creates) the log at `path`; throws std::runtime_error naming the
  // file if it cannot, or if it is not a published-steps log.
  explicit PublishedStepsLog(const std::filesystem::path& path);
  ~PublishedStepsLog();
  PublishedStepsLog(const PublishedStepsLog&) = delete;
  PublishedStepsLog& operator=(const PublishedStepsLog&) = delete;

  // Adds a step (later than every logged one, or the newest again, which it
  // then replaces) and forgets all but the newest kStepsKept, durably (one
  // transaction). Throws std::logic_error for a step older than the newest.
  void save(const LoggedStep& step);
  // The logged steps, oldest first; empty on a new file.
  std::vector<LoggedStep> load() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace covernet::core
