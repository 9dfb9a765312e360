# covernet_ropeway_planner: seed 001: rope placement for rope cameras (proposed, k-means), checker, Tables 2-3.
covernet_layer(NAME covernet_ropeway_planner DIR ropeway/planner
  SOURCES
    centre_index.cpp
    kmeans_cluster_bound.cpp
    kmeans_planner.cpp
    merge_phase.cpp
    monitoring_points_csv.cpp
    nearest_point_index.cpp
    plan_checker.cpp
    plan_completion.cpp
    plan_json.cpp
    plan_metrics.cpp
    plan_svg.cpp
    point_grid.cpp
    proposed_planner.cpp
    rope_parameters.cpp
    rope_plan.cpp
    rope_schedule.cpp
    seed_distances.cpp
    ropeway_figure.cpp
    ropeway_maps.cpp
  DEPS covernet_geometry covernet_plot covernet_scenario
  LIBS nlohmann_json::nlohmann_json
)
