# The failure-recovery test: the same field under the dwell schedule; cam1 is
# killed (SIGKILL, never restarted) at 20 s. The clock declares it lost once
# its DDS liveliness is gone; the cameras on the other ropes of its merged
# points then dwell there.
kind: ropeway
name: small-ropeway-kill
plan:
  map: small-ropeway-points.csv
  q: 0.5
  rd: 4
  lmax: 6
cameras:
  speed: 1
  schedule: dwell
  dwell: 4
  recovery_dwell: 10
coverage:
  quota: 0.4
time:
  horizon: 80
faults:
  - {action: kill, target: cam1, at: 20}
