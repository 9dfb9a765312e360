# Paper Fig. 1 / Table 1 (seed 000): six monitoring points 5 m apart on a line,
# one camera moving back and forth between point 1 and point 6 at 1 m/s with a
# range of 8 m. The horizon is ten 50 s periods. Quotas graded as in the
# paper's H3/H4/H5 example. `covernet coverage` gives
# C = 0.32, 0.52, 0.64, 0.64, 0.52, 0.32; H1 = 0.4933, H3 = 0.0283, H4 = 0.0562, H5 = 0.
kind: camera_coverage
name: seed000-fig1
description: Paper Fig. 1 with quotas 0.3 / 0.5 / 0.6 (points 1,6 / 2,5 / 3,4)
horizon: 500            # s
points:
  - {id: "1", position: [0, 0], quota: 0.3}
  - {id: "2", position: [5, 0], quota: 0.5}
  - {id: "3", position: [10, 0], quota: 0.6}
  - {id: "4", position: [15, 0], quota: 0.6}
  - {id: "5", position: [20, 0], quota: 0.5}
  - {id: "6", position: [25, 0], quota: 0.3}
cameras:
  - id: camera
    range: 8            # m
    speed: 1            # m/s
    repeat: back_and_forth
    waypoints:
      - [0, 0]          # point 1
      - [25, 0]         # point 6
