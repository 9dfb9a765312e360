# Small test mission with 30 % real packet loss on the SN-GN and GN-gateway
# links (applied by `covernet run --netns`; `sim` has no packets to lose), so
# its timeline must equal the loss-free `sim` in lockstep.
name: small-xy-mobile-packet-loss30
seed: 7
time: {step: 0.5, limit: 20000}
area: {side: 256, depth: 3, split: 2}
sn: {policy: xy_sweep, speed: 5, sensing_time: 10, batch: 5}
gn: {mode: mobile_intermittent, range: 90.5, speed: 5}
links:
  sn_gn: {packet_loss: 0.3}
  gn_gateway: {packet_loss: 0.3}
