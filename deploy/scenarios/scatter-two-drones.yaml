# The paper's grid and landing model with two drones, homes below the lower
# corners; the ground station assigns each waiting drone the best target that
# the other is not already flying to.
kind: scatter
name: scatter-two-drones
description: 5 x 5 grid 1 m apart, two drones from (0, -2) and (4, -2), 12 sensors, SMI
seed: 1
time:
  step: 0.5
  limit: 3600
grid:
  size: 5
  spacing: 1
landing:
  alpha_x: 0.3
  alpha_y: 0.2
  beta: 0.01
planner:
  method: smi
  sensors: 12
drones:
  count: 2
  speed: 1
  homes: [[0, -2], [4, -2]]
