#include "core/step/bundle.hpp"

namespace covernet::core {

std::string to_string(const BundleId& id) { return id.origin + "#" + std::to_string(id.seq); }

}  // namespace covernet::core
