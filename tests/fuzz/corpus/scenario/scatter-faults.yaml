# The two-drone scatter mission with faults: a drone killed (SIGKILL) in
# flight, the ground station killed between two drop reports, the other drone
# killed after a drop. `covernet run` must still record every drop once and
# write sim's scatter_run.csv.
kind: scatter
name: small-scatter-faults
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
faults:
  - {action: kill, target: uav0, at: 2, restart_after: 3}
  - {action: kill, target: ground_station, at: 3.2, restart_after: 2}
  - {action: kill, target: uav1, at: 8.2, restart_after: 1}
