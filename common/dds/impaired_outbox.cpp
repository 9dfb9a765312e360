#include "dds/impaired_outbox.hpp"

#include <algorithm>

#include "core/dtn/contact_model.hpp"

namespace covernet::dds {

void ImpairedOutbox::impair(ImpairmentOf impairment_of, std::uint64_t seed) {
  impairment_of_ = std::move(impairment_of);
  model_.emplace(seed);
}

bool ImpairedOutbox::plan(const msg::Envelope& e, std::size_t bytes) {
  if (model_) {
    const core::TransportImpairment imp = impairment_of_(e.to());
    if (imp.any()) {
      const Clock::time_point now = Clock::now();
      const std::string link = e.from() + ">" + e.to();
      const double now_s = std::chrono::duration<double>(now - start_).count();
      const core::TransportDelay d = model_->delay(link, imp, core::mix64(e.step()) ^ e.seq(), bytes, now_s);
      Clock::time_point due =
          now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(d.seconds));
      Clock::time_point& last = link_last_due_[link];
      due = std::max(due, last);
      last = due;
      if (due > now) {
        held_.emplace(due, e);
        ++delayed_;
        return true;
      }
    }
  }
  now_.push_back(e);
  return false;
}

void ImpairedOutbox::send_planned() {
  for (const msg::Envelope& e : now_) writers_.write(e);
  now_.clear();
  flush();
}

void ImpairedOutbox::flush() {
  const Clock::time_point now = Clock::now();
  while (!held_.empty() && held_.begin()->first <= now) {
    writers_.write(held_.begin()->second);
    held_.erase(held_.begin());
  }
}

std::chrono::nanoseconds ImpairedOutbox::wait_bound(std::chrono::nanoseconds cap) const {
  if (held_.empty()) return cap;
  const auto until = held_.begin()->first - Clock::now();
  return std::clamp(std::chrono::duration_cast<std::chrono::nanoseconds>(until), std::chrono::nanoseconds(0),
                    cap);
}

}  // namespace covernet::dds
