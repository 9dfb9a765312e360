#include "commands/run_command.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/mission/run_end.hpp"
#include "core/mission/run_folder.hpp"
#include "core/step/agent_roles.hpp"
#include "core/step/rejection.hpp"
#include "dds/error.hpp"
#include "dds/heartbeat.hpp"
#include "dds/lockstep_clock.hpp"
#include "dds/participant.hpp"
#include "exit_codes.hpp"
#include "kinds/mission_kind_registry.hpp"
#include "launch/dashboard_options.hpp"
#include "launch/dashboard_relay.hpp"
#include "launch/fault_injector.hpp"
#include "launch/host_plan.hpp"
#include "launch/launch_plan.hpp"
#include "launch/local_discovery_server.hpp"
#include "launch/one_host_limit.hpp"
#include "launch/process_group.hpp"
#include "launch/progress_line.hpp"
#include "launch/readable_file_check.hpp"
#include "launch/run_supervisor.hpp"
#include "launch/secure_run.hpp"
#include "launch/shm_janitor.hpp"
#include "netns/link_heartbeat.hpp"
#include "netns/netns_session.hpp"
#include "process/clock_keys.hpp"
#include "process/launcher_death.hpp"
#include "process/role_topics.hpp"
#include "process/stop_signal.hpp"

namespace covernet::cli {

namespace {
namespace fs = std::filesystem;

// Set by catch_interrupts(): SIGINT, SIGTERM or SIGHUP end the mission cleanly.
const std::atomic<bool>* g_interrupted = nullptr;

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
  bool force = false;  // replace an existing --out (an earlier run folder)
  std::string discovery = "auto";
  std::string hosts;   // --hosts: a host plan file (launch/host_plan.hpp)
  std::string secure;  // --secure: a key-material folder (covernet security init)
};

// A killed participant leaves its shared-memory files in /dev/shm.
void clean_shared_memory() {
  if (const std::size_t n = remove_orphaned_fastdds_shm(); n > 0) {
    std::cerr << "covernet run: removed " << n << " shared-memory files left by killed processes\n";
  }
}

fs::path bin_dir() { return fs::read_symlink("/proc/self/exe").parent_path(); }

std::string executable_for(const std::string& role) {
  if (role == core::kGroundStationRole) return "covernet-ground-station";
  if (role == core::kRopeCameraRole) return "covernet-rope-camera";
  return "covernet-" + role;
}

// Every process the launcher starts shares this machine's DDS port layout
// (or, with --netns, its namespace subnet). With --no-spawn the agents run
// wherever the operator put them: that is the way out for a larger mission.
bool fits_one_host(const RunOptions& o, const core::MissionPlan& plan) {
  if (o.no_spawn || !o.hosts.empty()) return true;  // a host plan checks each of its hosts instead
  const std::string why = too_large_for_one_host(plan.agents.size(), o.netns);
  if (!why.empty()) std::cerr << "covernet run: " << o.scenario << ": " << why << "\n";
  return why.empty();
}

// Returns 0, or the exit code after saying what in the scenario or the
// options cannot be run.
int read_launch_plan(const RunOptions& o, std::unique_ptr<const LaunchPlan>& plan,
                     std::vector<std::string>& dashboard_args) {
  plan = load_launch_plan(o.scenario, "run");
  if (!plan) return kExitBadInput;
  if (!fits_one_host(o, plan->plan())) return kExitBadInput;
  try {
    dashboard_args = ground_station_dashboard_args(o.dashboard);
  } catch (const std::invalid_argument& e) {
    std::cerr << "covernet run: --http " << e.what() << "\n";
    return kExitBadInput;
  }
  if (const std::string why = FaultInjector::unsupported(plan->plan().faults, o.mode == "lockstep");
      !why.empty()) {
    std::cerr << "covernet run: " << o.scenario << ": " << why << "\n";
    return kExitBadInput;
  }
  return 0;
}

// --hosts: which process runs on which host, each host within the one-host
// limit (with its share of the clock and, unless peers are asked for, the Discovery Server).
int read_host_plan(const RunOptions& o, const core::MissionPlan& plan, std::optional<HostPlan>& hosts) {
  if (o.hosts.empty()) return 0;
  try {
    hosts = load_host_plan(o.hosts, plan.agents, o.discovery != "peers");
  } catch (const HostPlanError& e) {
    std::cerr << "covernet run: --hosts " << e.what() << "\n";
    return kExitBadInput;
  }
  return 0;
}

// A domain of its own keeps two missions on one machine apart, unless the
// user chose one: --domain, or $COVERNET_DOMAIN, which agents started
// elsewhere (systemd units, docs/deploy.md) read too. Empty after a bad $COVERNET_DOMAIN.
std::optional<int> choose_domain(const RunOptions& o) {
  if (o.domain >= 0) return o.domain;
  const char* env = std::getenv(dds::kDomainEnv);
  try {
    return env != nullptr && *env != '\0' ? static_cast<int>(dds::resolve_domain_id())
                                          : 1 + static_cast<int>(getpid() % 200);
  } catch (const dds::ConfigError& e) {
    std::cerr << "covernet run: " << e.what() << "\n";
    return std::nullopt;
  }
}

void catch_interrupts() { g_interrupted = &process::install_stop_signal({SIGINT, SIGTERM, SIGHUP}); }

// Real capped links need a slower DDS heartbeat than shared memory: at 10 ms
// the heartbeats and their acknowledgements alone overrun a 20 kB/s policer
// (see link_heartbeat.hpp). Set before any participant, and inherited by the children.
void slow_heartbeat_for_links(const RunOptions& o, const std::vector<HostLink>& links) {
  const std::uint32_t ms = std::max(heartbeat_ms_for_links(links, dds::kDefaultHeartbeatMs),
                                    o.hosts.empty() ? dds::kDefaultHeartbeatMs : kHostPlanHeartbeatMs);
  if (ms == dds::kDefaultHeartbeatMs) return;
  setenv(dds::kHeartbeatEnv, std::to_string(ms).c_str(), 1);
  if (!o.quiet)
    std::fprintf(
        stderr, "covernet run: DDS heartbeat %u ms (%s)\n", ms,
        ms == kHostPlanHeartbeatMs ? "many processes per host" : "the links' smallest bandwidth cap");
}

// Without real links the agents model the transport's loss and bandwidth
// themselves (LockstepAgentHost::impair_transport).
bool agents_model_transport(const std::vector<HostLink>& links) {
  for (const HostLink& l : links) {
    if (l.spec.packet_loss > 0.0 || l.spec.bandwidth > 0.0) {
      std::cerr << "covernet run: links' packet_loss and bandwidth are modelled by the agents (delays, no "
                   "real packets; --netns applies them to real packets)\n";
      return true;
    }
  }
  return false;
}

// A number on a child's command line, as exact as the double holds it.
std::string exact_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// Real time: how late the newest step was done.
std::string lag_note(const dds::ClockStatus& s) {
  if (!s.lag_s) return "";
  char text[48];
  std::snprintf(text, sizeof text, "   lag %6.1f ms", *s.lag_s * 1e3);
  return text;
}

// The clock's status on the progress line.
void print_progress(ProgressLine& line, const dds::ClockStatus& s) {
  std::uint64_t generated = 0;
  std::uint64_t delivered = 0;
  for (const auto& [id, c] : s.counters) {
    generated += c.generated;
    delivered += c.delivered;
  }
  line.print(s.time, s.mscr, delivered, generated, s.steps_executed, lag_note(s));
}

// What a stopped mission leaves instead of its results: summary.json says why
// and, for a damaged store, which hop lost what, so that no reader takes the
// partial mscr.csv for a finished run.
void write_stopped_summary(const fs::path& out, const RunOptions& o, const std::string& reason,
                           const std::optional<DamagedStore>& damaged) {
  nlohmann::json summary = {
      {"scenario", o.scenario}, {"mode", o.mode}, {"complete", false}, {"error", reason}};
  if (damaged)
    summary["damaged_store"] = {{"hop", damaged->hop}, {"what", damaged->what}, {"log", damaged->log}};
  try {
    core::write_text_file(out / "summary.json", summary.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::cerr << "covernet run: " << e.what() << "\n";
  }
}

// The launcher's side of the bus. Our own participant maps the segments of
// the children it talked to: it must be gone before orphaned files can be
// told from live ones.
struct ClockBus {
  void close(bool clean) {
    clock.reset();
    participant.reset();
    if (clean) clean_shared_memory();
  }
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::LockstepClock> clock;
};

// What one `covernet run` holds while its mission runs. Declaration order is
// teardown order in reverse: the mission outlives the children and the bus.
struct Launch {
  explicit Launch(const RunOptions& options) : o(options), out(options.out) {}
  int run();
  int prepare_run_folder() const;
  int make_clock_keys();
  int open_namespaces();
  int relay_dashboard();
  int spawn_agents();
  dds::ClockOptions clock_options(FaultInjector& faults, RunSupervisor& supervisor) const;
  std::string stop_reason(RunSupervisor& supervisor) const;
  int run_clock();
  bool discovery_by_server() const;
  int start_discovery_server();
  int check_key_material();
  void end_processes(ClockBus& bus, bool any_killed);
  int write_results(const dds::ClockResult& result) const;
  void print_pace(const dds::ClockResult& result) const;

  const core::MissionPlan& plan() const { return mission->plan(); }

  const RunOptions& o;
  const fs::path out;
  std::unique_ptr<const LaunchPlan> mission;
  std::vector<std::string> dashboard_args;
  int domain = 0;
  std::optional<HostPlan> hosts;
  fs::path key_material;  // empty: plain mode
  std::unique_ptr<NetnsSession> netns;
  std::unique_ptr<DashboardRelay> relay;
  std::unique_ptr<LocalDiscoveryServer> discovery_server;  // declared before children: it stops after them
  bool model_transport = false;
  std::optional<dds::MacKey> run_key;  // the clock's; each agent gets run_key->derive(id)
  std::chrono::steady_clock::time_point wall_start;
  ProcessGroup children;
};

// Agent ids name each agent's log and stores: none may lead out of --out.
bool agent_ids_name_files(const RunOptions& o, const core::MissionPlan& plan) {
  for (const core::AgentSpec& spec : plan.agents) {
    if (core::is_safe_file_name(spec.id)) continue;
    std::cerr << "covernet run: " << o.scenario << ": agent id '" << spec.id
              << "' cannot name a file (letters, digits and ._-=,+ only, not starting with '.')\n";
    return false;
  }
  return true;
}

int Launch::prepare_run_folder() const {
  if (!agent_ids_name_files(o, plan())) return kExitBadInput;
  try {
    // Agents started elsewhere may already have their stores in the folder.
    if (!o.no_spawn) core::prepare_run_folder(out, o.force);
    fs::create_directories(out / "logs");
    fs::create_directories(out / "stores");
  } catch (const std::exception& e) {  // RunFolderError, or filesystem_error under --no-spawn
    std::cerr << "covernet run: --out " << e.what() << "\n";
    return kExitBadInput;
  }
  setenv("COVERNET_DOMAIN", std::to_string(domain).c_str(), 1);
  // Every child, the agents and the Discovery Server, dies with the launcher
  // (start_child); agents arm the same signal again themselves (launcher_death.hpp).
  setenv(process::kLauncherPidEnv, std::to_string(getpid()).c_str(), 1);
  return 0;
}

// A fresh random key per run, each child given its own in its environment
// (restarts too). With --no-spawn the agents start elsewhere: their keys go
// to <out>/clock-keys/<id>.key (0600), kept for the folder's later runs.
int Launch::make_clock_keys() {
  try {
    if (!o.no_spawn) {
      run_key = dds::MacKey::random();
      return 0;
    }
    const fs::path dir = out / "clock-keys";
    run_key = process::load_or_create_run_key(dir);
    std::vector<std::string> ids;
    for (const core::AgentSpec& spec : plan().agents) ids.push_back(spec.id);
    process::write_agent_key_files(dir, *run_key, ids);
    if (!o.quiet) {
      std::cerr << "covernet run: clock keys in " << dir.string() << ": start each agent with "
                << process::kClockKeyDirEnv << "=" << dir.string()
                << " (or copy its <id>.key to its machine, docs/security.md)\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "covernet run: " << e.what() << "\n";
    return kExitBadInput;
  }
  return 0;
}

// auto: peers suffice for small missions; from kServerDiscoveryFromAgents on,
// every participant meeting every other one made start-up take tens of
// seconds. A user's own profile, agents started elsewhere and --netns (whose
// namespaces have their own profiles) keep peers unless asked.
bool Launch::discovery_by_server() const {
  if (o.discovery != "auto") return o.discovery == "server";
  if (hosts) return true;  // a host holds up to 120 participants: peers would probe all their ports
  const char* own_profile = std::getenv(dds::kProfileEnv);
  return !o.netns && !o.no_spawn && (own_profile == nullptr || *own_profile == '\0') &&
         plan().agents.size() >= kServerDiscoveryFromAgents;
}

// Every process of the run (the clock too) inherits the client profile.
int Launch::start_discovery_server() {
  if (o.netns || !discovery_by_server()) return 0;
  try {
    discovery_server = std::make_unique<LocalDiscoveryServer>(out);
  } catch (const std::exception& e) {
    std::cerr << "covernet run: " << e.what() << "\n";
    return kExitFailure;
  }
  setenv(dds::kProfileEnv, discovery_server->client_profile().c_str(), 1);
  if (const char* hb = std::getenv(dds::kHeartbeatEnv); hb == nullptr || *hb == '\0') {
    setenv(dds::kHeartbeatEnv, std::to_string(kSwarmHeartbeatMs).c_str(), 1);
  }
  return 0;
}

// --secure DIR (or, with --no-spawn, $COVERNET_SECURITY_DIR as the agents
// elsewhere have it): every process this launcher runs must find its files
// in order before anything starts; the children inherit the folder.
int Launch::check_key_material() {
  const char* env = std::getenv(dds::kSecurityDirEnv);
  if (o.secure.empty() && (env == nullptr || *env == '\0')) return 0;
  key_material = fs::absolute(o.secure.empty() ? fs::path(env) : fs::path(o.secure));
  if (discovery_by_server()) {
    // Tried: the server loaded the discovery_server files and its clients
    // named the prefix PKI-DH gives it, and still no agent became ready in
    // 60 s (Fast DDS 2.9 then aborts in SecurityManager::encode_rtps_message).
    std::cerr
        << "covernet run: --secure: discovery through a Discovery Server does not work with DDS Security "
           "in Fast DDS 2.9 (its authentication rewrites the server's GUID prefix, which the clients name); "
           "run with --discovery peers\n";
    return kExitBadInput;
  }
  std::vector<std::string> ids{process::kClockProcessId};
  if (!o.no_spawn) {
    for (const core::AgentSpec& spec : plan().agents) ids.push_back(spec.id);
  }
  if (const std::string fault = security_fault(key_material, ids); !fault.empty()) {
    std::cerr << "covernet run: --secure " << key_material.string() << ": " << fault << "\n";
    return kExitBadInput;
  }
  setenv(dds::kSecurityDirEnv, key_material.c_str(), 1);
  return 0;
}

int Launch::open_namespaces() {
  if (!o.netns) return start_discovery_server();
  try {
    NetnsSessionOptions netns_options;
    netns_options.discovery = discovery_by_server() ? NetnsDiscovery::server : NetnsDiscovery::peers;
    netns_options.lockstep = o.mode != "realtime";
    netns_options.hosts = hosts;
    netns = std::make_unique<NetnsSession>(plan().agents, plan().links, out, netns_options);
  } catch (const std::exception& e) {
    std::cerr << "covernet run: " << e.what() << "\n";
    return kExitFailure;
  }
  if (const int failed = relay_dashboard(); failed != 0) return failed;
  slow_heartbeat_for_links(o, plan().links);
  return 0;
}

// --netns: the station serves in its own namespace; the host reaches the page through a relay.
int Launch::relay_dashboard() {
  if (o.dashboard.off) return 0;
  try {
    relay = relay_into_station(o.dashboard.http, plan().agents, netns->plan(), out);
    dashboard_args = ground_station_dashboard_args(behind_relay(o.dashboard));
  } catch (const std::exception& e) {
    std::cerr << "covernet run: " << e.what() << "\n";
    return kExitFailure;
  }
  return 0;
}

int Launch::spawn_agents() {
  // Over shared memory a restart must not reuse its predecessor's participant
  // id (see ProcessGroup). The first lives take the lowest ids (each agent
  // one, the launcher a few); restarts take ids above them, up to the last
  // one that the localhost profile's discovery reaches.
  constexpr unsigned kLastId = kParticipantsPerHost - 1;
  if (!netns && plan().agents.size() + 8 < kLastId) {
    children.fresh_participant_ids_on_restart(static_cast<unsigned>(plan().agents.size()) + 8, kLastId);
  }
  if (o.no_spawn) return 0;
  try {
    for (const core::AgentSpec& spec : plan().agents) {
      std::vector<std::string> argv{(bin_dir() / executable_for(spec.role)).string(),
                                    "--scenario",
                                    o.scenario,
                                    "--id",
                                    spec.id,
                                    "--run-dir",
                                    out.string(),
                                    "--mode",
                                    o.mode};
      if (spec.role == core::kGroundStationRole)
        argv.insert(argv.end(), dashboard_args.begin(), dashboard_args.end());
      if (model_transport) argv.push_back("--model-transport");
      if (o.mode == "realtime") argv.insert(argv.end(), {"--rate", exact_number(o.rate)});
      if (netns) argv = netns->command_for(spec.id, argv);
      children.start(spec.id, argv, (out / "logs" / (spec.id + ".log")).string(),
                     {std::string(process::kClockKeyEnv) + "=" + run_key->derive(spec.id).hex()});
    }
  } catch (const std::exception& e) {
    std::cerr << "covernet run: " << e.what() << "\n";
    return kExitFailure;
  }
  return 0;
}

// How long the clock waits for every agent to report ready: 60 s, and for
// large missions 0.75 s per agent (262 agents on two loaded cores were not
// all ready after 60 s, though every one of them started).
double ready_timeout_s(std::size_t agents) { return std::max(60.0, 0.75 * static_cast<double>(agents)); }

dds::ClockOptions Launch::clock_options(FaultInjector& faults, RunSupervisor& supervisor) const {
  dds::ClockOptions c;
  c.run_key = run_key;
  c.ready_timeout_s = ready_timeout_s(plan().agents.size());
  for (const core::AgentSpec& spec : plan().agents) c.agents.push_back(spec.id);
  c.dt = plan().dt;
  c.limit_step = plan().limit_step;
  c.skip_idle = !o.every_step;
  c.mode = o.mode == "realtime" ? dds::ClockMode::realtime : dds::ClockMode::lockstep;
  c.rate = o.rate;
  c.before_tick = [&faults](std::uint64_t step, const std::vector<std::string>& active) {
    return faults.before_step(step, active);
  };
  c.retry_rejoin = [&faults](const std::string& agent) { return faults.retry_restart(agent); };
  c.take_killed = [&faults] { return faults.take_killed_for_good(); };
  c.on_rejoin = [&supervisor](const std::string& agent) { supervisor.rejoined(agent); };
  return c;
}

std::string Launch::stop_reason(RunSupervisor& supervisor) const {
  if (g_interrupted != nullptr && *g_interrupted) return "interrupted";
  if (netns) {
    if (std::string f = netns->failure(); !f.empty()) return f;
    netns->poll();
  }
  return supervisor.check();
}

int Launch::run_clock() {
  dds::ParticipantOptions participant_options;
  participant_options.name = dds::participant_name_for(process::kClockProcessId);
  participant_options.security = dds::security_from_env(process::kClockProcessId);
  if (netns) participant_options.profile_file = netns->enter_clock_host();
  ClockBus bus;
  try {
    bus.participant = std::make_unique<dds::Participant>(participant_options);
  } catch (const dds::ConfigError& e) {
    std::cerr << "covernet run: " << e.what() << "\n";
    children.finish(std::chrono::milliseconds(2000));
    return kExitBadInput;
  }
  FaultInjector faults(plan().faults, plan().dt, o.mode != "realtime", children);
  // 30 s: on a loaded machine discovery alone can take over 15 s.
  RunSupervisor supervisor(children, o.restarts, std::chrono::seconds(30), 3, isatty(STDERR_FILENO) != 0);
  bus.clock = std::make_unique<dds::LockstepClock>(*bus.participant, clock_options(faults, supervisor));
  ProgressLine line(*mission, wall_start);
  DashboardAnnouncer dashboard(out, !o.dashboard.off, relay ? relay->url() : "");
  auto progress = [&](const dds::ClockStatus& s) {
    dashboard.poll(std::cerr);
    if (netns) netns->at_sim_time(s.time);
    if (!o.quiet) print_progress(line, s);
  };
  dds::ClockResult result;
  try {
    result = bus.clock->run(progress, [&] { return stop_reason(supervisor); });
  } catch (const std::exception& e) {
    if (!o.quiet) std::fprintf(stderr, "\n");
    std::cerr << "covernet run: mission stopped: " << e.what() << "\n";
    bus.clock->stop_agents();
    children.finish(std::chrono::milliseconds(2000));
    bus.close(true);
    write_stopped_summary(out, o, e.what(), supervisor.damaged_store());
    return kExitFailure;
  }
  line.finish();
  if (!o.quiet) print_pace(result);
  dashboard.poll(std::cerr);
  faults.finish();
  end_processes(bus, faults.killed_any() || supervisor.restarted_any());
  return write_results(result);
}

// The mission is over and its results are on disk; a process that fails
// while shutting down is worth a warning, not a failed run. (Fast DDS 2.9 can
// crash deleting a participant whose peer was killed earlier.)
void Launch::end_processes(ClockBus& bus, bool any_killed) {
  bus.clock->stop_agents();
  const auto linger = std::chrono::milliseconds(static_cast<long>(o.dashboard.linger_s * 1000));
  const std::vector<std::string> failed = children.finish(std::chrono::seconds(15) + linger);
  for (const std::string& f : failed) {
    std::cerr << "covernet run: warning: after the mission ended, " << f << "\n";
  }
  if (netns) netns->write_link_packets(/*now=*/true);  // the summary's final per-link packet counts
  bus.close(!failed.empty() || any_killed);
  if (netns && !o.quiet) {
    std::fprintf(stderr, "covernet run: the real links dropped %llu packets\n",
                 static_cast<unsigned long long>(netns->dropped_packets()));
  }
}

// Start-up (spawn to every agent ready) and the step rate after it: what
// grows with the size of a mission (docs/BENCHMARKS.md, tests/bench/swarm_cost.sh).
void Launch::print_pace(const dds::ClockResult& result) const {
  using seconds = std::chrono::duration<double>;
  const double startup = seconds(result.ready_at - wall_start).count();
  const double stepping = seconds(std::chrono::steady_clock::now() - result.ready_at).count();
  const auto steps = static_cast<double>(result.status.steps_executed);
  std::fprintf(stderr,
               "covernet run: all %zu agents ready %.2f s after launch; %.0f steps in %.2f s (%.0f/s), "
               "%.1f agents woken per step\n",
               plan().agents.size(), startup, steps, stepping, stepping > 0 ? steps / stepping : 0.0,
               steps > 0 ? static_cast<double>(result.status.agent_steps) / steps : 0.0);
}

int Launch::write_results(const dds::ClockResult& result) const {
  core::RunEnd end;
  end.mode = o.mode;
  end.processes = children.size();
  end.sim_end = result.status.time;
  end.steps_executed = result.status.steps_executed;
  end.reached_time_limit = result.reached_limit;
  end.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  end.agents = result.status.counters;
  end.schedule_lag = result.schedule_lag;
  // Only when the clock dropped something, so an honest run's summary is sim's.
  if (!result.status.rejections.empty()) {
    core::AgentCounters& clock = end.agents[process::kClockProcessId];
    clock.rejections = result.status.rejections;
    clock.rejected = core::total(clock.rejections);
  }
  try {
    mission->write_run_results(out.string(), end);
  } catch (const core::StationOutputError& e) {
    std::cerr << "covernet run: " << e.what() << "\n";
    return kExitFailure;
  }
  return kExitOk;
}

int Launch::run() {
  if (const int bad = read_launch_plan(o, mission, dashboard_args); bad != 0) return bad;
  if (const int bad = read_host_plan(o, plan(), hosts); bad != 0) return bad;
  const std::optional<int> chosen = choose_domain(o);
  if (!chosen) return kExitBadInput;
  domain = *chosen;
  if (const int bad = check_key_material(); bad != 0) return bad;
  if (const int bad = prepare_run_folder(); bad != 0) return bad;
  if (const int bad = make_clock_keys(); bad != 0) return bad;
  catch_interrupts();
  if (const int failed = open_namespaces(); failed != 0) return failed;
  model_transport = !netns && agents_model_transport(plan().links);
  wall_start = std::chrono::steady_clock::now();
  if (const int failed = spawn_agents(); failed != 0) return failed;
  if (!o.quiet) {
    std::fprintf(stderr, "covernet run: %zu processes on DDS domain %d, logs in %s\n", children.size(),
                 domain, (out / "logs").c_str());
  }
  return run_clock();
}

int run_mission(const RunOptions& o) { return Launch(o).run(); }
}  // namespace

void register_run_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RunOptions>();
  const std::string kinds = process::mission_kind_names();
  CLI::App* run =
      app.add_subcommand("run", "Run a mission (" + kinds + ") as one process per agent over DDS");
  run->add_option("scenario", o->scenario, "Scenario file (YAML; its kind says " + kinds + ")")
      ->required()
      ->check(readable_file());
  run->add_option("--out", o->out, "Run folder to write")->required();
  run->add_option("--mode", o->mode, "lockstep (deterministic, = sim) or realtime")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  run->add_option("--rate", o->rate, "Real-time mode: sim seconds per wall second")
      ->check(CLI::Range(1e-3, 1e6));
  run->add_option("--domain", o->domain,
                  "DDS domain id (default: $COVERNET_DOMAIN, else derived from the launcher's pid)")
      ->check(CLI::Range(0, 232));
  run->add_option("--restart", o->restarts,
                  "Restart a process that dies, up to N times in all; it resumes from its store "
                  "(default 0: a death stops the mission)")
      ->check(CLI::Range(0, 1000));
  add_dashboard_options(*run, o->dashboard);
  run->add_flag("--netns", o->netns,
                "Every process in its own network namespace, joined by veths to a bridge (needs root); "
                "applies the links' packet_loss, bandwidth and outages to real packets");
  run->add_option("--hosts", o->hosts,
                  "With --netns: a host plan (YAML, docs/deploy.md \"Host plans\") placing the agents and "
                  "the clock on hosts: one namespace per host instead of per process")
      ->check(readable_file())
      ->needs("--netns");
  run->add_option("--discovery", o->discovery,
                  "DDS discovery by initial peers or through a Discovery Server (on this host, or with "
                  "--netns in the ground station's namespace); auto (default): a server from " +
                      std::to_string(kServerDiscoveryFromAgents) +
                      " agents on, unless --netns, --no-spawn or $COVERNET_FASTDDS_PROFILE is given")
      ->check(CLI::IsMember({"auto", "peers", "server"}));
  run->add_flag("--no-spawn", o->no_spawn,
                "Start no agent processes, only the clock: the agents run elsewhere (other machines, "
                "systemd units; see docs/deploy.md). --out must be the ground station's --run-dir")
      ->excludes("--netns")
      ->excludes("--hosts")
      ->excludes("--restart");
  run->add_option("--secure", o->secure,
                  "DDS Security: every process authenticates with, and is allowed what, its files in DIR "
                  "(written by `covernet security init`) say; traffic is encrypted. All files are checked "
                  "before anything starts (default: $COVERNET_SECURITY_DIR, else plain; docs/security.md)")
      ->check(CLI::ExistingDirectory);
  run->add_flag("--every-step", o->every_step, "Execute every step instead of skipping idle stretches");
  run->add_flag("-q,--quiet", o->quiet, "No progress line");
  run->add_flag("--force", o->force,
                "Replace --out if it is an earlier run folder (else an existing one is refused)")
      ->excludes("--no-spawn");
  run->callback([o, &exit_code] { exit_code = run_mission(*o); });
}

}  // namespace covernet::cli
