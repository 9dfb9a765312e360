# Seed 002's setting (Fig. 5, (alpha_x, alpha_y) = (0.3, 0.2)) as a mission:
# one drone at y_init = (2, -2) drops 12 sensors on the 5 x 5 grid, 1 m apart,
# targets chosen online by SMI from the true landing positions so far.
kind: scatter
name: scatter-paper
description: 5 x 5 grid 1 m apart, one drone from (2, -2), 12 sensors, SMI
seed: 1
time:
  step: 0.5      # s
  limit: 3600    # s; the mission normally ends when every drop is recorded
grid:
  size: 5
  spacing: 1     # m
gp:
  gamma: 1
  epsilon: 0.01  # kernel floor
landing:
  alpha_x: 0.3
  alpha_y: 0.2
  beta: 0.01
planner:
  method: smi    # smi | mi | random
  sensors: 12
drones:
  count: 1
  speed: 1       # m/s
  homes: [[2, -2]]
