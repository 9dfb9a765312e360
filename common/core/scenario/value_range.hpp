#pragma once
// An allowed range for a number read from a scenario file, with open or
// closed ends, that can describe itself in interval notation ("(0, inf)",
// "[0, 1]") for error messages.

#include <limits>
#include <string>

namespace covernet::core {

class ValueRange {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  ValueRange(double low, bool low_closed, double high, bool high_closed)
      : low_(low), high_(high), low_closed_(low_closed), high_closed_(high_closed) {}

  static ValueRange closed(double low, double high) { return {low, true, high, true}; }
  static ValueRange open(double low, double high) { return {low, false, high, false}; }
  static ValueRange at_least(double low) { return {low, true, kInf, false}; }
  static ValueRange greater_than(double low) { return {low, false, kInf, false}; }
  static ValueRange positive() { return greater_than(0.0); }
  static ValueRange non_negative() { return at_least(0.0); }
  static ValueRange unit() { return closed(0.0, 1.0); }
  // Every finite number.
  static ValueRange any() { return {-kInf, false, kInf, false}; }

  // False for NaN.
  bool contains(double v) const {
    const bool above = low_closed_ ? v >= low_ : v > low_;
    const bool below = high_closed_ ? v <= high_ : v < high_;
    return above && below;
  }

  // Interval notation, e.g. "(0, inf)" or "[0, 1]".
  std::string describe() const;

 private:
  double low_;
  double high_;
  bool low_closed_;
  bool high_closed_;
};

// Shortest text that reads back as the same double: "-3", "0.1", "inf".
std::string format_number(double v);

}  // namespace covernet::core
