# 64 SNs (area.split 8) on the paper's xy/mobile mission: the swarm size issue 14 measures;
# covernet run must equal covernet sim on it (tests/integration CMakeLists: swarm_run_equals_sim).
name: swarm-64sn
description: 1024 m square, 8 x 8 sub-areas with one SN each, one GN
seed: 1
time:
  step: 0.5        # s
  limit: 40000     # s; the mission normally ends when every report has arrived
area:
  side: 1024       # m
  depth: 5
  split: 8
sn:
  policy: xy_sweep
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
