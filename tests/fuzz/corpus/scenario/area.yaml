# Small test mission: the paper's geometry at a quarter of the size (256 m, 4 SNs).
name: small-bfs-mobile
seed: 7
time: {step: 0.5, limit: 20000}
area: {side: 256, depth: 3, split: 2}
sn: {policy: bfs, speed: 5, sensing_time: 10, batch: 5}
gn: {mode: mobile_intermittent, range: 90.5, speed: 5}
links:
  sn_gn: {loss: 0}
  gn_gateway: {loss: 0}
