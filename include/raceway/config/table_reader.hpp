// Reading one TOML table of a case file with units, defaults and strict key checking.
//
// Config-internal: this header exposes toml++ types and is included only by src/config/ and
// tests/config/ (toml++ is a heavy header; the public config headers do not need it).
//
// Every value read is converted to SI here (DESIGN.md §3) and every failure becomes an InputError
// naming the file, the line, the dotted key, the value and what is valid. Keys that are never
// read are unknown keys; finish() reports the first with a "did you mean" suggestion, so a typo
// never silently falls back to a default.
#pragma once

#include <toml++/toml.h>

#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "raceway/config/closest_match.hpp"
#include "raceway/core/error.hpp"
#include "raceway/core/units.hpp"

namespace raceway::config {

/// Parse a TOML file. Syntax errors become InputError with the file and line; a missing file
/// says so.
toml::table parse_toml_file(const std::string& path);

/// Parse TOML text held in memory; `origin` names it in messages.
toml::table parse_toml_text(std::string_view text, const std::string& origin);

class TableReader {
 public:
  /// `path` is the dotted key of this table in its file ("bearing", "bearing.material"; "" = root).
  TableReader(const toml::table& table, std::string file, std::string path);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  /// Dotted path of a key of this table ("bearing.elements").
  std::string key_path(std::string_view key) const;
  /// File and line of a key (the table's own line if the key is absent).
  SourceLocation location(std::string_view key) const;
  /// The value of a key as it appears in the file ("\"7.94 mm\"", "9"), "" if absent.
  std::string value_text(std::string_view key) const;

  bool has(std::string_view key) const;

  /// A quantity in SI: a bare number (taken as SI) or a string "<number> <unit>".
  double quantity(std::string_view key, units::Dimension dimension);
  std::optional<double> optional_quantity(std::string_view key, units::Dimension dimension);
  double quantity_or(std::string_view key, units::Dimension dimension, double default_si);

  /// An integer (a float with a fractional part is an error).
  long long integer(std::string_view key);
  std::optional<long long> optional_integer(std::string_view key);

  std::string string(std::string_view key);
  std::optional<std::string> optional_string(std::string_view key);
  /// A string that must be one of `choices`.
  std::string choice(std::string_view key, std::initializer_list<std::string_view> choices);
  std::optional<std::string> optional_choice(std::string_view key,
                                             std::initializer_list<std::string_view> choices);

  bool boolean_or(std::string_view key, bool default_value);

  /// A sub-table; nullopt when absent, error when the key holds something else.
  std::optional<TableReader> table(std::string_view key);

  /// An array of tables ([[body]]): one reader per entry, paths "body[0]", "body[1]", ...;
  /// empty when absent, error when the key holds something else.
  std::vector<TableReader> table_list(std::string_view key);

  /// An array of quantities (numbers in SI or strings with units); nullopt when absent.
  std::optional<std::vector<double>> optional_quantity_list(std::string_view key,
                                                            units::Dimension dimension);
  /// An array of integers; nullopt when absent.
  std::optional<std::vector<long long>> optional_integer_list(std::string_view key);
  /// An array of strings; nullopt when absent.
  std::optional<std::vector<std::string>> optional_string_list(std::string_view key);

  /// Mark a key as known without reading it here (read elsewhere, or reserved).
  void accept(std::string_view key);

  /// Throw InputError for `key` with the problem and what is valid; the value is taken from the
  /// file.
  [[noreturn]] void fail(std::string_view key, const std::string& problem,
                         const std::string& valid = {}) const;

  /// Throws InputError for the first key that was never read, suggesting the nearest known one.
  /// `also_valid` lists keys that are valid in this table but were not read in this use.
  void finish(std::initializer_list<std::string_view> also_valid = {}) const;

 private:
  const toml::node* node(std::string_view key) const;

  const toml::table* table_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

}  // namespace raceway::config
