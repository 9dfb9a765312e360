# Small test mission with faults: the GN, the gateway and the ground station are
# each killed (SIGKILL) mid-mission and restarted; an SN is frozen for a while.
# `covernet run` must still deliver every report once and write sim's mscr.csv.
name: small-faults
seed: 7
time: {step: 0.5, limit: 20000}
area: {side: 256, depth: 3, split: 2}
sn: {policy: bfs, speed: 5, sensing_time: 10, batch: 5}
gn: {mode: mobile_intermittent, range: 90.5, speed: 5}
links:
  sn_gn: {loss: 0.1}
  gn_gateway: {loss: 0}
faults:
  - {action: kill, target: gn0, at: 150, restart_after: 40}
  - {action: kill, target: gateway, at: 300, restart_after: 20}
  - {action: kill, target: ground_station, at: 420, restart_after: 30}
  - {action: freeze, target: sn2, at: 200, duration: 60}
