#include "run_command.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "core/mission/area_mission.hpp"
#include "core/mission/mission_summary.hpp"
#include "core/mission/run_end.hpp"
#include "core/scenario/scenario_error.hpp"
#include "dds/error.hpp"
#include "dds/heartbeat.hpp"
#include "dds/lockstep_clock.hpp"
#include "dds/participant.hpp"
#include "area_run_output.hpp"
#include "dashboard_options.hpp"
#include "dashboard_relay.hpp"
#include "exit_codes.hpp"
#include "fault_injector.hpp"
#include "launch_plan.hpp"
#include "link_heartbeat.hpp"
#include "netns_session.hpp"
#include "process_group.hpp"
#include "ropeway_run_output.hpp"
#include "scatter_run_output.hpp"
#include "shm_janitor.hpp"

namespace covernet::cli {

namespace {
namespace fs = std::filesystem;

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted = true; }

struct RunOptions {
  std::string scenario;
  std::string out;
  std::string mode = "lockstep";
  double rate = 1.0;
  int domain = -1;
  bool every_step = false;
  bool quiet = false;
  int restarts = 0;
  DashboardOptions dashboard;
  bool netns = false;
  bool no_spawn = false;
  std::string discovery = "peers";
};

// A killed participant leaves its shared-memory files in /dev/shm.
void clean_shared_memory() {
  if (const std::size_t n = remove_orphaned_fastdds_shm(); n > 0) {
    std::cerr << "covernet run: removed " << n << " shared-memory files left by killed processes\n";
  }
}

fs::path bin_dir() { return fs::read_symlink("/proc/self/exe").parent_path(); }

std::string executable_for(const std::string& role) {
  if (role == "ground_station") return "covernet-ground-station";
  if (role == "rope_camera") return "covernet-rope-camera";
  return "covernet-" + role;
}

int run_mission(const RunOptions& o) {
  LaunchPlan plan;
  try {
    plan = load_launch_plan(o.scenario);
  } catch (const core::ScenarioError& e) {
    std::cerr << "covernet run: " << e.located(o.scenario) << "\n";
    return kExitBadInput;
  }
  const bool scatter = plan.kind == core::MissionKind::scatter;
  const bool ropeway = plan.kind == core::MissionKind::ropeway;
  std::vector<std::string> dashboard_args;
  try {
    dashboard_args = ground_station_dashboard_args(o.dashboard);
  } catch (const std::invalid_argument& e) {
    std::cerr << "covernet run: --http " << e.what() << "\n";
    return kExitBadInput;
  }
  if (const std::string why = FaultInjector::unsupported(plan.faults, o.mode == "lockstep"); !why.empty()) {
    std::cerr << "covernet run: " << o.scenario << ": " << why << "\n";
    return kExitBadInput;
  }

  // A domain of its own keeps two missions on one machine apart, unless the
  // user chose one: --domain, or $COVERNET_DOMAIN, which agents started
  // elsewhere (systemd units, docs/deploy.md) read too.
  int domain = o.domain;
  if (domain < 0) {
    const char* env = std::getenv(dds::kDomainEnv);
    try {
      domain = env != nullptr && *env != '\0' ? static_cast<int>(dds::resolve_domain_id())
                                              : 1 + static_cast<int>(getpid() % 200);
    } catch (const dds::ConfigError& e) {
      std::cerr << "covernet run: " << e.what() << "\n";
      return kExitBadInput;
    }
  }

  const fs::path out(o.out);
  // Agents started elsewhere may already have their stores in the folder.
  if (!o.no_spawn) core::reset_run_folder(o.out);
  fs::create_directories(out / "logs");
  fs::create_directories(out / "stores");

  setenv("COVERNET_DOMAIN", std::to_string(domain).c_str(), 1);

  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  std::signal(SIGHUP, on_interrupt);

  // Declared before the children and the bus, so it is torn down after them.
  std::optional<core::AreaMission> mission;
  if (plan.area) mission.emplace(*plan.area);
  // The scenario's links between hosts; only area scenarios have links with
  // impairments, the other kinds' hosts talk over clean links.
  const std::vector<HostLink> links =
      mission ? mission_host_links(mission->agents(), *plan.area) : std::vector<HostLink>{};
  std::unique_ptr<NetnsSession> netns;
  if (o.netns) {
    try {
      NetnsSessionOptions netns_options;
      netns_options.discovery = o.discovery == "server" ? NetnsDiscovery::server : NetnsDiscovery::peers;
      netns_options.lockstep = o.mode != "realtime";
      netns = std::make_unique<NetnsSession>(plan.agents, links, out, netns_options);
    } catch (const std::exception& e) {
      std::cerr << "covernet run: " << e.what() << "\n";
      return kExitFailure;
    }
  }

  // --netns: the station serves in its own namespace; the host reaches the page through a relay.
  std::unique_ptr<DashboardRelay> relay;
  if (netns && !o.dashboard.off) {
    try {
      relay = relay_into_station(o.dashboard.http, plan.agents, netns->plan(), out);
      dashboard_args = ground_station_dashboard_args(behind_relay(o.dashboard));
    } catch (const std::exception& e) {
      std::cerr << "covernet run: " << e.what() << "\n";
      return kExitFailure;
    }
  }

  // Real capped links need a slower DDS heartbeat than shared memory: at 10 ms
  // the heartbeats and their acknowledgements alone overrun a 20 kB/s policer
  // (see link_heartbeat.hpp). Set before any participant, and inherited by the children.
  if (netns) {
    const std::uint32_t ms = heartbeat_ms_for_links(links, dds::kDefaultHeartbeatMs);
    if (ms != dds::kDefaultHeartbeatMs) {
      setenv(dds::kHeartbeatEnv, std::to_string(ms).c_str(), 1);
      if (!o.quiet) {
        std::fprintf(stderr, "covernet run: DDS heartbeat %u ms (the links' smallest bandwidth cap)\n", ms);
      }
    }
  }

  // Without real links the agents model the transport's loss and bandwidth
  // themselves (LockstepAgentHost::impair_transport).
  bool model_transport = false;
  if (!netns) {
    for (const HostLink& l : links) {
      if (l.spec.packet_loss > 0.0 || l.spec.bandwidth > 0.0) model_transport = true;
    }
    if (model_transport) {
      std::cerr << "covernet run: links' packet_loss and bandwidth are modelled by the agents (delays, no "
                   "real packets; --netns applies them to real packets)\n";
    }
  }

  const auto wall_start = std::chrono::steady_clock::now();
  ProcessGroup children;
  // Over shared memory a restart must not reuse its predecessor's participant
  // id (see ProcessGroup). The first lives take the lowest ids (each agent
  // one, the launcher a few); restarts take ids above them, up to the 119
  // that the localhost profile's discovery reaches.
  if (!netns && plan.agents.size() + 8 < 119) {
    children.fresh_participant_ids_on_restart(static_cast<unsigned>(plan.agents.size()) + 8, 119);
  }
  std::vector<std::string> ids;
  try {
    for (const core::AgentSpec& spec : plan.agents) {
      ids.push_back(spec.id);
      if (o.no_spawn) continue;
      std::vector<std::string> argv{(bin_dir() / executable_for(spec.role)).string(), "--scenario", o.scenario,
                                    "--id", spec.id, "--run-dir", out.string(), "--mode", o.mode};
      if (spec.role == "ground_station") argv.insert(argv.end(), dashboard_args.begin(), dashboard_args.end());
      if (model_transport) argv.push_back("--model-transport");
      if (netns) argv = netns->command_for(spec.id, argv);
      children.start(spec.id, argv, (out / "logs" / (spec.id + ".log")).string());
    }
  } catch (const std::exception& e) {
    std::cerr << "covernet run: " << e.what() << "\n";
    return kExitFailure;
  }
  if (!o.quiet) {
    std::fprintf(stderr, "covernet run: %zu processes on DDS domain %d, logs in %s\n",
                 children.size(), domain, (out / "logs").c_str());
  }

  dds::ParticipantOptions participant_options;
  participant_options.name = "covernet-clock";
  if (netns) participant_options.profile_file = netns->enter_clock_host();
  auto participant = std::make_unique<dds::Participant>(participant_options);
  dds::ClockOptions clock_options;
  clock_options.agents = ids;
  clock_options.dt = plan.dt;
  clock_options.limit_step = plan.limit_step;
  clock_options.skip_idle = !o.every_step;
  clock_options.mode = o.mode == "realtime" ? dds::ClockMode::realtime : dds::ClockMode::lockstep;
  clock_options.rate = o.rate;
  FaultInjector faults(plan.faults, plan.dt, clock_options.mode == dds::ClockMode::lockstep, children);
  clock_options.before_tick = [&](std::uint64_t step, const std::vector<std::string>& active) {
    return faults.before_step(step, active);
  };
  clock_options.retry_rejoin = [&](const std::string& agent) { return faults.retry_restart(agent); };
  clock_options.take_killed = [&] { return faults.take_killed_for_good(); };
  // Processes restarted after a death, until they announce themselves: now
  // and then Fast DDS 2.9 never discovers the participant replacing a
  // SIGKILLed one, and the mission would wait for it forever.
  // 30 s: on a loaded machine discovery alone can take over 15 s.
  const auto rejoin_timeout = std::chrono::seconds(30);
  std::map<std::string, std::chrono::steady_clock::time_point> rejoining;
  int rejoin_retries_left = 3;
  clock_options.on_rejoin = [&](const std::string& agent) { rejoining.erase(agent); };
  auto clock = std::make_unique<dds::LockstepClock>(*participant, clock_options);
  // Our own participant maps the segments of the children it talked to: it
  // must be gone before orphaned files can be told from live ones.
  auto close_bus = [&](bool clean) {
    clock.reset();
    participant.reset();
    if (clean) clean_shared_memory();
  };

  // On a terminal one line updates in place; in a log, a line every few seconds.
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto interval = std::chrono::milliseconds(tty ? 250 : 3000);
  auto last_print = std::chrono::steady_clock::now();
  DashboardAnnouncer dashboard(out, !o.dashboard.off, relay ? relay->url() : "");
  auto progress = [&](const dds::ClockStatus& s) {
    dashboard.poll(std::cerr);
    if (netns) netns->at_sim_time(s.time);
    if (o.quiet) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_print < interval) return;
    last_print = now;
    std::uint64_t generated = 0;
    std::uint64_t delivered = 0;
    for (const auto& [id, c] : s.counters) {
      generated += c.generated;
      delivered += c.delivered;
    }
    const double wall = std::chrono::duration<double>(now - wall_start).count();
    const double rate = static_cast<double>(s.steps_executed) / std::max(wall, 1e-9);
    if (ropeway) {  // cameras "generate" observations, the station "delivers" them
      std::fprintf(stderr, "%s  t = %8.1f s   observations delivered %5llu / made %5llu   %6.0f steps/s %s",
                   tty ? "\r" : "", s.time, static_cast<unsigned long long>(delivered),
                   static_cast<unsigned long long>(generated), rate, tty ? "" : "\n");
      return;
    }
    if (scatter) {  // its drones "generate" drops and its station "delivers" them
      std::fprintf(stderr, "%s  t = %8.1f s   drops recorded %3llu / made %3llu   %6.0f steps/s %s",
                   tty ? "\r" : "", s.time, static_cast<unsigned long long>(delivered),
                   static_cast<unsigned long long>(generated), rate, tty ? "" : "\n");
      return;
    }
    std::fprintf(stderr, "%s  t = %8.1f s   MSCR %.4f   delivered %5llu / %5llu   %6.0f steps/s %s",
                 tty ? "\r" : "", s.time, s.mscr, static_cast<unsigned long long>(delivered),
                 static_cast<unsigned long long>(generated), rate, tty ? "" : "\n");
  };
  int restarts_left = o.restarts;
  auto abort = [&]() -> std::string {
    if (g_interrupted) return "interrupted";
    if (netns) {
      if (std::string f = netns->failure(); !f.empty()) return f;
      netns->poll();
    }
    if (auto failure = children.first_failure()) {
      if (restarts_left == 0) return failure->description;
      --restarts_left;
      std::fprintf(stderr, "%scovernet run: %s; restarting it (%d restart%s left)\n", tty ? "\n" : "",
                   failure->description.c_str(), restarts_left, restarts_left == 1 ? "" : "s");
      children.restart(failure->name);
      rejoining[failure->name] = std::chrono::steady_clock::now() + rejoin_timeout;
    }
    for (auto& [agent, deadline] : rejoining) {
      if (std::chrono::steady_clock::now() < deadline) continue;
      if (rejoin_retries_left == 0) return agent + " did not rejoin within 30 s after its restart";
      --rejoin_retries_left;
      std::fprintf(stderr, "%scovernet run: %s did not rejoin after its restart; starting it again\n", tty ? "\n" : "",
                   agent.c_str());
      children.kill_on_purpose(agent);
      children.restart(agent);
      deadline = std::chrono::steady_clock::now() + rejoin_timeout;
    }
    return {};
  };

  dds::ClockResult result;
  try {
    result = clock->run(progress, abort);
  } catch (const std::exception& e) {
    if (!o.quiet) std::fprintf(stderr, "\n");
    std::cerr << "covernet run: mission stopped: " << e.what() << "\n";
    clock->stop_agents();
    children.finish(std::chrono::milliseconds(2000));
    close_bus(true);
    return kExitFailure;
  }
  if (!o.quiet && tty) std::fprintf(stderr, "\n");
  dashboard.poll(std::cerr);
  faults.finish();
  clock->stop_agents();
  // The mission is over and its results are on disk; a process that fails
  // while shutting down is worth a warning, not a failed run. (Fast DDS 2.9 can
  // crash deleting a participant whose peer was killed earlier.)
  const auto linger = std::chrono::milliseconds(static_cast<long>(o.dashboard.linger_s * 1000));
  const std::vector<std::string> failed = children.finish(std::chrono::seconds(15) + linger);
  for (const std::string& f : failed) {
    std::cerr << "covernet run: warning: after the mission ended, " << f << "\n";
  }
  if (netns) netns->write_link_packets(/*now=*/true);  // the summary's final per-link packet counts
  close_bus(!failed.empty() || restarts_left != o.restarts || faults.killed_any());
  if (netns && !o.quiet) {
    std::fprintf(stderr, "covernet run: the real links dropped %llu packets\n",
                 static_cast<unsigned long long>(netns->dropped_packets()));
  }

  core::RunEnd end;
  end.mode = o.mode;
  end.processes = children.size();
  end.sim_end = result.status.time;
  end.steps_executed = result.status.steps_executed;
  end.reached_time_limit = result.reached_limit;
  end.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  end.agents = result.status.counters;
  switch (plan.kind) {
    case core::MissionKind::scatter: return finish_scatter_run(*plan.scatter, out.string(), end);
    case core::MissionKind::ropeway: return finish_ropeway_run(*plan.ropeway, out.string(), end);
    case core::MissionKind::area: break;
  }
  return finish_area_run(*plan.area, out.string(), end);
}
}  // namespace

void register_run_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run a mission (area, scatter or ropeway) as one process per agent over DDS");
  run->add_option("scenario", o->scenario, "Scenario file (YAML; its kind says area, scatter or ropeway)")->required()->check(CLI::ExistingFile);
  run->add_option("--out", o->out, "Run folder to write")->required();
  run->add_option("--mode", o->mode, "lockstep (deterministic, = sim) or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  run->add_option("--rate", o->rate, "Real-time mode: sim seconds per wall second")
      ->check(CLI::Range(1e-3, 1e6));
  run->add_option("--domain", o->domain, "DDS domain id (default: $COVERNET_DOMAIN, else derived from the launcher's pid)")
      ->check(CLI::Range(0, 232));
  run->add_option("--restart", o->restarts,
                  "Restart a process that dies, up to N times in all; it resumes from its store "
                  "(default 0: a death stops the mission)")
      ->check(CLI::Range(0, 1000));
  add_dashboard_options(*run, o->dashboard);
  run->add_flag("--netns", o->netns,
                "Every process in its own network namespace, joined by veths to a bridge (needs root); "
                "applies the links' packet_loss, bandwidth and outages to real packets");
  run->add_option("--discovery", o->discovery, "With --netns: DDS discovery by initial peers or a Discovery "
                                               "Server in the ground station's namespace")
      ->check(CLI::IsMember({"peers", "server"}));
  run->add_flag("--no-spawn", o->no_spawn,
                "Start no agent processes, only the clock: the agents run elsewhere (other machines, "
                "systemd units; see docs/deploy.md). --out must be the ground station's --run-dir")
      ->excludes("--netns")->excludes("--restart");
  run->add_flag("--every-step", o->every_step, "Execute every step instead of skipping idle stretches");
  run->add_flag("-q,--quiet", o->quiet, "No progress line");
  run->callback([o, &exit_code] { exit_code = run_mission(*o); });
}

}  // namespace covernet::cli
