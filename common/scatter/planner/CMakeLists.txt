# covernet_scatter_planner: seed 002: GP sensor scattering by drone (SMI, MI greedy), Fig. 5 experiment.
covernet_layer(NAME covernet_scatter_planner DIR scatter/planner
  SOURCES
    cell_expectation.cpp
    gauss_hermite.cpp
    incremental_cholesky.cpp
    landing_model.cpp
    lattice_rule.cpp
    mi_greedy.cpp
    point_buckets.cpp
    rbf_kernel.cpp
    scatter_drop.cpp
    scatter_experiment.cpp
    scatter_gp.cpp
    scatter_output.cpp
    scatter_random.cpp
    scatter_target_chooser.cpp
    smi_local.cpp
    smi_planner.cpp
    unselected_precision.cpp
  DEPS covernet_geometry covernet_plot
  LIBS Eigen3::Eigen nlohmann_json::nlohmann_json
)
