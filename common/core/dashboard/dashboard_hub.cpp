#include "core/dashboard/dashboard_hub.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/dashboard/sse_frame.hpp"

namespace covernet::core {

DashboardHub::DashboardHub(DashboardHubOptions options)
    : options_(std::move(options)), state_(options_.mode) {
  if (!options_.log_path.empty()) {
    std::filesystem::create_directories(options_.log_path.parent_path());
    log_.open(options_.log_path, std::ios::app);
    if (!log_) throw std::runtime_error("cannot write the dashboard event log " + options_.log_path.string());
  }
  worker_ = std::thread([this] { work(); });
}

DashboardHub::~DashboardHub() {
  {
    std::lock_guard lock(ingest_mutex_);
    stopping_ = true;
  }
  ingest_ready_.notify_all();
  worker_.join();
  std::lock_guard lock(state_mutex_);
  for (const auto& c : clients_) c->close();
}

void DashboardHub::publish(std::string kind, double t, nlohmann::json fields) {
  {
    std::lock_guard lock(ingest_mutex_);
    DashboardEvent e;
    e.kind = std::move(kind);
    e.t = t;
    e.fields = std::move(fields);
    ingest_.push_back(std::move(e));
    ++published_;
  }
  ingest_ready_.notify_one();
}

void DashboardHub::flush() {
  std::unique_lock lock(ingest_mutex_);
  const std::uint64_t target = published_;
  drained_.wait(lock, [&] { return applied_ >= target; });
}

void DashboardHub::work() {
  std::vector<DashboardEvent> batch;
  for (;;) {
    {
      std::unique_lock lock(ingest_mutex_);
      ingest_ready_.wait(lock, [&] { return stopping_ || !ingest_.empty(); });
      if (ingest_.empty() && stopping_) return;
      batch.swap(ingest_);
    }
    {
      std::lock_guard lock(state_mutex_);
      for (DashboardEvent& e : batch) {
        e.seq = state_.seq() + 1;
        state_.apply(e);
        const std::string line = to_json_line(e);
        if (log_.is_open()) log_ << line << '\n';
        const std::string frame = sse_frame(line, {}, e.seq);
        for (const auto& c : clients_) c->push(frame);
      }
    }
    if (log_.is_open()) log_.flush();
    {
      std::lock_guard lock(ingest_mutex_);
      applied_ += batch.size();
    }
    drained_.notify_all();
    batch.clear();
  }
}

DashboardHub::Subscription DashboardHub::subscribe() {
  std::lock_guard lock(state_mutex_);
  Subscription s{std::make_shared<ClientQueue>(options_.client_capacity),
                 sse_frame(state_.snapshot().dump(), "snapshot", state_.seq())};
  clients_.push_back(s.queue);
  return s;
}

void DashboardHub::unsubscribe(const std::shared_ptr<ClientQueue>& queue) {
  std::lock_guard lock(state_mutex_);
  queue->close();
  clients_.erase(std::remove(clients_.begin(), clients_.end(), queue), clients_.end());
}

std::string DashboardHub::snapshot_frame() const {
  std::lock_guard lock(state_mutex_);
  return sse_frame(state_.snapshot().dump(), "snapshot", state_.seq());
}

std::string DashboardHub::state_json() const {
  std::lock_guard lock(state_mutex_);
  return state_.snapshot().dump();
}

std::size_t DashboardHub::client_count() const {
  std::lock_guard lock(state_mutex_);
  return clients_.size();
}

}  // namespace covernet::core
