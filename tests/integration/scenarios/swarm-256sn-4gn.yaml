# 256 SNs (16 x 16 sub-areas of 64 m) and four GNs, gateway and ground
# station: 262 agents, 263 processes with the clock, more than one host's DDS port layout
# holds. The multi-host drill (hosts_plan_test.sh) runs it over four
# namespace "machines" (hosts-4-machines-256sn.yaml); `covernet sim` is its reference.
name: swarm-256sn-4gn
seed: 1
time:
  step: 0.5        # s
  limit: 40000     # s; the mission normally ends when every report has arrived
area:
  side: 1024       # m
  depth: 5
  split: 16
sn:
  policy: xy_sweep
  speed: 5         # m/s
  sensing_time: 10 # s hovering per sensing point
gn:
  mode: mobile_intermittent
  speed: 5
  count: 4
links:
  sn_gn:
    loss: 0.0
  gn_gateway:
    loss: 0.0
  gateway_ground:
    loss: 0.0
