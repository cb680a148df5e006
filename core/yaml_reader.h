#pragma once
// Strict reading of YAML: every value is read through a YamlNode that knows where it came from
// (file:line:column, or the --set override that made it) and turns every mistake into a one-line
// InputError. Unknown keys are errors with the closest valid key suggested.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/vec.h"

namespace parallax {

// Where the nodes of one document came from: the file label and the overrides applied to it.
struct YamlSource {
  std::string file;                              // "cavity.yaml"
  std::map<std::string, std::string> overrides;  // dotted key -> "--set key=value"
};

class YamlNode {
 public:
  YamlNode(YAML::Node node, std::string path, const YamlSource* source);

  const std::string& path() const { return path_; }  // "fluid.viscosity", "" for the root
  std::string where() const;                         // "cavity.yaml:3:3" or "--set a.b=1"
  [[noreturn]] void fail(const std::string& message) const;

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_null() const { return !node_ || node_.IsNull(); }
  std::size_t size() const { return node_.size(); }

  // Map access. require() fails with "missing key 'k' in 'path'"; get() is empty when absent.
  bool has(const std::string& key) const;
  YamlNode require(const std::string& key) const;
  std::optional<YamlNode> get(const std::string& key) const;
  // Fails on the first key not in `allowed`, naming it and the closest allowed key.
  void only_keys(std::initializer_list<const char*> allowed) const;
  void only_keys(const std::vector<std::string>& allowed) const;
  std::vector<std::string> keys() const;
  // The one key of a single-entry map such as {wall: {...}}; fails unless exactly one of `allowed`.
  std::string single_key(const std::vector<std::string>& allowed, const std::string& what) const;
  std::vector<YamlNode> elements() const;                         // a sequence's items
  std::vector<std::pair<std::string, YamlNode>> entries() const;  // a map's items, in order

  double number() const;        // finite
  double positive() const;      // > 0
  double non_negative() const;  // >= 0
  long integer() const;
  bool boolean() const;
  std::string text() const;
  std::string choice(const std::vector<std::string>& allowed) const;
  std::vector<double> numbers() const;
  std::vector<int> integers() const;
  Vec vec(int dim) const;  // exactly dim numbers; z = 0 in 2D

  double number_or(const std::string& key, double fallback) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;

 private:
  YAML::Node node_;
  std::string path_;
  const YamlSource* source_;
  std::string key_where(const std::string& key) const;
};

// The closest of `candidates` to `word` by edit distance, or "" when none is close.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

// Fails on a key given twice in any map of `node` (recursively), naming the key's dotted path and
// the line and column of both occurrences; `label` is what a location is relative to ("cavity.yaml"
// or "--set a.b={...}"), `path` the dotted path of `node`. yaml-cpp keeps both entries, and a read
// by key would silently take the first.
void require_unique_keys(const YAML::Node& node, const std::string& label,
                         const std::string& path = "");

// Applies "dotted.key=value" to a document (numbers in the path index sequences); the value is read
// as YAML, so lists and maps work: --set domain.box=[[0,0],[2,1]]. Fails on a malformed override.
void apply_override(YAML::Node& root, const std::string& assignment, YamlSource& source);

}  // namespace parallax
