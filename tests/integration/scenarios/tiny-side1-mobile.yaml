# A 1 m area with a patrolling GN: its legs are shorter than a step, so it has
# a new segment to tell every step. The mission must still end once every
# report is in (it used to run to time.limit), in sim and run alike.
name: tiny-side1-mobile
seed: 3
time: {step: 0.5, limit: 20000}
area: {side: 1, depth: 2, split: 2}
sn: {policy: bfs, speed: 5, sensing_time: 1, batch: 5}
gn: {mode: mobile_intermittent, speed: 5}
links:
  sn_gn: {loss: 0}
  gn_gateway: {loss: 0}
