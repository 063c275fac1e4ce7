// The typed parameter schema: every key sphs understands, with its type,
// default (or "required"), allowed range or values, unit and a one-line
// description. Parameters::load validates a YAML file against it, the
// documentation (docs/parameters.md) is generated from it.
//
// The built-in table lives in schema.cpp. Scene generators add the keys of
// their own `Scene:` section with register_scene(); the `Scene:` section of a
// file is validated against the common Scene keys plus the keys of the scene
// named by `Scene:name`. Registration is safe during static initialisation.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace sphs {

class Parameters;

enum class ParameterType { real, integer, boolean, string, real_list };
std::string_view type_name(ParameterType type);

// Index order matches ParameterType.
using ParameterValue = std::variant<double, long long, bool, std::string, std::vector<double>>;

struct ParameterSpec {
  std::string section;
  std::string key;
  ParameterType type = ParameterType::real;
  bool required = false;
  std::string not_required_with;  // a section whose presence lifts `required`
  ParameterValue default_value;
  // Closed/open range for real and integer values, and for each element of a list.
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  std::size_t min_items = 0;  // list length bounds
  std::size_t max_items = std::numeric_limits<std::size_t>::max();
  std::vector<std::string> allowed;  // strings only; empty = any string
  std::string unit;                  // "" = dimensionless / not applicable
  std::string description;

  // Chainable refinements, so that the table in schema.cpp reads as one row per key.
  ParameterSpec& at_least(double v) {
    min = v, min_open = false;
    return *this;
  }
  ParameterSpec& greater_than(double v) {
    min = v, min_open = true;
    return *this;
  }
  ParameterSpec& at_most(double v) {
    max = v, max_open = false;
    return *this;
  }
  ParameterSpec& less_than(double v) {
    max = v, max_open = true;
    return *this;
  }
  ParameterSpec& unless_section(std::string section) {
    not_required_with = std::move(section);
    return *this;
  }
  ParameterSpec& one_of(std::vector<std::string> values) {
    allowed = std::move(values);
    return *this;
  }
  ParameterSpec& items(std::size_t lo, std::size_t hi) {
    min_items = lo, max_items = hi;
    return *this;
  }

  bool has_range() const;
  std::string range_text() const;    // e.g. "(0, 1]", ">= 0", "cubic | quintic"; "" if none
  std::string default_text() const;  // "required" or the default as YAML
};

// A value from its YAML text, for schema rows declared as text elsewhere (the scenes'
// keys); throws std::logic_error if the text does not fit the type.
ParameterValue parse_default_text(ParameterType type, const std::string& text);

// Row constructors for the table.
ParameterSpec real_key(std::string section, std::string key, double default_value, std::string unit,
                       std::string description);
ParameterSpec int_key(std::string section, std::string key, long long default_value,
                      std::string description);
ParameterSpec bool_key(std::string section, std::string key, bool default_value,
                       std::string description);
ParameterSpec string_key(std::string section, std::string key, std::string default_value,
                         std::string description);
ParameterSpec reals_key(std::string section, std::string key, std::vector<double> default_value,
                        std::string unit, std::string description);
ParameterSpec required_key(std::string section, std::string key, ParameterType type,
                           std::string unit, std::string description);

struct SectionSpec {
  std::string name;
  std::string description;
  // Optional sections (Scene, InitialConditions) are used only when present in the
  // file; their required keys are required only then.
  bool optional = false;
};

// A cross-key check run after every key has been validated (e.g. time_end >
// time_begin). Throws InputError naming the file and the keys.
using ParameterCheck = std::function<void(const Parameters&)>;

class Schema {
 public:
  static Schema& instance();  // the built-in table plus everything registered so far

  const std::vector<SectionSpec>& sections() const { return sections_; }
  const SectionSpec* find_section(std::string_view name) const;
  // Keys of a section in table order; for "Scene", the common keys plus those of `scene`.
  std::vector<const ParameterSpec*> keys(std::string_view section,
                                         std::string_view scene = {}) const;
  const ParameterSpec* find(std::string_view section, std::string_view key,
                            std::string_view scene = {}) const;
  std::vector<std::string> scene_names() const;  // sorted
  bool has_scene(std::string_view scene) const;
  const std::vector<ParameterCheck>& checks() const { return checks_; }

  // Append-only registration (programming errors, e.g. duplicates, throw std::logic_error).
  void add_section(SectionSpec section);
  void add(ParameterSpec spec);
  void add_scene(std::string scene, std::vector<ParameterSpec> keys, std::string description = {});
  std::string scene_description(std::string_view scene) const;
  void add_scene_key(const std::string& scene, ParameterSpec key);  // creates the scene if new
  void add_check(ParameterCheck check) { checks_.push_back(std::move(check)); }

 private:
  Schema();
  struct SceneKeys {
    std::string scene;
    std::vector<ParameterSpec> keys;
    std::string description;
  };
  std::vector<SectionSpec> sections_;
  std::vector<ParameterSpec> keys_;
  std::vector<SceneKeys> scenes_;
  std::vector<ParameterCheck> checks_;
};

// Scene generators call this once (the section of each spec is forced to "Scene"); a scene
// without extra keys registers an empty list. Returns true so that it can initialise a
// namespace-scope constant: `const bool registered = sphs::register_scene("sedov", {...});`
bool register_scene(const std::string& scene, std::vector<ParameterSpec> keys,
                    const std::string& description = {});
bool register_scene_parameter(const std::string& scene, ParameterSpec key);
bool register_parameter_check(ParameterCheck check);

// Built-in content, in schema.cpp and checks.cpp.
std::vector<SectionSpec> builtin_sections();
std::vector<ParameterSpec> builtin_parameters();
std::vector<ParameterSpec> gravity_parameters();        // schema_gravity.cpp
std::vector<ParameterSpec> cosmology_parameters();      // schema_cosmology.cpp
std::vector<ParameterSpec> cooling_parameters();        // schema_cooling.cpp
std::vector<SectionSpec> potential_sections();          // schema_potentials.cpp
std::vector<ParameterSpec> potential_parameters();      // schema_potentials.cpp
std::vector<ParameterSpec> decomposition_parameters();  // schema_decomposition.cpp
std::vector<ParameterCheck> builtin_checks();

}  // namespace sphs
