# 256 SNs (16 x 16 sub-areas of 64 m), one GN, gateway and ground station:
# 259 agents, 260 processes with the clock. More than one host's DDS port
# layout holds, so `covernet run` refuses it; `covernet sim` runs it.
name: large-split16
seed: 1
time:
  step: 0.5        # s
  limit: 40000     # s
area:
  side: 1024       # m
  depth: 5
  split: 16
sn:
  policy: bfs
  speed: 5         # m/s
  sensing_time: 10 # s hovering per sensing point
  batch: 5
gn:
  mode: mobile_intermittent
  speed: 5
links:
  sn_gn:
    loss: 0.0
  gn_gateway:
    loss: 0.0
  gateway_ground:
    loss: 0.0
