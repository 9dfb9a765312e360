#include "core/coverage/interval_union.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

namespace covernet::core {

void IntervalUnion::insert(double begin, double end) {
  if (!std::isfinite(begin) || !std::isfinite(end)) {
    throw std::invalid_argument("interval union: interval bounds must be finite");
  }
  if (!(begin < end)) return;

  // First piece that could overlap or touch: the last one starting at or
  // before `begin`, if it reaches `begin`; otherwise the first after it.
  auto it = pieces_.upper_bound(begin);
  if (it != pieces_.begin()) {
    auto before = std::prev(it);
    if (before->second >= begin) it = before;
  }
  // Absorb every piece that starts at or before the new end.
  while (it != pieces_.end() && it->first <= end) {
    begin = std::min(begin, it->first);
    end = std::max(end, it->second);
    measure_ -= it->second - it->first;
    it = pieces_.erase(it);
  }
  pieces_.emplace_hint(it, begin, end);
  measure_ += end - begin;
}

void IntervalUnion::insert(const IntervalUnion& other) {
  for (const auto& [b, e] : other.pieces_) insert(b, e);
}

double IntervalUnion::measure_within(double low, double high) const {
  if (!(low < high)) return 0.0;
  double total = 0.0;
  auto it = pieces_.upper_bound(low);
  if (it != pieces_.begin()) --it;
  for (; it != pieces_.end() && it->first < high; ++it) {
    const double b = std::max(it->first, low);
    const double e = std::min(it->second, high);
    if (e > b) total += e - b;
  }
  return total;
}

bool IntervalUnion::contains(double t) const {
  auto it = pieces_.upper_bound(t);
  if (it == pieces_.begin()) return false;
  --it;
  return it->first < t && t < it->second;
}

std::vector<TimeInterval> IntervalUnion::pieces() const {
  std::vector<TimeInterval> out;
  out.reserve(pieces_.size());
  for (const auto& [b, e] : pieces_) out.push_back({b, e});
  return out;
}

void IntervalUnion::clear() {
  pieces_.clear();
  measure_ = 0.0;
}

}  // namespace covernet::core
