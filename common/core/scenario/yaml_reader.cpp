#include "core/scenario/yaml_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "core/io/bounded_read.hpp"

namespace covernet::core {

// One entry per node reached through any reader of the document, keyed by its
// path (unique within a document), so that copies and repeated look-ups of a
// node share one set of declared keys.
struct YamlReader::Document {
  struct Entry {
    YAML::Node node;
    std::string path;
    std::vector<std::string> declared;  // in declaration order, for messages
  };
  std::vector<Entry> entries;
  std::unordered_map<std::string, std::size_t> by_path;
};

namespace {

std::string join_key(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string where(const std::string& path) { return path.empty() ? "at top level" : "in " + path; }

std::string subject(const std::string& path) { return path.empty() ? "top level" : path; }

int line_of(const YAML::Node& node) {
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : 0;
}

std::string describe_value(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    default:
      return "no value";
  }
}

bool is_under(const std::string& path, const std::string& base) {
  if (base.empty() || path == base) return true;
  return path.size() > base.size() && path.compare(0, base.size(), base) == 0 &&
         (path[base.size()] == '.' || path[base.size()] == '[');
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The declared key a typo most likely meant, if any is close enough.
std::optional<std::string> closest_key(const std::string& key, const std::vector<std::string>& declared) {
  std::optional<std::string> best;
  std::size_t best_distance = std::min<std::size_t>(2, key.size() / 2) + 1;
  for (const auto& candidate : declared) {
    const std::size_t d = edit_distance(key, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

std::string join_list(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out.empty() ? "none" : out;
}

}  // namespace

YamlReader::YamlReader(YAML::Node root) : doc_(std::make_shared<Document>()) {
  doc_->entries.push_back({std::move(root), "", {}});
  doc_->by_path.emplace("", 0);
}

YamlReader::YamlReader(std::shared_ptr<Document> doc, std::size_t entry)
    : doc_(std::move(doc)), entry_(entry) {}

namespace {

// yaml-cpp 0.7 keeps the first of two equal keys and drops the second without
// a word; a scenario must never mean something other than what it says.
// `visited` holds the source offsets of the collections already walked, so an
// alias is walked once (an alias bomb stays linear).
void reject_duplicate_keys(const YAML::Node& node, const std::string& path,
                           std::unordered_set<int>& visited) {
  if (!node.IsMap() && !node.IsSequence()) return;
  const int pos = node.Mark().pos;
  if (pos >= 0 && !visited.insert(pos).second) return;
  if (node.IsSequence()) {
    std::size_t i = 0;
    for (const YAML::Node& item : node)
      reject_duplicate_keys(item, path + "[" + std::to_string(i++) + "]", visited);
    return;
  }
  std::unordered_map<std::string, int> first_line;
  for (const auto& entry : node) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string("?");
    const int line = entry.first.Mark().line + 1;
    const std::string key_path = join_key(path, key);
    if (entry.first.IsScalar()) {
      const auto [it, fresh] = first_line.emplace(key, line);
      if (!fresh) {
        throw ScenarioError(key_path,
                            "duplicate key '" + key_path + "' at lines " + std::to_string(it->second) +
                                " and " + std::to_string(line) + " (keep one)",
                            line);
      }
    }
    reject_duplicate_keys(entry.second, key_path, visited);
  }
}

}  // namespace

YamlReader YamlReader::parse(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError("", "invalid YAML: " + e.msg, e.mark.line >= 0 ? e.mark.line + 1 : 0);
  } catch (const YAML::Exception& e) {
    throw ScenarioError("", "invalid YAML: " + e.msg, e.mark.line >= 0 ? e.mark.line + 1 : 0);
  }
  std::unordered_set<int> visited;
  reject_duplicate_keys(root, "", visited);
  return YamlReader(root);
}

YamlReader YamlReader::load_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ScenarioError("", "cannot read scenario file: it is a directory");
  }
  // A scenario is a few kB: reading /dev/zero or a multi-GB file must stop.
  std::optional<std::string> read;
  try {
    read = read_file_bounded(path, kMaxScenarioBytes);
  } catch (const std::runtime_error&) {
    throw ScenarioError("", std::string("cannot read scenario file: ") + std::strerror(errno));
  }
  if (!read) {
    throw ScenarioError("", "scenario file is larger than " + std::to_string(kMaxScenarioBytes >> 20) +
                                " MiB (scenarios are a few kB); refusing to read it");
  }
  const std::string& text = *read;
  if (text.find('\0') != std::string::npos) {
    throw ScenarioError("", "scenario file contains a NUL byte: it is not a YAML text file");
  }
  return parse(text);
}

const std::string& YamlReader::path() const { return doc_->entries[entry_].path; }

const YAML::Node& YamlReader::node() const { return doc_->entries[entry_].node; }

int YamlReader::line() const { return line_of(node()); }

YamlReader YamlReader::make_child(const YAML::Node& node, std::string child_path) const {
  const auto found = doc_->by_path.find(child_path);
  if (found != doc_->by_path.end()) return YamlReader(doc_, found->second);
  const std::size_t index = doc_->entries.size();
  doc_->by_path.emplace(child_path, index);
  doc_->entries.push_back({node, std::move(child_path), {}});
  return YamlReader(doc_, index);
}

void YamlReader::fail(const std::string& problem) const {
  throw ScenarioError(path(), subject(path()) + ": " + problem, line());
}

void YamlReader::fail_type(const char* expected) const {
  fail(std::string("expected ") + expected + ", got " + describe_value(node()));
}

void YamlReader::expect_map() const {
  if (!node().IsMap()) fail_type("a map");
}

void YamlReader::declare(const std::string& key) {
  auto& declared = doc_->entries[entry_].declared;
  if (std::find(declared.begin(), declared.end(), key) == declared.end()) declared.push_back(key);
}

void YamlReader::allow(const std::string& key) {
  expect_map();
  declare(key);
}

bool YamlReader::has(const std::string& key) {
  expect_map();
  declare(key);
  const YAML::Node& n = node();
  return n[key].IsDefined();
}

YamlReader YamlReader::child(const std::string& key) {
  expect_map();
  declare(key);
  const YAML::Node& n = node();
  const YAML::Node value = n[key];
  if (!value.IsDefined()) {
    std::string message = "missing required key '" + key + "' " + where(path());
    // A misspelt required key is reported here, before finish() could call it unknown.
    for (const auto& kv : n) {
      const auto present = kv.first.as<std::string>("");
      if (!present.empty() && closest_key(present, {key})) {
        message += " (is '" + present + "' a typo?)";
        break;
      }
    }
    throw ScenarioError(join_key(path(), key), message, line());
  }
  return make_child(value, join_key(path(), key));
}

std::optional<YamlReader> YamlReader::optional_child(const std::string& key) {
  expect_map();
  declare(key);
  const YAML::Node& n = node();
  const YAML::Node value = n[key];
  // An explicit empty value ("speed:" or "speed: ~") means "use the default".
  if (!value.IsDefined() || value.IsNull()) return std::nullopt;
  return make_child(value, join_key(path(), key));
}

std::vector<YamlReader> YamlReader::items() const {
  if (!node().IsSequence()) fail_type("a list");
  std::vector<YamlReader> out;
  out.reserve(node().size());
  for (std::size_t i = 0; i < node().size(); ++i) {
    out.push_back(make_child(node()[i], path() + "[" + std::to_string(i) + "]"));
  }
  return out;
}

std::vector<YamlReader> YamlReader::require_list(const std::string& key) { return child(key).items(); }

std::vector<YamlReader> YamlReader::optional_list(const std::string& key) {
  auto c = optional_child(key);
  return c ? c->items() : std::vector<YamlReader>{};
}

std::string YamlReader::require_choice(const std::string& key, const std::vector<std::string>& allowed) {
  YamlReader c = child(key);
  std::string value = c.as<std::string>();
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    c.fail("must be one of " + join_list(allowed) + ", got '" + value + "'");
  }
  return value;
}

std::string YamlReader::optional_choice(const std::string& key, const std::vector<std::string>& allowed,
                                        std::string fallback) {
  if (!optional_child(key)) return fallback;
  return require_choice(key, allowed);
}

bool YamlReader::as_bool() const {
  if (!node().IsScalar()) fail_type("true or false");
  try {
    return node().as<bool>();
  } catch (const YAML::BadConversion&) {
    fail_type("true or false");
  }
}

long long YamlReader::as_integer(long long low, long long high) const {
  if (!node().IsScalar()) fail_type("an integer");
  long long value = 0;
  try {
    value = node().as<long long>();
  } catch (const YAML::BadConversion&) {
    fail_type("an integer");
  }
  if (value < low || value > high) {
    fail("must be in [" + std::to_string(low) + ", " + std::to_string(high) + "], got " + node().Scalar());
  }
  return value;
}

double YamlReader::as_double() const {
  if (!node().IsScalar()) fail_type("a number");
  double value = 0.0;
  try {
    value = node().as<double>();
  } catch (const YAML::BadConversion&) {
    fail_type("a number");
  }
  if (!std::isfinite(value)) fail("must be a finite number, got " + node().Scalar());
  return value;
}

std::string YamlReader::as_string() const {
  if (!node().IsScalar()) fail_type("a string");
  return node().Scalar();
}

void YamlReader::check_range(double value, const ValueRange& range) const {
  if (!range.contains(value)) {
    fail("must be in " + range.describe() + ", got " + node().Scalar());
  }
}

void YamlReader::finish() const {
  // Entries are in the order the loader reached them, which follows the
  // document, so the first report is the first problem a reader would see.
  for (const auto& entry : doc_->entries) {
    if (!is_under(entry.path, path()) || !entry.node.IsMap()) continue;
    for (const auto& kv : entry.node) {
      std::string key;
      try {
        key = kv.first.as<std::string>();
      } catch (const YAML::Exception&) {
        throw ScenarioError(entry.path, "unsupported key (not a plain name) " + where(entry.path),
                            line_of(kv.first));
      }
      if (std::find(entry.declared.begin(), entry.declared.end(), key) != entry.declared.end()) {
        continue;
      }
      std::string message =
          "unknown key '" + key + "' " + where(entry.path) + " (allowed: " + join_list(entry.declared) + ")";
      if (auto guess = closest_key(key, entry.declared)) message += "; did you mean '" + *guess + "'?";
      throw ScenarioError(join_key(entry.path, key), message, line_of(kv.first));
    }
  }
}

}  // namespace covernet::core
