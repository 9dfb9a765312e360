#include "process/stop_signal.hpp"

namespace covernet::process {

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop = true; }
}  // namespace

const std::atomic<bool>& install_stop_signal(std::initializer_list<int> signals) {
  for (int s : signals) std::signal(s, on_stop_signal);
  return g_stop;
}

}  // namespace covernet::process
