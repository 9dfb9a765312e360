# Seed 001's Map 1 (98 points on a 4 m grid on a slope) as a running
# ropeway: the proposed plan at q = 0.75 (r_d = l_max = 10 m, theta = 90 deg),
# one camera per rope patrolling end to end at 1 m/s, every point's quota 0.5,
# coverage C_u and H1-H5 (seed 000) at the ground station over T = 600 s.
kind: ropeway
name: ropeway-map1
description: Map 1, proposed plan q = 0.75, patrol at 1 m/s, T = 600 s
seed: 1
plan:
  map: ../maps/map1-grid.csv   # relative to this file
  method: proposed             # proposed | kmeans (or file: plan.json from covernet plan-ropes)
  rd: 10
  lmax: 10
  theta_deg: 90
  q: 0.75
cameras:
  speed: 1                     # m/s along the rope
  schedule: patrol             # patrol | dwell
  dwell: 10                    # s, dwell schedule: at the end with the higher quota
  recovery_dwell: 20           # s at a merged point whose other camera died
coverage:
  quota: 0.5
time:
  step: 0.5
  horizon: 600                 # T, s
