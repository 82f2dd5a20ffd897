#include "io/config_node.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rockdem::io {

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? v <= lo : v < lo) return false;
  if (hi_open ? v >= hi : v > hi) return false;
  return true;
}

std::string Range::describe() const {
  std::ostringstream s;
  s << (lo_open ? "(" : "[");
  if (std::isinf(lo))
    s << "-inf";
  else
    s << lo;
  s << ", ";
  if (std::isinf(hi))
    s << "inf";
  else
    s << hi;
  s << (hi_open || std::isinf(hi) ? ")" : "]");
  return s.str();
}

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

ConfigNode ConfigNode::load_file(const std::string& file) {
  if (!std::filesystem::is_regular_file(file))
    throw InputError(file + ": no such file (or not a regular file)");
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (!in && !in.eof()) throw InputError(file + ": cannot read the file");
  return load_text(buffer.str(), file);
}

ConfigNode ConfigNode::load_text(const std::string& text, const std::string& file) {
  if (text.find('\0') != std::string::npos)
    throw InputError(file + ": binary data where a YAML text file was expected");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ": line " + std::to_string(e.mark.line + 1) + ": malformed YAML (" +
                     e.msg + ")");
  }
  if (!root || root.IsNull()) throw InputError(file + ": the file is empty");
  if (!root.IsMap()) throw InputError(file + ": the top level must be a mapping of keys");
  return ConfigNode(root, file, "");
}

void ConfigNode::set(const std::string& dotted_key, const std::string& value) {
  std::vector<std::string> parts;
  std::stringstream s(dotted_key);
  for (std::string part; std::getline(s, part, '.');) parts.push_back(part);
  if (parts.empty() || std::any_of(parts.begin(), parts.end(), [](auto& p) { return p.empty(); }))
    throw InputError("--set " + dotted_key + "=" + value + ": expected key.subkey=value");
  std::vector<YAML::Node> chain{node_};
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    YAML::Node next = chain.back()[parts[k]];
    if (!next.IsDefined() || next.IsNull()) {
      chain.back()[parts[k]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[k]];
    }
    if (!next.IsMap())
      throw InputError("--set " + dotted_key + ": '" + parts[k] + "' is not a section");
    chain.push_back(next);
  }
  try {
    chain.back()[parts.back()] = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw InputError("--set " + dotted_key + "=" + value + ": malformed value (" + e.msg + ")");
  }
  overrides_->insert(dotted(dotted_key));
}

bool ConfigNode::overridden(const std::string& key) const {
  return overrides_->count(dotted(key)) != 0;
}

std::string ConfigNode::dotted(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string ConfigNode::where(const std::string& key) const {
  std::string s = file_ + ": key '" + dotted(key) + "'";
  if (overrides_->count(dotted(key))) {
    s += " (from --set)";
  } else if (has(key)) {
    const auto mark = node_[key].Mark();
    if (mark.line >= 0) s += " (line " + std::to_string(mark.line + 1) + ")";
  }
  return s;
}

void ConfigNode::fail(const std::string& key, const std::string& message) const {
  throw InputError(where(key) + ": " + message);
}

bool ConfigNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

ConfigNode ConfigNode::section(const std::string& key) const {
  if (has(key) && !node_[key].IsMap()) fail(key, "must be a mapping of keys");
  ConfigNode child(has(key) ? node_[key] : YAML::Node(YAML::NodeType::Map), file_, dotted(key));
  child.overrides_ = overrides_;
  return child;
}

void ConfigNode::allow_keys(std::initializer_list<const char*> keys) const {
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) {
      const auto line = entry.first.Mark().line;
      throw InputError(file_ + (line >= 0 ? ": line " + std::to_string(line + 1) : "") +
                       ": a key under '" + (path_.empty() ? "the top level" : path_) +
                       "' is a list or mapping; keys must be plain names");
    }
    const std::string name = entry.first.as<std::string>();
    if (std::any_of(keys.begin(), keys.end(), [&](const char* k) { return name == k; })) continue;
    std::string best;
    int best_distance = 1 << 30;
    for (const char* k : keys)
      if (int d = edit_distance(name, k); d < best_distance) best_distance = d, best = k;
    std::string message = "unknown key";
    if (best_distance <= std::max<int>(2, name.size() / 2))
      message += "; did you mean '" + best + "'?";
    std::string valid;
    for (const char* k : keys) valid += std::string(valid.empty() ? "" : ", ") + k;
    throw InputError(where(name) + ": " + message + " (valid keys here: " + valid + ")");
  }
}

YAML::Node ConfigNode::scalar(const std::string& key) const {
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) fail(key, "must be a single value");
  return n;
}

double ConfigNode::quantity(const std::string& key, Dimension d, Range range,
                            std::optional<double> fallback) const {
  double value;
  if (!has(key)) {
    if (!fallback)
      fail(key, "is missing (a " + dimension_name(d) + " in " + range.describe() + ")");
    value = *fallback;
  } else {
    const std::string text = scalar(key).as<std::string>();
    std::string lowered = text;
    std::transform(lowered.begin(), lowered.end(), lowered.begin(), ::tolower);
    if (lowered.find("nan") != std::string::npos || lowered.find("inf") == 0 ||
        lowered.find(".inf") != std::string::npos)
      fail(key, "'" + text + "' is not a finite number");
    try {
      value = parse_quantity_as(text, d);
    } catch (const std::invalid_argument& e) {
      fail(key, e.what());
    }
  }
  if (!range.contains(value)) {
    std::ostringstream s;
    s << "value " << value << " is outside the allowed range " << range.describe() << " ("
      << dimension_name(d) << ", SI)";
    fail(key, s.str());
  }
  return value;
}

double ConfigNode::number(const std::string& key, Range range,
                          std::optional<double> fallback) const {
  return quantity(key, dim::kNone, range, fallback);
}

long ConfigNode::integer(const std::string& key, long lo, long hi,
                         std::optional<long> fallback) const {
  if (!has(key)) {
    if (!fallback)
      fail(key,
           "is missing (an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "])");
    return *fallback;
  }
  const std::string text = scalar(key).as<std::string>();
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0') fail(key, "'" + text + "' is not an integer");
  if (v < lo || v > hi)
    fail(key,
         "value " + text + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

std::vector<long> ConfigNode::integer_list(const std::string& key, long lo, long hi,
                                           std::vector<long> fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  if (n.IsScalar()) return {integer(key, lo, hi)};
  if (!n.IsSequence() || n.size() == 0) fail(key, "must be a list of integers");
  std::vector<long> values;
  for (std::size_t k = 0; k < n.size(); ++k) {
    if (!n[k].IsScalar()) fail(key, "entry " + std::to_string(k + 1) + " is not an integer");
    const std::string text = n[k].as<std::string>();
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || v < lo || v > hi)
      fail(key, "entry '" + text + "' is not an integer in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
    values.push_back(v);
  }
  return values;
}

std::vector<double> ConfigNode::number_list(const std::string& key, Range range) const {
  if (!has(key)) fail(key, "is missing (a list of numbers in " + range.describe() + ")");
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "must be a list of numbers");
  std::vector<double> values;
  for (std::size_t k = 0; k < n.size(); ++k) {
    const std::string text = n[k].IsScalar() ? n[k].as<std::string>() : "";
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v) || !range.contains(v))
      fail(key, "entry " + std::to_string(k + 1) + " ('" + text + "') is not a number in " +
                    range.describe());
    values.push_back(v);
  }
  return values;
}

std::string ConfigNode::text(const std::string& key, std::initializer_list<const char*> allowed,
                             std::optional<std::string> fallback) const {
  std::string v;
  if (!has(key)) {
    if (!fallback) fail(key, "is missing");
    v = *fallback;
  } else {
    v = scalar(key).as<std::string>();
  }
  if (allowed.size() == 0) return v;
  if (std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return v == a; })) return v;
  std::string list;
  for (const char* a : allowed) list += std::string(list.empty() ? "" : " | ") + a;
  fail(key, "'" + v + "' is not one of " + list);
}

std::string ConfigNode::path_text(const std::string& key) const {
  std::string v = text(key, {});
  std::filesystem::path p(v);
  if (p.is_relative()) p = std::filesystem::path(file_).parent_path() / p;
  return p.lexically_normal().string();
}

bool ConfigNode::flag(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const std::string v = scalar(key).as<std::string>();
  if (v == "true" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "no" || v == "off") return false;
  fail(key, "'" + v + "' is not true or false");
}

}  // namespace rockdem::io
