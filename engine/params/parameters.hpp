// A validated parameter file (contracts.md "Parameters").
//
// load() reads the YAML file, applies the `-P Section:key=value` overrides and
// checks every key against the schema (schema.hpp): unknown sections and keys
// (with the closest valid name suggested), missing required keys, wrong types,
// out-of-range values, values outside the allowed set, YAML syntax errors (with
// the line), then the cross-key checks. Every failure is one InputError line that
// names the file and `Section:key`. After load(), every key of the schema has a
// value (its default when not given), so the getters never fail on user input.
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "params/schema.hpp"

namespace sphs {

// One key and where its value came from, kept by the typed settings so that an error
// found after the file was read (a folder that cannot be written, a time line that
// does not fit the initial conditions) names the file, line and key like every other
// parameter error.
struct ParameterRef {
  std::string origin;  // as Parameters::origin
  std::string section, key;
  // "<origin>: Section:key: <problem>" (the form of Parameters::message).
  std::string message(const std::string& problem) const;
};

class Parameters {
 public:
  // Reads and validates file + "-P Section:key=value" overrides against the schema.
  static Parameters load(const std::filesystem::path& file,
                         const std::vector<std::string>& overrides);
  // The same from text in memory; `file` is only used to name the source in messages.
  static Parameters parse(const std::string& yaml_text, const std::filesystem::path& file,
                          const std::vector<std::string>& overrides = {});

  double get_double(std::string_view section, std::string_view key) const;  // ints convert
  long long get_int(std::string_view section, std::string_view key) const;
  bool get_bool(std::string_view section, std::string_view key) const;
  std::string get_string(std::string_view section, std::string_view key) const;
  std::vector<double> get_doubles(std::string_view section, std::string_view key) const;
  const ParameterValue& get(std::string_view section, std::string_view key) const;

  bool has_section(std::string_view section) const;  // present in the file (or an override)
  bool is_set(std::string_view section, std::string_view key) const;  // given explicitly
  // Where a value came from, for error messages of other modules:
  // "params.yml:12", "params.yml (-P SPH:kernel=cubic)" or "params.yml" for defaults.
  std::string origin(std::string_view section, std::string_view key) const;
  // "<origin>: Section:key: <problem>", the one-line form every parameter error uses.
  std::string message(std::string_view section, std::string_view key,
                      const std::string& problem) const;
  ParameterRef ref(std::string_view section, std::string_view key) const;

  // The scene selected by Scene:name ("" when the ICs come from a file).
  const std::string& scene() const { return scene_; }
  // Sections in use: every non-optional section plus the optional ones present.
  std::vector<std::string> used_sections() const;
  // Every key of every used section with its value, as YAML (used_parameters.yml).
  std::string used_parameters_yaml() const;
  // The same as ("Section:key", value text) pairs, e.g. for a snapshot's Parameters group:
  // strings as they are, other values as YAML ("0.2", "true", "[1, 2]").
  std::vector<std::pair<std::string, std::string>> used_parameters() const;

  const std::filesystem::path& file() const { return file_; }

 private:
  struct Entry {
    ParameterValue value;
    bool given = false;  // explicitly in the file or an override
    bool has_value = false;
    std::string origin;
  };
  using Key = std::pair<std::string, std::string>;

  const Entry& entry(std::string_view section, std::string_view key) const;

  std::filesystem::path file_;
  std::string scene_;
  std::set<std::string, std::less<>> present_sections_;
  std::map<Key, Entry> values_;
};

}  // namespace sphs
