// Scatter missions in one process: the scenario file and its errors, the
// agents, a single-drone mission that equals the Fig. 5 experiment's trial 0,
// several drones, and idle skipping that changes nothing.
#include "scatter/scatter_mission.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/scenario/scenario_error.hpp"
#include "scatter/scatter_simulation.hpp"
#include "scenario_error_from.hpp"

using namespace covernet::core;

namespace {

ScatterScenario parse(const std::string& text) { return load_scatter_scenario(YamlReader::parse(text)); }

std::string error_of(const std::string& text) {
  return scenario_error_from([&] { parse(text); }, text).what();
}

const char* const kMinimal = "kind: scatter\n";

}  // namespace

TEST(ScatterScenario, DefaultsAreThePaperSetting) {
  const ScatterScenario s = parse(kMinimal);
  EXPECT_EQ(s.grid, 5);
  EXPECT_EQ(s.spacing, 1.0);
  EXPECT_EQ(s.sensors, 12);
  EXPECT_EQ(s.method, ScatterMethod::smi);
  ASSERT_EQ(s.drone_count(), 1);
  EXPECT_EQ(s.homes[0], (ScatterPoint{2.0, -2.0}));
  EXPECT_EQ(s.kernel.gamma, 1.0);
  EXPECT_EQ(s.kernel.floor, 0.01);
  EXPECT_EQ(s.alpha_x, 0.3);
  EXPECT_EQ(s.alpha_y, 0.2);
}

// SMI's rule: the default lattice; quadrature_order alone asks for
// Gauss-Hermite; both keys keep the lattice; a size that is not a Fibonacci
// number is bad input naming the key.
TEST(ScatterScenario, TheExpectationRuleIsTheLatticeUnlessOnlyAQuadratureIsNamed) {
  EXPECT_EQ(parse(kMinimal).lattice_points, kDefaultSmiLatticePoints);
  const ScatterScenario gh = parse("kind: scatter\nplanner: {quadrature_order: 7}\n");
  EXPECT_EQ(gh.lattice_points, 0);
  EXPECT_EQ(gh.quadrature_order, 7);
  EXPECT_EQ(parse("kind: scatter\nplanner: {quadrature_order: 7, lattice_points: 89}\n").lattice_points, 89);
  EXPECT_EQ(parse("kind: scatter\nplanner: {lattice_points: 0}\n").lattice_points, 0);
  EXPECT_NE(error_of("kind: scatter\nplanner: {lattice_points: 100}\n").find("lattice_points"),
            std::string::npos);
  EXPECT_NE(error_of("kind: scatter\nplanner: {lattice_points: 20000}\n").find("planner.lattice_points"),
            std::string::npos);
}

// SMI's locality: exact below 1,000 candidates by default; both keys are
// read, and a tolerance outside [0, 1) or a count below 1 is bad input
// naming the key.
TEST(ScatterScenario, SmiLocalityKeysAreReadAndChecked) {
  const ScatterScenario defaults = parse(kMinimal);
  EXPECT_EQ(defaults.smi_locality.tolerance, kDefaultSmiTolerance);
  EXPECT_EQ(defaults.smi_locality.from_candidates, kDefaultSmiLocalFrom);
  const ScatterScenario set = parse("kind: scatter\nplanner: {smi_tolerance: 0.001, smi_local_from: 20}\n");
  EXPECT_EQ(set.smi_locality.tolerance, 0.001);
  EXPECT_EQ(set.smi_locality.from_candidates, 20u);
  EXPECT_EQ(parse("kind: scatter\nplanner: {smi_tolerance: 0}\n").smi_locality.tolerance, 0.0);
  for (const char* bad : {"smi_tolerance: 1", "smi_tolerance: -0.1", "smi_tolerance: x"}) {
    EXPECT_NE(error_of(std::string("kind: scatter\nplanner: {") + bad + "}\n").find("planner.smi_tolerance"),
              std::string::npos)
        << bad;
  }
  EXPECT_NE(error_of("kind: scatter\nplanner: {smi_local_from: 0}\n").find("planner.smi_local_from"),
            std::string::npos);
}

TEST(ScatterScenario, ShippedScenariosLoad) {
  const ScatterScenario paper =
      load_scatter_scenario_file(COVERNET_SOURCE_DIR "/deploy/scenarios/scatter-paper.yaml");
  EXPECT_EQ(paper.sensors, 12);
  EXPECT_EQ(paper.drone_count(), 1);
  const ScatterScenario two =
      load_scatter_scenario_file(COVERNET_SOURCE_DIR "/deploy/scenarios/scatter-two-drones.yaml");
  EXPECT_EQ(two.drone_count(), 2);
}

TEST(ScatterScenario, BadKeysAndValuesNameTheKeyAndRange) {
  EXPECT_NE(error_of("kind: scatter\nplaner: {method: smi}\n").find("unknown key 'planer'"),
            std::string::npos);
  EXPECT_NE(error_of("kind: scatter\ngrid: {size: 0}\n").find("grid.size: must be in [1, 30]"),
            std::string::npos);
  EXPECT_NE(error_of("kind: scatter\nplanner: {sensors: 26}\n").find("planner.sensors: must be in [1, 25]"),
            std::string::npos);
  EXPECT_NE(error_of("kind: scatter\nplanner: {method: best}\n").find("planner.method: must be one of"),
            std::string::npos);
  EXPECT_NE(error_of("kind: scatter\nlanding: {alpha_x: -1}\n").find("landing.alpha_x"), std::string::npos);
  EXPECT_NE(error_of("kind: scatter\ndrones: {count: 2, homes: [[0, -2]]}\n")
                .find("drones.homes: needs one home per drone"),
            std::string::npos);
  EXPECT_NE(
      error_of("kind: scatter\ndrones: {homes: [[0, -2, 1]]}\n").find("drones.homes[0]: must be a point"),
      std::string::npos);
  EXPECT_NE(error_of("kind: scatter\ndrones: {speed: 0}\n").find("drones.speed"), std::string::npos);
  EXPECT_NE(error_of("kind: area\n").find("kind"), std::string::npos);
  EXPECT_NE(error_of("kind: scatter\ngp: {epsilon: 0.01}\ngrid: {size: 10}\n").find("gp.epsilon"),
            std::string::npos);
}

TEST(ScatterScenario, FaultsTargetTheDronesAndTheGroundStation) {
  const ScatterScenario s = parse(
      "kind: scatter\ndrones: {count: 2}\nfaults:\n"
      "  - {action: kill, target: ground_station, at: 5, restart_after: 1}\n"
      "  - {action: kill, target: uav1, at: 2, restart_after: 3}\n");
  ASSERT_EQ(s.faults.size(), 2u);
  EXPECT_EQ(s.faults[0].target, "uav1");  // ordered by time
  EXPECT_EQ(s.faults[1].target, "ground_station");
  EXPECT_EQ(s.agent_ids(), (std::vector<std::string>{"uav0", "uav1", "ground_station"}));
  const ScatterMission mission(s);
  std::vector<std::string> started;
  for (const AgentSpec& a : mission.agents()) started.push_back(a.id);
  EXPECT_EQ(s.agent_ids(), started);
  const std::string unknown =
      error_of("kind: scatter\nfaults: [{action: kill, target: gn0, at: 1, restart_after: 1}]\n");
  EXPECT_NE(unknown.find("faults[0].target"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("uav0"), std::string::npos) << unknown;
  EXPECT_NE(error_of("kind: scatter\ntime: {limit: 10}\nfaults: [{action: kill, target: uav0, at: 11, "
                     "restart_after: 1}]\n")
                .find("faults[0].at"),
            std::string::npos);
}

TEST(ScatterMission, AgentsAreTheDronesThenTheGroundStation) {
  const ScatterMission m(parse("kind: scatter\ndrones: {count: 3}\n"));
  ASSERT_EQ(m.agents().size(), 4u);
  EXPECT_EQ(m.agents()[0].id, "uav0");
  EXPECT_EQ(m.agents()[0].role, "uav");
  EXPECT_EQ(m.agents()[2].id, "uav2");
  EXPECT_EQ(m.agents()[3].id, "ground_station");
  EXPECT_EQ(m.agents()[3].role, "ground_station");
}

TEST(ScatterMission, OneDroneEqualsTheExperimentsFirstTrial) {
  for (ScatterMethod method : kScatterMethods) {
    ScatterScenario s = parse("kind: scatter\nseed: 11\n");
    s.method = method;
    const ScatterSimulationResult r = simulate_scatter(s, {});
    ScatterConfig c;
    c.seed = 11;
    c.start = ScatterPoint{2.0, -2.0};
    const ScatterTrial trial = run_scatter_trial(c, method, 0);
    ASSERT_EQ(r.drops.size(), 12u) << to_string(method);
    double cumulative = 0.0;
    for (std::size_t k = 0; k < 12; ++k) {
      EXPECT_EQ(r.drops[k].sensor, k);
      EXPECT_EQ(r.drops[k].target_index, trial.targets[k]) << to_string(method) << " drop " << k;
      EXPECT_EQ(r.drops[k].landed, (Vec3{trial.landings[k].x(), trial.landings[k].y(), 0.0}));
      EXPECT_EQ(r.drops[k].delta, trial.realised_delta[k]);
      cumulative += trial.realised_delta[k];
      EXPECT_DOUBLE_EQ(r.drops[k].cumulative_delta, cumulative);
    }
    EXPECT_EQ(r.summary.drops_made, 12u);
    EXPECT_EQ(r.summary.drops_recorded, 12u);
    EXPECT_FALSE(r.summary.reached_time_limit);
  }
}

TEST(ScatterMission, DropTimesFollowTheFlights) {
  // One drone, speed 1, from (2, -2): commanded at step 1 (t 0.5), received at
  // step 2 (t 1), the centre (2, 2) is 4 m away: dropped at t 5, recorded at 5.5.
  const ScatterSimulationResult r = simulate_scatter(parse("kind: scatter\nplanner: {sensors: 2}\n"), {});
  ASSERT_EQ(r.drops.size(), 2u);
  EXPECT_EQ(r.drops[0].t, 5.5);
  // Home again at t 9, waiting seen at 9.5, second flight from t 10.
  const double d = distance(r.drops[1].target, Vec3{2.0, -2.0, 0.0});
  EXPECT_NEAR(r.drops[1].t, std::ceil((10.0 + d) / 0.5 - 1e-9) * 0.5 + 0.5, 1e-12);
  // The mission ends when the last drone is home and the station has read so.
  EXPECT_NEAR(r.summary.sim_end, std::ceil((r.drops[1].t - 0.5 + d) / 0.5 - 1e-9) * 0.5 + 0.5, 1e-12);
  // The clock skipped the flights: far fewer steps than sim_end / dt.
  EXPECT_LT(r.summary.steps_executed, 20u);
}

TEST(ScatterMission, SeveralDronesShareTheWorkAndRecordEveryDrop) {
  const ScatterScenario s = parse("kind: scatter\ndrones: {count: 3, homes: [[0, -2], [2, -2], [4, -2]]}\n");
  const ScatterSimulationResult r = simulate_scatter(s, {});
  ASSERT_EQ(r.drops.size(), 12u);
  std::set<std::string> drones;
  std::set<std::uint64_t> sensors;
  for (const ScatterDrop& d : r.drops) {
    drones.insert(d.drone);
    sensors.insert(d.sensor);
  }
  EXPECT_EQ(drones.size(), 3u);
  EXPECT_EQ(sensors.size(), 12u);
  EXPECT_EQ(r.summary.drops_made, 12u);
  // Three drones finish sooner than one.
  ScatterScenario one = s;
  one.homes = {ScatterPoint{2.0, -2.0}};
  EXPECT_LT(r.summary.sim_end, simulate_scatter(one, {}).summary.sim_end);
}

TEST(ScatterMission, SkippingIdleStepsChangesNothing) {
  const ScatterScenario s = parse("kind: scatter\ndrones: {count: 2, homes: [[0, -2], [4, -2]]}\n");
  SimulationOptions every;
  every.skip_idle = false;
  const ScatterSimulationResult skipped = simulate_scatter(s, {});
  const ScatterSimulationResult full = simulate_scatter(s, every);
  EXPECT_EQ(skipped.drops, full.drops);
  EXPECT_EQ(skipped.summary.sim_end, full.summary.sim_end);
  EXPECT_LT(skipped.summary.steps_executed, full.summary.steps_executed);
}

TEST(ScatterMission, StopsAtTheTimeLimit) {
  const ScatterSimulationResult r = simulate_scatter(parse("kind: scatter\ntime: {limit: 20}\n"), {});
  EXPECT_TRUE(r.summary.reached_time_limit);
  EXPECT_LT(r.drops.size(), 12u);
}

TEST(ScatterDropCsv, RoundTripsExactly) {
  ScatterDrop d{
      3,         "uav1", 7, Vec3{1.0, 2.0, 0.0}, Vec3{0.1 + 0.2, -1.0 / 3.0, 0.0}, 0.123456789012345678,
      1.0 / 7.0, 12.5};
  const auto back = scatter_drops_from_csv(scatter_drops_csv({d, d}));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0], d);
  EXPECT_THROW(scatter_drops_from_csv("t,mscr\n"), std::runtime_error);
  EXPECT_THROW(scatter_drops_from_csv(scatter_drop_csv_header() + "1,uav0,x,0,0,0,0,0,0,0\n"),
               std::runtime_error);
}
