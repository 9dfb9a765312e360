# Paper Fig. 1 / Table 1 (seed 000) with the uniform quota 0.5 of the paper's
# H2/H3 example: H1 = 0.4933, H2 = 0.3867, H3 = 0.1322.
kind: camera_coverage
name: seed000-fig1-uniform
description: Paper Fig. 1 with quota 0.5 at every point
horizon: 500            # s
default_quota: 0.5
points:
  - {id: "1", position: [0, 0]}
  - {id: "2", position: [5, 0]}
  - {id: "3", position: [10, 0]}
  - {id: "4", position: [15, 0]}
  - {id: "5", position: [20, 0]}
  - {id: "6", position: [25, 0]}
cameras:
  - id: camera
    range: 8            # m
    speed: 1            # m/s
    repeat: back_and_forth
    waypoints:
      - [0, 0]
      - [25, 0]
