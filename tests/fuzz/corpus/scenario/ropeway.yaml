# A short ropeway mission for the run = sim test: 12 points on a 5 m grid,
# the proposed plan at q = 0.5, cameras patrolling at 1 m/s for 60 s.
kind: ropeway
name: small-ropeway
plan:
  map: small-ropeway-points.csv
  q: 0.5
cameras:
  speed: 1
time:
  horizon: 60
