# Small test mission with freezes only (SIGSTOP/SIGCONT), for real-time runs:
# the frozen SN and GN miss traffic while stopped; custody retransmits it.
name: small-freeze
seed: 7
time: {step: 0.5, limit: 20000}
area: {side: 256, depth: 3, split: 2}
sn: {policy: bfs, speed: 5, sensing_time: 10, batch: 5}
gn: {mode: mobile_intermittent, range: 90.5, speed: 5}
links:
  sn_gn: {loss: 0.1}
  gn_gateway: {loss: 0}
faults:
  - {action: freeze, target: sn2, at: 200, duration: 60}
  - {action: freeze, target: gn0, at: 300, duration: 20}
