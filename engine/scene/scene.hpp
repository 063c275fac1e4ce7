// Built-in initial-condition generators ("scenes"), selected by Scene:name.
//
// A scene lives in examples/<name>/scene.cpp and ends with one
//   SPHS_REGISTER_SCENE(name, "one-line description", generate_function, keys);
// line; its folder name is listed once in engine/scene/scene_list.cmake. The
// build turns that list into explicit calls (no static-initialisation order
// or linker dead-stripping issues with static libraries).
#pragma once

#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/initial_conditions.hpp"

namespace sphs {

// ---- the keys a scene declares (for the parameter schema) ------------------
enum class SceneKeyType { real, integer, boolean, string };

struct SceneKey {
  const char* name;
  SceneKeyType type;
  const char* default_value;                              // as YAML text; nullptr = required
  double min = -std::numeric_limits<double>::infinity();  // real/integer range
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // true: value > min instead of >= min
  bool max_open = false;
  const char* unit = "";
  const char* description = "";
};

// ---- what a generator reads ---------------------------------------------------
// A minimal view of the validated parameters, so that scenes do not depend on
// the parameter module; ParametersView adapts sphs::Parameters (or any type with
// the same getters), MapParameters serves tests. Getters throw InputError for a
// missing key; for Scene keys, generate_scene() applies the scene's declared
// defaults first.
class SceneParameters {
 public:
  virtual ~SceneParameters() = default;
  virtual bool is_set(std::string_view section, std::string_view key) const = 0;
  virtual double get_double(std::string_view section, std::string_view key) const = 0;
  virtual long long get_int(std::string_view section, std::string_view key) const = 0;
  virtual bool get_bool(std::string_view section, std::string_view key) const = 0;
  virtual std::string get_string(std::string_view section, std::string_view key) const = 0;
  virtual std::vector<double> get_doubles(std::string_view section, std::string_view key) const = 0;
};

template <class P>
class ParametersView final : public SceneParameters {
 public:
  explicit ParametersView(const P& p) : p_(p) {}
  bool is_set(std::string_view s, std::string_view k) const override { return p_.is_set(s, k); }
  double get_double(std::string_view s, std::string_view k) const override {
    return p_.get_double(s, k);
  }
  long long get_int(std::string_view s, std::string_view k) const override {
    return p_.get_int(s, k);
  }
  bool get_bool(std::string_view s, std::string_view k) const override { return p_.get_bool(s, k); }
  std::string get_string(std::string_view s, std::string_view k) const override {
    return p_.get_string(s, k);
  }
  std::vector<double> get_doubles(std::string_view s, std::string_view k) const override {
    return p_.get_doubles(s, k);
  }

 private:
  const P& p_;
};

using SceneGenerator = InitialConditions (*)(const SceneParameters&);

struct SceneEntry {
  std::string_view name;
  std::string_view description;
  SceneGenerator generate;
  std::span<const SceneKey> keys;  // scene-specific keys (not the common Scene:name,
                                   // dimension, particles_per_side)
};

// Every built-in scene, in scene_list.cmake order.
const std::vector<SceneEntry>& scenes();
const SceneEntry* find_scene(std::string_view name);
// Scene keys common to every scene (name, dimension, particles_per_side), with defaults.
std::span<const SceneKey> common_scene_keys();

// Runs the generator of `name` (InputError listing the known scenes if unknown)
// with Scene-key defaults applied, and sets ic.source = "scene <name>".
InitialConditions generate_scene(std::string_view name, const SceneParameters& params);

}  // namespace sphs

// Defines the entry function the generated scene list calls.
#define SPHS_REGISTER_SCENE(scene_name, description, generator, keys) \
  namespace sphs::builtin_scenes {                                    \
  SceneEntry entry_##scene_name() {                                   \
    return {#scene_name, description, generator, keys};               \
  }                                                                   \
  }
