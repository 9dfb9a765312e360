#include "commands/experiment_command.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include "area/area_scenario.hpp"
#include "area/experiment_chart.hpp"
#include "area/experiment_table.hpp"
#include "area/mission_summary.hpp"
#include "core/mission/run_folder.hpp"
#include "core/scenario/scenario_error.hpp"
#include "core/scenario/scenario_sweep.hpp"
#include "exit_codes.hpp"
#include "launch/child_process.hpp"
#include "launch/readable_file_check.hpp"

namespace covernet::cli {

namespace {
namespace fs = std::filesystem;

struct ExperimentOptions {
  std::string scenario;
  std::vector<std::string> sweeps;
  int repeat = 1;
  std::string engine = "run";
  std::string mode = "lockstep";
  std::string rate;  // real time: passed on as given
  bool netns = false;
  std::string out;
  bool quiet = false;
  bool force = false;
};

// For the chart's title: an effect measured in real time over real packets
// is not the same claim as one from the deterministic engines.
std::string how_it_ran(const ExperimentOptions& o) {
  if (o.engine == "sim") return " (sim)";
  std::string how = o.mode == "realtime" ? "real time" + (o.rate.empty() ? std::string() : ", rate " + o.rate)
                                         : std::string("lockstep");
  if (o.netns) how += ", real packet loss (netns)";
  return " (" + how + ")";
}

// Runs `argv` with stdout and stderr into `log`; returns its exit status.
int run_child(const std::vector<std::string>& argv, const fs::path& log) {
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + log.string());
  // SIGTERM if the experiment dies: a `covernet run` then stops its agents and
  // removes its namespaces itself (its agents die with it in any case).
  const pid_t pid = start_child(argv, ChildSetup{.output_fd = fd, .death_signal = SIGTERM});
  close(fd);
  if (pid < 0) throw std::runtime_error("fork failed");
  return exit_code_of(wait_for_child(pid));
}

struct PreparedRun {
  std::size_t setting = 0;
  int repeat = 0;
  fs::path dir;       // the run's folder, made by the `covernet` child
  fs::path scenario;  // beside it: the child refuses a folder it did not make
  fs::path log;
  std::string scenario_text;
};

// A setting's label names its folder; its values come from the command line,
// so they pass safe_file_name ("x/../../victim" stays inside --out). Two
// settings whose folders would be one are refused. Empty, or why not.
std::string folder_clash(const std::vector<core::SweepSetting>& grid) {
  std::map<std::string, std::string> label_of_folder;
  for (const core::SweepSetting& setting : grid) {
    const std::string folder = core::safe_file_name(setting.label());
    const auto [it, fresh] = label_of_folder.emplace(folder, setting.label());
    if (!fresh) {
      return "--sweep settings '" + it->second + "' and '" + setting.label() + "' would share the folder '" +
             folder + "'; choose values that differ in letters or digits";
    }
  }
  return {};
}

int run_experiment(const ExperimentOptions& o) {
  const char* me = "covernet experiment";
  std::vector<core::SweepAxis> axes;
  std::vector<core::SweepSetting> grid;
  try {
    for (const std::string& s : o.sweeps) axes.push_back(core::parse_sweep_axis(s));
    grid = core::sweep_grid(axes);
  } catch (const std::invalid_argument& e) {
    std::cerr << me << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  if (o.netns && o.engine == "sim") {
    std::cerr << me << ": --netns applies to --engine run only (sim has no network)\n";
    return kExitBadInput;
  }

  // Every setting is validated before anything runs: a typo in the third
  // value must not surface after an hour of runs.
  YAML::Node document;
  try {
    document = core::YamlReader::load_file(o.scenario).node();
  } catch (const core::ScenarioError& e) {
    std::cerr << me << ": " << e.located(o.scenario) << "\n";
    return kExitBadInput;
  }
  if (const std::string clash = folder_clash(grid); !clash.empty()) {
    std::cerr << me << ": " << clash << "\n";
    return kExitBadInput;
  }
  const fs::path out(o.out);
  std::vector<PreparedRun> runs;
  std::string scenario_name;
  for (std::size_t s = 0; s < grid.size(); ++s) {
    for (int r = 0; r < o.repeat; ++r) {
      YAML::Node doc = YAML::Clone(document);
      core::AreaScenario scenario;
      try {
        for (const auto& [key, value] : grid[s].assignments) core::apply_override(doc, key, value);
        scenario = core::load_area_scenario(core::YamlReader(doc));
        // Repeats differ in their seed, hence in the loss draws.
        if (r > 0) {
          core::apply_override(doc, "seed", std::to_string(scenario.seed + static_cast<std::uint64_t>(r)));
          scenario = core::load_area_scenario(core::YamlReader(doc));
        }
      } catch (const core::ScenarioError& e) {
        std::cerr << me << ": " << o.scenario << " with --sweep " << grid[s].label() << ": " << e.what()
                  << "\n";
        return kExitBadInput;
      }
      if (scenario_name.empty()) {
        scenario_name = scenario.name.empty() ? fs::path(o.scenario).stem().string() : scenario.name;
      }
      if (!doc["name"]) doc["name"] = scenario_name;
      const fs::path setting_dir = out / core::safe_file_name(grid[s].label());
      const std::string repeat = std::to_string(r);
      YAML::Emitter emitter;
      emitter << doc;
      PreparedRun run{s,
                      r,
                      setting_dir / repeat,
                      setting_dir / (repeat + ".scenario.yaml"),
                      setting_dir / (repeat + ".log"),
                      std::string(emitter.c_str()) + "\n"};
      runs.push_back(run);
    }
  }
  // Only now that every setting is valid: a refused sweep leaves --out as it was.
  try {
    core::prepare_run_folder(out, o.force);
  } catch (const core::RunFolderError& e) {
    std::cerr << me << ": --out " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    for (const PreparedRun& run : runs) core::write_text_file(run.scenario, run.scenario_text);
  } catch (const std::runtime_error& e) {
    std::cerr << me << ": " << e.what() << "\n";
    return kExitFailure;
  }

  const std::string loss_kind = o.netns ? "netns" : "emulated";
  std::vector<std::vector<nlohmann::json>> summaries(grid.size());
  std::vector<core::MscrTimeline> curves;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const PreparedRun& run = runs[i];
    std::vector<std::string> argv{self, o.engine, run.scenario.string(), "--out", run.dir.string(), "-q"};
    if (o.engine == "run") {
      argv.insert(argv.end(), {"--mode", o.mode});
      if (!o.rate.empty()) argv.insert(argv.end(), {"--rate", o.rate});
      if (o.netns) argv.push_back("--netns");
    }
    if (!o.quiet) {
      std::fprintf(stderr, "[%zu/%zu] %s, repeat %d ... ", i + 1, runs.size(),
                   grid[run.setting].label().c_str(), run.repeat);
      std::fflush(stderr);
    }
    const fs::path& log = run.log;
    const int status = run_child(argv, log);
    if (status != 0) {
      if (!o.quiet) std::fprintf(stderr, "failed\n");
      std::cerr << me << ": `covernet " << o.engine << "` for " << grid[run.setting].label() << " repeat "
                << run.repeat << " exited with " << status << "; log: " << log.string() << "\n";
      return kExitFailure;
    }
    nlohmann::json summary;
    try {
      summary = nlohmann::json::parse(core::read_text_file(run.dir / "summary.json"));
      if (run.repeat == 0) {
        curves.push_back(core::MscrTimeline::from_csv(core::read_text_file(run.dir / "mscr.csv")));
      }
    } catch (const std::exception& e) {
      std::cerr << me << ": " << run.dir.string() << ": " << e.what() << "\n";
      return kExitFailure;
    }
    if (!o.quiet) {
      const nlohmann::json& t = summary["t_mscr_1.0"];
      std::fprintf(stderr, "delivered %s / %s, MSCR 1.0 at %s s, wall %.1f s\n",
                   summary["delivered"].dump().c_str(), summary["generated"].dump().c_str(),
                   t.is_null() ? "never" : t.dump().c_str(), summary.value("wall_s", 0.0));
    }
    summaries[run.setting].push_back(std::move(summary));
  }

  std::vector<std::string> labels;
  std::vector<std::vector<std::string>> values;
  std::vector<std::string> keys;
  for (const core::SweepAxis& a : axes) keys.push_back(a.key);
  for (const core::SweepSetting& s : grid) {
    labels.push_back(s.label());
    std::vector<std::string> v;
    for (const auto& [key, value] : s.assignments) v.push_back(value);
    values.push_back(v);
  }
  try {
    const std::vector<core::SettingResult> rows = core::tabulate_experiment(labels, summaries, loss_kind);
    core::write_text_file(out / "experiment.csv", core::experiment_csv(rows));
    core::write_text_file(out / "experiment.md", core::experiment_markdown(rows, scenario_name));
    core::write_text_file(out / "experiment.svg",
                          core::experiment_svg(rows, curves, core::experiment_axis(keys, values),
                                               scenario_name + how_it_ran(o)));
  } catch (const std::exception& e) {
    std::cerr << me << ": " << e.what() << "\n";
    return kExitFailure;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "experiment: " << grid.size() << " setting(s) x " << o.repeat << " repeat(s) in " << wall
            << " s wall; " << (out / "experiment.md").string() << ", experiment.csv, experiment.svg\n";
  return kExitOk;
}
}  // namespace

void register_experiment_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ExperimentOptions>();
  CLI::App* cmd = app.add_subcommand("experiment", "Run a scenario over a grid of settings and compare them");
  cmd->add_option("scenario", o->scenario, "Area scenario file (YAML)")->required()->check(readable_file());
  cmd->add_option("--sweep", o->sweeps,
                  "KEY=V1,V2,...: any scenario key path (e.g. links.sn_gn.loss=0,0.1,0.3; area.split=2,4,8 "
                  "with gn.count=1,2,4 sizes the swarm); repeat the flag for a grid. The first value of each "
                  "is the baseline; every setting is validated before the first run");
  cmd->add_option("--repeat", o->repeat, "Runs per setting (repeat r uses seed + r)")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--engine", o->engine, "run (one process per agent over DDS) or sim (in one process, fast)")
      ->check(CLI::IsMember({"run", "sim"}));
  cmd->add_option("--mode", o->mode, "--engine run: lockstep or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  cmd->add_option("--rate", o->rate, "--mode realtime: sim seconds per wall second (default: run's)")
      ->check(CLI::Range(1e-3, 1e6));
  cmd->add_flag("--netns", o->netns, "Pass --netns to `covernet run` (real packet loss on the transport)");
  cmd->add_option("--out", o->out, "Experiment folder to write")->required();
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines");
  cmd->add_flag("--force", o->force,
                "Replace --out if it is an earlier experiment folder (else an existing one is refused)");
  cmd->callback([o, &exit_code] { exit_code = run_experiment(*o); });
}

}  // namespace covernet::cli
