#include "scatter/planner/scatter_target_chooser.hpp"

#include <sstream>
#include <stdexcept>

#include "scatter/planner/mi_greedy.hpp"
#include "scatter/planner/scatter_random.hpp"

namespace covernet::core {

ScatterTargetChooser::ScatterTargetChooser(ScatterMethod method, const std::vector<ScatterPoint>& candidates,
                                           const RbfKernel& kernel, const std::vector<LandingModel>& drones,
                                           const std::vector<QuadratureNode>& smi_rule, std::uint64_t seed,
                                           const SmiLocality& smi_locality)
    : method_(method),
      centre_(centre_candidate(candidates)),
      choices_(scatter_choice_seed(scatter_trial_seed(seed, 0))) {
  if (method_ != ScatterMethod::smi) return;
  // Drones sharing a home share a landing model, hence the same nodes.
  std::vector<std::shared_ptr<const SmiNodes>> nodes;
  for (std::size_t i = 0; i < drones.size(); ++i) {
    std::shared_ptr<const SmiNodes> shared;
    for (std::size_t j = 0; j < i && !shared; ++j) {
      if (drones[j].start == drones[i].start && drones[j].alpha_x == drones[i].alpha_x &&
          drones[j].alpha_y == drones[i].alpha_y && drones[j].beta == drones[i].beta) {
        shared = nodes[j];
      }
    }
    if (!shared)
      shared = std::make_shared<const SmiNodes>(candidates, kernel, drones[i], smi_rule, smi_locality);
    nodes.push_back(shared);
    smi_.push_back(std::make_unique<SmiPlanner>(shared, SmiObjective::expected_delta));
  }
}

std::size_t ScatterTargetChooser::next(const ScatterGp& gp, std::size_t drone, std::size_t sensor,
                                       const std::set<std::size_t>& pending) {
  std::vector<std::size_t> open;
  for (std::size_t c : gp.unselected()) {
    if (!pending.contains(c)) open.push_back(c);
  }
  if (open.empty()) throw std::logic_error("ScatterTargetChooser: no open candidate");
  if (method_ == ScatterMethod::random) return open[uniform_index(choices_, open.size())];
  if (sensor == 0 && !gp.selected(centre_) && !pending.contains(centre_)) return centre_;

  if (method_ == ScatterMethod::smi) return smi_.at(drone)->next(gp, open);
  std::vector<double> gains;
  for (std::size_t c : open) gains.push_back(gp.delta_at_candidate(c));
  return open[argmax_lowest_id(open, gains)];
}

std::string ScatterTargetChooser::random_state() const {
  std::ostringstream out;
  out << choices_;
  return out.str();
}

void ScatterTargetChooser::restore_random_state(const std::string& state) {
  std::istringstream in(state);
  in >> choices_;
  if (!in) throw std::runtime_error("scatter planner: saved random state is unreadable");
}

}  // namespace covernet::core
