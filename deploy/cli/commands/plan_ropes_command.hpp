#pragma once
// `covernet plan-ropes POINTS.csv --rd 10 --lmax 10 --theta-deg 90 --q 0.75
// --method proposed|kmeans --out plan.json [--svg plan.svg]`: seed 001's rope
// placement. Plans, checks the plan against every rope-placement constraint (docs/model.md#rope-placement)
// and writes plan.json (and a plan-view drawing). Exit 2 on bad input, 1 if the plan broke a constraint (a
// bug: the plan is still written for inspection).

#include <CLI/CLI.hpp>

namespace covernet::cli {

void register_plan_ropes_command(CLI::App& app, int& exit_code);

}  // namespace covernet::cli
