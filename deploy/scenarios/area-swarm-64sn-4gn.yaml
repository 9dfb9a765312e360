# Not a paper scenario: the xy/mobile mission with 64 SNs and 4 GNs (covernet's
# multi-GN extension, docs/model.md#several-gns). Sub-areas are numbered in the
# GN patrol order (boustrophedon); GN g serves SNs 16g..16g+15, i.e. rows 2g
# and 2g+1 of sub-areas, a 1024 x 256 m strip it patrols on its own.
name: area-swarm-64sn-4gn
description: 1024 m square, 8 x 8 sub-areas with one SN each, four patrolling GNs, MSCR depth 5 (32 m blocks)
seed: 1
time:
  step: 0.5        # s
  limit: 40000     # s; the mission normally ends when every report has arrived
area:
  side: 1024       # m
  depth: 5
  split: 8         # 64 SNs, 4 x 4 blocks of 32 m each
sn:
  policy: xy_sweep
  speed: 5         # m/s
  sensing_time: 10 # s hovering per sensing point
gn:
  mode: mobile_intermittent   # range defaults to the paper's for the mode (362 m)
  speed: 5
  count: 4
links:
  sn_gn:
    loss: 0.0
  gn_gateway:
    loss: 0.0
  gateway_ground:
    loss: 0.0
