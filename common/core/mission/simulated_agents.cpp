#include "core/mission/simulated_agents.hpp"

#include <stdexcept>

#include "core/dtn/memory_bundle_store.hpp"
#include "core/dtn/sqlite_bundle_store.hpp"

namespace covernet::core {

SimulatedAgents::SimulatedAgents(const std::vector<AgentSpec>& specs, const SimulationOptions& options,
                                 const Factory& make)
    : options_(options) {
  if (options.store_dir) std::filesystem::create_directories(*options.store_dir);
  for (const AgentSpec& spec : specs) {
    if (options.store_dir) {
      stores_.push_back(std::make_unique<SqliteBundleStore>(*options.store_dir / (spec.id + ".db")));
    } else {
      stores_.push_back(std::make_unique<MemoryBundleStore>());
    }
    agents_.push_back(make(spec, *stores_.back()));
    ids_.push_back(spec.id);
  }
}

Agent& SimulatedAgents::agent(const std::string& id) const {
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    if (ids_[i] == id) return *agents_[i];
  }
  throw std::invalid_argument("no agent '" + id + "' in this simulation");
}

RunResult SimulatedAgents::run(double dt, std::uint64_t limit_step, const InProcessRunner::LossFn& losses,
                               const InProcessRunner::ObserveFn& observe) const {
  std::vector<Agent*> order;
  for (const auto& a : agents_) order.push_back(a.get());
  InProcessRunner runner(order, dt, limit_step, options_.skip_idle);
  if (losses) runner.on_losses(losses);
  if (observe) runner.on_step_output(observe);
  return runner.run(options_.progress);
}

}  // namespace covernet::core
