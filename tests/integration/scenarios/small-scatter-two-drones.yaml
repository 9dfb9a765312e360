# A short two-drone scatter mission for the run-equals-sim test: 3 x 3 grid,
# 5 sensors, fast drones.
kind: scatter
name: small-scatter-two-drones
seed: 3
grid:
  size: 3
  spacing: 1
planner:
  method: smi
  sensors: 5
drones:
  count: 2
  speed: 2
  homes: [[0, -2], [2, -2]]
