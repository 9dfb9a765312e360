#pragma once
// DIR/manifest.json: what a key-material folder was made for (scenario,
// domains, validity) and which processes it holds, so that a deployment can be
// checked without the scenario file.

#include <filesystem>
#include <string>
#include <vector>

#include "security/domain_range.hpp"
#include "security/validity.hpp"

namespace covernet::security {

struct ManifestProcess {
  std::string id;
  std::string role;
  std::string subject;
};

struct Manifest {
  std::string scenario;
  DomainRange domains;
  Validity validity;
  std::vector<ManifestProcess> processes;
};

std::string manifest_json(const Manifest& manifest);

// Throws SecurityError naming DIR/manifest.json if it is missing or not a manifest.
Manifest read_manifest(const std::filesystem::path& dir);

}  // namespace covernet::security
