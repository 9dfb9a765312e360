#pragma once
// The ground station's MSCR history: one row per step in which the MSCR
// changed, and the threshold-crossing times summaries report. `sim` and `run`
// write it with the same formatter, which is what makes their mscr.csv
// byte-comparable.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace covernet::core {

struct MscrRow {
  double t = 0.0;
  double mscr = 0.0;
  std::vector<double> ratios;  // r_1..r_N
  std::uint64_t delivered = 0;
};

class MscrTimeline {
 public:
  explicit MscrTimeline(int depth) : depth_(depth) {}

  void append(MscrRow row) { rows_.push_back(std::move(row)); }
  const std::vector<MscrRow>& rows() const { return rows_; }
  int depth() const { return depth_; }

  // First time the MSCR reached `threshold` (1.0 means every block, within 1e-9).
  std::optional<double> first_time_at_least(double threshold) const;

  std::string csv_header() const;
  static std::string csv_row(const MscrRow& row);
  std::string to_csv() const;
  // Reads what to_csv wrote; throws std::runtime_error naming the line otherwise.
  static MscrTimeline from_csv(const std::string& text);

 private:
  int depth_;
  std::vector<MscrRow> rows_;
};

}  // namespace covernet::core
