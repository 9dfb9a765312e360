// libFuzzer target: any bytes as a scenario file, through the loaders that
// `covernet sim`/`run` use (the file reader, every mission kind's loader and
// its mission). Bad input must be a ScenarioError; anything else (another
// exception, a crash, a sanitizer report) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "area/area_mission.hpp"
#include "core/scenario/scenario_error.hpp"
#include "core/scenario/yaml_reader.hpp"
#include "ropeway/ropeway_mission.hpp"
#include "scatter/scatter_mission.hpp"

namespace {

// One file per fuzzing process: the loader reads files (size bound, NUL check).
const std::string& scratch_file() {
  static const std::string path = "/tmp/covernet-fuzz-scenario-" + std::to_string(getpid()) + ".yaml";
  return path;
}

template <class Load>
void try_load(const Load& load) {
  try {
    load();
  } catch (const covernet::core::ScenarioError&) {
    // bad input, named: expected
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace covernet::core;
  FILE* f = std::fopen(scratch_file().c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  const std::string& path = scratch_file();
  try_load([&] { AreaMission mission(load_area_scenario_file(path)); });
  try_load([&] { ScatterMission mission(load_scatter_scenario_file(path)); });
  try_load(
      [&] { RopewayMission mission(load_ropeway_scenario(YamlReader::load_file(path), "/nonexistent")); });
  return 0;
}
