#pragma once
// A YAML mapping that knows where it came from, so every error can name the file, the dotted
// key and the line, and every getter checks units and ranges.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "io/errors.hpp"
#include "io/units.hpp"

namespace rockdem::io {

/// An interval of allowed values; open ends exclude the bound.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() {
    return {0.0, std::numeric_limits<double>::infinity(), false, false};
  }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range open(double a, double b) { return {a, b, true, true}; }
  bool contains(double v) const;
  std::string describe() const;
};

class ConfigNode {
 public:
  ConfigNode(YAML::Node node, std::string file, std::string path);

  /// Loads a YAML file whose top level is a mapping; errors name the file and line.
  static ConfigNode load_file(const std::string& file);
  /// Parses YAML text as if read from `file` (the name is only used in messages).
  static ConfigNode load_text(const std::string& text, const std::string& file);
  /// Sets a dotted key to a YAML scalar (the command line's --set key=value).
  void set(const std::string& dotted_key, const std::string& value);

  bool has(const std::string& key) const;
  /// A nested mapping; an absent one reads as empty, so every key in it takes its default.
  ConfigNode section(const std::string& key) const;
  /// Rejects keys not in the list and suggests the closest valid one.
  void allow_keys(std::initializer_list<const char*> keys) const;

  /// A physical quantity in SI; a number or a string with a unit of the expected dimension.
  double quantity(const std::string& key, Dimension d, Range range,
                  std::optional<double> fallback = std::nullopt) const;
  /// A dimensionless number (a '%' suffix is accepted).
  double number(const std::string& key, Range range,
                std::optional<double> fallback = std::nullopt) const;
  long integer(const std::string& key, long lo, long hi,
               std::optional<long> fallback = std::nullopt) const;
  /// A list of integers, each in [lo, hi]; a single integer reads as a list of one.
  std::vector<long> integer_list(const std::string& key, long lo, long hi,
                                 std::vector<long> fallback) const;
  /// A list of finite numbers, each in `range`; `[]` reads as an empty list.
  std::vector<double> number_list(const std::string& key, Range range) const;
  std::string text(const std::string& key, std::initializer_list<const char*> allowed,
                   std::optional<std::string> fallback = std::nullopt) const;
  std::string path_text(const std::string& key) const;
  bool flag(const std::string& key, bool fallback) const;

  /// True when `key` was set on the command line (set()), not read from the file.
  bool overridden(const std::string& key) const;
  const std::string& file() const { return file_; }
  /// "FILE: key 'a.b' (line N)" for messages.
  std::string where(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  std::string dotted(const std::string& key) const;
  YAML::Node scalar(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
  /// Dotted keys set on the command line: messages say so instead of giving a line.
  std::shared_ptr<std::set<std::string>> overrides_ = std::make_shared<std::set<std::string>>();
};

/// Levenshtein distance, for "did you mean" suggestions.
int edit_distance(const std::string& a, const std::string& b);

}  // namespace rockdem::io
