// The field mechanics the YAML loaders share (vehicle data, simulator configuration, library
// definition, mission): errors that read "<file>: <field>: <problem>", field paths, unknown-key
// rejection, conversions that fail with the field's name. What a field means, whether it is
// required and how it is checked stays with each loader.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace helix::config {

// The keys a YAML map may hold.
using Keys = std::initializer_list<std::string_view>;

// How an unknown key is reported: "unknown key", or followed by " (expected one of: a, b)".
enum class UnknownKey { kName, kNameAndAllowed };

// The fields of one YAML file (`origin`: its path, or a label); every failure throws
// Error("<origin>: <field>: <problem>").
template <class Error>
class YamlFields {
 public:
  explicit YamlFields(std::string origin) : origin_(std::move(origin)) {}

  const std::string& origin() const { return origin_; }

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw Error(origin_ + ": " + field + ": " + problem);
  }

  // "path.key" ("key" at the top level) and "path[index]".
  static std::string join(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  }
  static std::string at(const std::string& path, std::size_t index) {
    return path + "[" + std::to_string(index) + "]";
  }

  // The document of `text`; Error("<origin>: <problem>: <yaml-cpp's message>") when it is not
  // valid YAML, Error("<origin>: <path.key>: duplicate key") when a map anywhere in it holds a
  // key twice (yaml-cpp keeps both and a look-up finds the first: the second would be ignored),
  // Error("<origin>: <path>.?: a key that is not a name ...") for a key that is not a scalar (it
  // threw yaml-cpp's "bad conversion" out of every loader: found by fuzzing).
  YAML::Node parse(const std::string& text, const std::string& problem) const {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw Error(origin_ + ": " + problem + ": " + e.what());
    }
    reject_duplicate_keys(root, "");
    return root;
  }

  // Fails at "<path>.<key>" for the first key of the map `node` that is not in `allowed`.
  void reject_unknown_keys(const YAML::Node& node, const std::string& path, Keys allowed,
                           UnknownKey report = UnknownKey::kName) const {
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      if (contains(allowed, key)) {
        continue;
      }
      std::string problem = "unknown key";
      if (report == UnknownKey::kNameAndAllowed) {
        std::string list;
        for (const std::string_view a : allowed) {
          list += (list.empty() ? "" : ", ") + std::string(a);
        }
        problem += " (expected one of: " + list + ")";
      }
      fail(join(path, key), problem);
    }
  }

  // `node` as a T; fails at `field` with `problem` when it does not convert.
  template <class T>
  T as(const YAML::Node& node, const std::string& field, const std::string& problem) const {
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(field, problem);
    }
  }

  // A finite number: "expected a number" (not a scalar), "expected a number, got '<text>'",
  // "must be finite".
  double number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) {
      fail(field, "expected a number");
    }
    const double value = as<double>(node, field, "expected a number, got '" + node.Scalar() + "'");
    if (!std::isfinite(value)) {
      fail(field, "must be finite");
    }
    return value;
  }

  // A text (a YAML scalar): "empty" for a key without a value, "expected a text, got a list or a
  // map" (yaml-cpp alone would say "bad conversion", naming neither the file nor the field).
  std::string text(const YAML::Node& node, const std::string& field) const {
    if (node.IsNull()) {
      fail(field, "empty (expected a text)");
    }
    if (!node.IsScalar()) {
      fail(field, "expected a text, got a list or a map");
    }
    return node.Scalar();
  }

  // true or false: "expected true or false".
  bool boolean(const YAML::Node& node, const std::string& field) const {
    return as<bool>(node, field, "expected true or false");
  }

  // parent[key], when present, into *out: a finite number() for a double, a boolean() for a
  // bool; *out is left as it is when the key is absent.
  template <class T>
  void optional(const YAML::Node& parent, const std::string& path, std::string_view key,
                T* out) const {
    static_assert(std::is_same_v<T, double> || std::is_same_v<T, bool>);
    const YAML::Node node = parent[std::string(key)];
    if (!node) {
      return;
    }
    if constexpr (std::is_same_v<T, bool>) {
      *out = boolean(node, join(path, key));
    } else {
      *out = number(node, join(path, key));
    }
  }

 private:
  void reject_duplicate_keys(const YAML::Node& node, const std::string& path) const {
    if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        reject_duplicate_keys(node[i], at(path, i));
      }
    } else if (node.IsMap()) {
      std::vector<std::string> seen;
      for (const auto& entry : node) {
        if (!entry.first.IsScalar()) {  // `? [a, b]: 1`, `? {a: 1}: 2`, `: 3` (a null key)
          fail(join(path, "?"), "a key that is not a name (a list, a map or nothing)");
        }
        const std::string key = entry.first.Scalar();
        if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
          fail(join(path, key), "duplicate key");
        }
        seen.push_back(key);
        reject_duplicate_keys(entry.second, join(path, key));
      }
    }
  }

  static bool contains(Keys keys, std::string_view key) {
    for (const std::string_view k : keys) {
      if (k == key) {
        return true;
      }
    }
    return false;
  }

  std::string origin_;
};

// The largest text file a loader reads (helix's YAML files are a few kB; a library definition
// or a mission of thousands of entries stays far below).
inline constexpr std::uintmax_t kMaxTextFileBytes = 16u << 20;

// The whole text of the file at `path`; Error("<path>: <problem>") when it cannot be opened,
// Error("<path>: not a regular file") for a pipe, a device (/dev/zero) or a folder, whose read
// might never end, and Error("<path>: larger than 16 MiB") — both checked before reading.
template <class Error>
std::string read_text_file(const std::string& path, const std::string& problem) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw Error(path + ": not a regular file");
  }
  if (!ec && std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxTextFileBytes) {
      throw Error(path + ": larger than 16 MiB");
    }
  }
  std::ifstream in(path);
  if (!in) {
    throw Error(path + ": " + problem);
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace helix::config
