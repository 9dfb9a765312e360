# Not a paper scenario: the xy/mobile mission with 16 SNs and 2 GNs (covernet's
# multi-GN extension, docs/model.md#several-gns). Sub-areas are numbered in the
# GN patrol order (boustrophedon); gn0 serves SNs 0-7 (the lower two rows of
# sub-areas), gn1 SNs 8-15 (the upper two), each patrolling its own rows.
name: area-swarm-16sn-2gn
description: 1024 m square, 4 x 4 sub-areas with one SN each, two patrolling GNs, MSCR depth 5 (32 m blocks)
seed: 1
time:
  step: 0.5        # s
  limit: 40000     # s; the mission normally ends when every report has arrived
area:
  side: 1024       # m
  depth: 5
  split: 4         # 16 SNs, 8 x 8 blocks of 32 m each
sn:
  policy: xy_sweep
  speed: 5         # m/s
  sensing_time: 10 # s hovering per sensing point
gn:
  mode: mobile_intermittent   # range defaults to the paper's for the mode (362 m)
  speed: 5
  count: 2
links:
  sn_gn:
    loss: 0.0
  gn_gateway:
    loss: 0.0
  gateway_ground:
    loss: 0.0
