# Paper scenario (seed 003, Table 2): bfs SNs, mobile_intermittent GN.
name: area-bfs-mobile
description: 1024 m square, 2 x 2 sub-areas with one SN each, MSCR depth 5 (32 m blocks)
seed: 1
time:
  step: 0.5        # s
  limit: 40000     # s; the mission normally ends when every report has arrived
area:
  side: 1024       # m
  depth: 5
  split: 2
sn:
  policy: bfs
  speed: 5         # m/s
  sensing_time: 10 # s hovering per sensing point
  batch: 5         # reports per trip to the GN (fixed_intermittent)
gn:
  mode: mobile_intermittent   # range defaults to the paper's for the mode
  speed: 5
links:
  sn_gn:
    loss: 0.0
  gn_gateway:
    loss: 0.0
  gateway_ground:
    loss: 0.0
