# Small test mission for `covernet run --netns`: a 20 kB/s cap on the real
# SN-GN links and an outage of GN-gateway (emulated and real) from 100 s to
# 150 s. In lockstep the timeline must still equal `sim`.
name: small-xy-mobile-outage-bandwidth
seed: 7
time: {step: 0.5, limit: 20000}
area: {side: 256, depth: 3, split: 2}
sn: {policy: xy_sweep, speed: 5, sensing_time: 10, batch: 5}
gn: {mode: mobile_intermittent, range: 90.5, speed: 5}
links:
  sn_gn: {bandwidth: 20000}
  gn_gateway: {outages: [{start: 100, end: 150}]}
