#pragma once
// A union of open time intervals kept as disjoint, sorted pieces, built by
// incremental insertion. Used for the time a monitoring point is covered:
// camera segments may arrive one at a time (online, at the ground station), so
// insertion is O(log n + pieces merged) and the total measure is kept up to date.
//
// Pieces that overlap or touch are merged. Touching open intervals (a, b) and
// (b, c) miss the single instant b; merging them changes no measure and keeps
// the piece count proportional to distinct coverage periods, not to segments.

#include <cstddef>
#include <map>
#include <vector>

namespace covernet::core {

// The open interval (begin, end); empty unless begin < end.
struct TimeInterval {
  double begin = 0.0;
  double end = 0.0;
  double length() const { return end > begin ? end - begin : 0.0; }
  friend bool operator==(TimeInterval, TimeInterval) = default;
};

class IntervalUnion {
 public:
  // Adds (begin, end). Empty intervals (begin >= end) change nothing. Throws
  // std::invalid_argument for non-finite bounds.
  void insert(double begin, double end);
  void insert(TimeInterval interval) { insert(interval.begin, interval.end); }
  void insert(const IntervalUnion& other);

  // Total length of the union; O(1).
  double measure() const { return measure_; }
  // Length of the union inside [low, high]; O(log n + pieces in the window).
  double measure_within(double low, double high) const;
  // True if t lies inside a piece (a merged touching point counts as inside).
  bool contains(double t) const;

  std::size_t piece_count() const { return pieces_.size(); }
  bool empty() const { return pieces_.empty(); }
  // The disjoint pieces in ascending order.
  std::vector<TimeInterval> pieces() const;
  void clear();

 private:
  std::map<double, double> pieces_;  // begin -> end, disjoint and non-touching
  double measure_ = 0.0;
};

}  // namespace covernet::core
