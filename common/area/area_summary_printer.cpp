#include "area/area_summary_printer.hpp"

#include <cstdio>

namespace covernet::core {

namespace {
std::string seconds(const std::optional<double>& t) {
  if (!t) return "never";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", *t);
  return buf;
}
}  // namespace

void print_area_summary(std::ostream& out, const MissionSummary& s, const std::string& dir) {
  char buf[160];
  out << "mission  " << s.scenario << " (" << s.mode << ", " << s.processes << " process"
      << (s.processes == 1 ? "" : "es") << ")\n";
  std::snprintf(buf, sizeof buf,
                "reports  generated %llu, delivered %llu, duplicates dropped %llu, "
                "retransmissions %llu\n",
                static_cast<unsigned long long>(s.generated), static_cast<unsigned long long>(s.delivered),
                static_cast<unsigned long long>(s.duplicates_dropped),
                static_cast<unsigned long long>(s.retransmissions));
  out << buf;
  std::snprintf(buf, sizeof buf, "MSCR     final %.4f; reached 0.5 at %s, 0.85 at %s, 1.0 at %s\n",
                s.final_mscr, seconds(s.t_mscr_05).c_str(), seconds(s.t_mscr_085).c_str(),
                seconds(s.t_mscr_10).c_str());
  out << buf;
  out << run_end_lines(s);
  out << "plot     " << dir << "/mscr.svg\n";
}

}  // namespace covernet::core
