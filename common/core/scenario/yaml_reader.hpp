#pragma once
// A validating reader over a yaml-cpp document for scenario files. Every
// problem (missing key, wrong type, value out of range, unknown key) becomes a
// ScenarioError whose message names the full key path, e.g.
//   "cameras[0].range: must be in (0, inf), got -3".
//
// Each reader is one node of the document plus its key path. Reading a key
// declares that key allowed; finish() then rejects every key that no read
// declared, in the node and in every map reached from it. Usage:
//
//   YamlReader root = YamlReader::load_file(path);
//   const double horizon = root.require<double>("horizon", ValueRange::positive());
//   for (YamlReader cam : root.require_list("cameras")) {
//     const auto id = cam.optional<std::string>("id", "");
//     const double range = cam.require<double>("range", ValueRange::positive());
//     const auto repeat = cam.optional_choice("repeat", {"none", "loop"}, "none");
//   }
//   root.finish();  // "unknown key 'spede' in cameras[0] (allowed: id, range, ...)"
//
// Copies of a reader share the set of declared keys, so readers can be
// passed around by value.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/scenario/scenario_error.hpp"
#include "core/scenario/value_range.hpp"

namespace covernet::core {

namespace detail {
template <class T>
inline constexpr bool is_vector = false;
template <class U>
inline constexpr bool is_vector<std::vector<U>> = true;
}  // namespace detail

class YamlReader {
 public:
  // Reader over the root of a document that was parsed elsewhere.
  explicit YamlReader(YAML::Node root);
  // Throws ScenarioError for malformed YAML (with its line).
  static YamlReader parse(const std::string& text);
  // Throws ScenarioError if the file cannot be read or is malformed. Two
  // equal keys in one map are an error naming both lines (parse too).
  static YamlReader load_file(const std::string& path);
  // Larger scenario files are refused unread past this size.
  static constexpr std::size_t kMaxScenarioBytes = std::size_t{16} << 20;

  // Dotted key path from the root ("" for the root itself).
  const std::string& path() const;
  const YAML::Node& node() const;
  // 1-based source line of this node, 0 if unknown.
  int line() const;
  bool is_map() const { return node().IsMap(); }
  bool is_list() const { return node().IsSequence(); }

  // --- This node's own value ---------------------------------------------
  // Supported T: bool, integral types, floating-point types, std::string, and
  // std::vector of those. Numbers must be finite.
  template <class T>
  T as() const;
  // As as<T>(), and every number (also each element of a vector) must lie in `range`.
  template <class T>
  T as(const ValueRange& range) const;
  // The elements of this node, which must be a list; paths "key[0]", "key[1]", ...
  std::vector<YamlReader> items() const;

  // --- Keys of this node, which must be a map ----------------------------
  // Every call below declares `key` allowed, whether or not it is present.
  bool has(const std::string& key);
  // Declares a key allowed without reading it.
  void allow(const std::string& key);
  YamlReader child(const std::string& key);
  std::optional<YamlReader> optional_child(const std::string& key);

  template <class T>
  T require(const std::string& key) {
    return child(key).template as<T>();
  }
  template <class T>
  T require(const std::string& key, const ValueRange& range) {
    return child(key).template as<T>(range);
  }
  template <class T>
  T optional(const std::string& key, T fallback) {
    auto c = optional_child(key);
    return c ? c->template as<T>() : fallback;
  }
  template <class T>
  T optional(const std::string& key, T fallback, const ValueRange& range) {
    auto c = optional_child(key);
    return c ? c->template as<T>(range) : fallback;
  }
  // A string that must be one of `allowed`.
  std::string require_choice(const std::string& key, const std::vector<std::string>& allowed);
  std::string optional_choice(const std::string& key, const std::vector<std::string>& allowed,
                              std::string fallback);
  // A list (possibly empty); absent means empty for optional_list.
  std::vector<YamlReader> require_list(const std::string& key);
  std::vector<YamlReader> optional_list(const std::string& key);

  // Throws ScenarioError for the first key, in this node or any map reached
  // from it, that no read declared. Call once the whole subtree has been read.
  void finish() const;

  // Throws ScenarioError "<path>: <problem>" located at this node.
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  struct Document;
  YamlReader(std::shared_ptr<Document> doc, std::size_t entry);

  YamlReader make_child(const YAML::Node& node, std::string path) const;
  void expect_map() const;
  void declare(const std::string& key);

  bool as_bool() const;
  long long as_integer(long long low, long long high) const;
  double as_double() const;
  std::string as_string() const;
  void check_range(double value, const ValueRange& range) const;
  [[noreturn]] void fail_type(const char* expected) const;

  std::shared_ptr<Document> doc_;
  std::size_t entry_ = 0;
};

template <class T>
T YamlReader::as() const {
  if constexpr (std::is_same_v<T, bool>) {
    return as_bool();
  } else if constexpr (std::is_integral_v<T>) {
    static_assert(std::is_signed_v<T> || sizeof(T) < sizeof(long long),
                  "integer type too wide for scenario values");
    return static_cast<T>(as_integer(static_cast<long long>(std::numeric_limits<T>::min()),
                                     static_cast<long long>(std::numeric_limits<T>::max())));
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(as_double());
  } else if constexpr (std::is_same_v<T, std::string>) {
    return as_string();
  } else if constexpr (detail::is_vector<T>) {
    T out;
    for (const YamlReader& item : items()) out.push_back(item.template as<typename T::value_type>());
    return out;
  } else {
    static_assert(detail::is_vector<T>, "YamlReader::as: unsupported type");
  }
}

template <class T>
T YamlReader::as(const ValueRange& range) const {
  if constexpr (detail::is_vector<T>) {
    T out;
    for (const YamlReader& item : items()) out.push_back(item.template as<typename T::value_type>(range));
    return out;
  } else {
    static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "a range applies to numbers only");
    const T value = as<T>();
    check_range(static_cast<double>(value), range);
    return value;
  }
}

}  // namespace covernet::core
