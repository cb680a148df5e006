#include "core/yaml_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/errors.h"

namespace parallax {

namespace {

std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string quoted_list(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "'" : ", '") + w + "'";
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) best_distance = d, best = c;
  }
  return best;
}

YamlNode::YamlNode(YAML::Node node, std::string path, const YamlSource* source)
    : node_(std::move(node)), path_(std::move(path)), source_(source) {}

namespace {

// The override that produced `path`, if any: the longest override key at or above it, or, for a map
// that exists only because an override created a key inside it, an override below it.
const std::string* override_for(const YamlSource& source, const std::string& path) {
  const std::string* found = nullptr;
  std::size_t found_length = 0;
  for (const auto& [key, text] : source.overrides) {
    const bool covers = path == key || path.rfind(key + ".", 0) == 0;
    if (covers && key.size() >= found_length) found = &text, found_length = key.size();
  }
  return found;
}

std::string mark_where(const YamlSource& source, const YAML::Mark& mark) {
  if (mark.is_null()) return source.file;
  return fmt::format("{}:{}:{}", source.file, mark.line + 1, mark.column + 1);
}

}  // namespace

std::string YamlNode::where() const {
  if (const auto* o = override_for(*source_, path_)) return *o;
  return mark_where(*source_, node_.Mark());
}

std::string YamlNode::key_where(const std::string& key) const {
  const std::string path = child_path(path_, key);
  if (const auto* o = override_for(*source_, path)) return *o;
  for (const auto& entry : node_) {
    if (entry.first.Scalar() == key) return mark_where(*source_, entry.first.Mark());
  }
  return where();
}

void YamlNode::fail(const std::string& message) const {
  throw InputError(fmt::format("{}: {}", where(), message));
}

bool YamlNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YamlNode YamlNode::require(const std::string& key) const {
  if (!node_.IsMap()) fail(fmt::format("'{}' must be a map with key '{}'", path_, key));
  if (!node_[key]) {
    fail(path_.empty() ? fmt::format("missing key '{}'", key)
                       : fmt::format("missing key '{}' in '{}'", key, path_));
  }
  return YamlNode(node_[key], child_path(path_, key), source_);
}

std::optional<YamlNode> YamlNode::get(const std::string& key) const {
  if (!node_.IsMap() || !node_[key]) return std::nullopt;
  return YamlNode(node_[key], child_path(path_, key), source_);
}

std::vector<std::string> YamlNode::keys() const {
  std::vector<std::string> out;
  if (node_.IsMap()) {
    for (const auto& entry : node_) out.push_back(entry.first.Scalar());
  }
  return out;
}

void YamlNode::only_keys(std::initializer_list<const char*> allowed) const {
  only_keys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlNode::only_keys(const std::vector<std::string>& allowed) const {
  if (is_null()) return;
  if (!node_.IsMap())
    fail(fmt::format("'{}' must be a map (keys: {})", path_, quoted_list(allowed)));
  for (const auto& key : keys()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    const std::string near = closest_match(key, allowed);
    const std::string in = path_.empty() ? "the scene" : "'" + path_ + "'";
    const std::string hint = allowed.empty() ? std::string(" (it takes no settings)")
                             : near.empty() ? fmt::format(" (valid keys: {})", quoted_list(allowed))
                                            : fmt::format(" (did you mean '{}'?)", near);
    throw InputError(fmt::format("{}: unknown key '{}' in {}{}", key_where(key), key, in, hint));
  }
}

std::string YamlNode::single_key(const std::vector<std::string>& allowed,
                                 const std::string& what) const {
  if (node_.IsScalar()) {  // the short form: "left: periodic"
    const std::string key = node_.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) return key;
    const std::string near = closest_match(key, allowed);
    fail(fmt::format("unknown {} '{}' in '{}'{}", what, key, path_,
                     near.empty() ? " (one of " + quoted_list(allowed) + ")"
                                  : " (did you mean '" + near + "'?)"));
  }
  only_keys(allowed);
  if (!node_.IsMap() || node_.size() != 1) {
    fail(fmt::format("'{}' must name exactly one {} (one of {})", path_, what,
                     quoted_list(allowed)));
  }
  return node_.begin()->first.Scalar();
}

std::vector<YamlNode> YamlNode::elements() const {
  if (!node_.IsSequence()) fail(fmt::format("'{}' must be a list", path_));
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], child_path(path_, std::to_string(i)), source_);
  }
  return out;
}

std::vector<std::pair<std::string, YamlNode>> YamlNode::entries() const {
  if (is_null()) return {};
  if (!node_.IsMap()) fail(fmt::format("'{}' must be a map", path_));
  std::vector<std::pair<std::string, YamlNode>> out;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    out.emplace_back(key, YamlNode(entry.second, child_path(path_, key), source_));
  }
  return out;
}

double YamlNode::number() const {
  double value = 0.0;
  if (!node_.IsScalar() || !YAML::convert<double>::decode(node_, value)) {
    fail(fmt::format("'{}' must be a number, not '{}'", path_, scalar_text(node_)));
  }
  if (!std::isfinite(value)) fail(fmt::format("'{}' must be a finite number", path_));
  return value;
}

double YamlNode::positive() const {
  const double v = number();
  if (v <= 0.0) fail(fmt::format("'{}' must be positive, not {}", path_, scalar_text(node_)));
  return v;
}

double YamlNode::non_negative() const {
  const double v = number();
  if (v < 0.0) fail(fmt::format("'{}' must not be negative, not {}", path_, scalar_text(node_)));
  return v;
}

long YamlNode::integer() const {
  long value = 0;
  if (!node_.IsScalar() || !YAML::convert<long>::decode(node_, value)) {
    fail(fmt::format("'{}' must be a whole number, not '{}'", path_, scalar_text(node_)));
  }
  return value;
}

bool YamlNode::boolean() const {
  bool value = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, value)) {
    fail(fmt::format("'{}' must be true or false, not '{}'", path_, scalar_text(node_)));
  }
  return value;
}

std::string YamlNode::text() const {
  if (!node_.IsScalar()) fail(fmt::format("'{}' must be a text value", path_));
  return node_.Scalar();
}

std::string YamlNode::choice(const std::vector<std::string>& allowed) const {
  const std::string value = text();
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return value;
  const std::string near = closest_match(value, allowed);
  fail(fmt::format("'{}' is '{}', which is not one of {}{}", path_, value, quoted_list(allowed),
                   near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

std::vector<double> YamlNode::numbers() const {
  std::vector<double> out;
  for (const auto& e : elements()) out.push_back(e.number());
  return out;
}

std::vector<int> YamlNode::integers() const {
  std::vector<int> out;
  for (const auto& e : elements()) {
    const long v = e.integer();
    if (v < 1 || v > 1L << 24) e.fail(fmt::format("'{}' must be between 1 and 2^24", e.path()));
    out.push_back(static_cast<int>(v));
  }
  return out;
}

Vec YamlNode::vec(int dim) const {
  const auto values = numbers();
  if (static_cast<int>(values.size()) != dim) {
    fail(fmt::format("'{}' must have {} components (the domain is {}D), not {}", path_, dim, dim,
                     values.size()));
  }
  Vec v = Vec::Zero();
  for (int a = 0; a < dim; ++a) v[a] = values[a];
  return v;
}

double YamlNode::number_or(const std::string& key, double fallback) const {
  const auto n = get(key);
  return n && !n->is_null() ? n->number() : fallback;
}

bool YamlNode::boolean_or(const std::string& key, bool fallback) const {
  const auto n = get(key);
  return n && !n->is_null() ? n->boolean() : fallback;
}

std::string YamlNode::text_or(const std::string& key, const std::string& fallback) const {
  const auto n = get(key);
  return n && !n->is_null() ? n->text() : fallback;
}

void require_unique_keys(const YAML::Node& node, const std::string& label,
                         const std::string& path) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      require_unique_keys(node[i], label, child_path(path, std::to_string(i)));
    }
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, YAML::Mark> seen;
  for (const auto& entry : node) {
    const std::string key = scalar_text(entry.first);
    const std::string key_path = child_path(path, key);
    const auto [first, inserted] = seen.emplace(key, entry.first.Mark());
    if (!inserted) {
      const YamlSource source{label, {}};
      throw InputError(fmt::format(
          "{}: duplicate key '{}' (first given at {}); a key is given once",
          mark_where(source, entry.first.Mark()), key_path, mark_where(source, first->second)));
    }
    require_unique_keys(entry.second, label, key_path);
  }
}

void apply_override(YAML::Node& root, const std::string& assignment, YamlSource& source) {
  const auto eq = assignment.find('=');
  const std::string label = "--set " + assignment;
  if (eq == std::string::npos || eq == 0) {
    throw InputError(fmt::format("{}: an override is written key.path=value", label));
  }
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}: the value is not valid YAML ({})", label, e.msg));
  }
  require_unique_keys(value, label, key);
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) {
    if (part.empty()) throw InputError(fmt::format("{}: empty component in '{}'", label, key));
    parts.push_back(part);
  }
  YAML::Node node;
  node.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next;
    if (node.IsSequence()) {
      std::size_t index = 0;
      try {
        index = std::stoul(parts[i]);
      } catch (const std::exception&) {
        throw InputError(fmt::format("{}: '{}' is a list; index it with a number", label,
                                     fmt::join(parts.begin(), parts.begin() + i, ".")));
      }
      if (index >= node.size()) {
        throw InputError(
            fmt::format("{}: index {} is past the end of a list of {}", label, index, node.size()));
      }
      next.reset(node[index]);
    } else {
      if (!node.IsMap() && !node.IsNull()) {
        throw InputError(fmt::format("{}: '{}' is a value, not a map", label,
                                     fmt::join(parts.begin(), parts.begin() + i, ".")));
      }
      if (!node[parts[i]]) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(node[parts[i]]);
    }
    node.reset(next);
  }
  const std::string& last = parts.back();
  if (node.IsScalar()) {
    throw InputError(fmt::format("{}: '{}' is a value, not a map", label,
                                 fmt::join(parts.begin(), parts.end() - 1, ".")));
  }
  if (node.IsSequence()) {
    std::size_t index = 0;
    try {
      index = std::stoul(last);
    } catch (const std::exception&) {
      throw InputError(fmt::format("{}: '{}' is a list; index it with a number", label, last));
    }
    if (index >= node.size()) {
      throw InputError(fmt::format("{}: index {} is past the end of a list", label, index));
    }
    node[index] = value;
  } else {
    node[last] = value;
  }
  source.overrides[key] = label;
}

}  // namespace parallax
