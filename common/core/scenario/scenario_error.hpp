#pragma once
// The one error type for bad input in scenario files. It carries the key path
// ("cameras[1].speed") so that every front end can point at the offending key,
// and the source line when the YAML node knows it.

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace covernet::core {

class ScenarioError : public std::runtime_error {
 public:
  // `message` is the complete sentence shown to the user and must name the
  // key; `line` is 1-based, 0 when unknown.
  ScenarioError(std::string key_path, const std::string& message, int line = 0)
      : std::runtime_error(message), key_path_(std::move(key_path)), line_(line) {}

  // Dotted path from the document root; "" for the document itself.
  const std::string& key_path() const noexcept { return key_path_; }
  int line() const noexcept { return line_; }

  // "FILE:LINE: message" (or "FILE: message"), the compiler-style form that
  // editors and grep understand.
  std::string located(std::string_view file) const {
    // Appended piece by piece: `":" + std::to_string(line_)` makes GCC 12 at
    // -O3 report a false -Wrestrict (an insert at position 0 of a temporary).
    std::string out(file);
    if (line_ > 0) {
      out += ':';
      out += std::to_string(line_);
    }
    out += ": ";
    out += what();
    return out;
  }

 private:
  std::string key_path_;
  int line_ = 0;
};

}  // namespace covernet::core
