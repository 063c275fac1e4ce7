#include <string>

#include "core/error.hpp"
#include "scene/map_parameters.hpp"
#include "scene/scene.hpp"

namespace sphs {

// Generated from scene_list.cmake (scene_list.cpp in the build folder).
std::vector<SceneEntry> builtin_scene_entries();

namespace {

const SceneKey common_keys[] = {
    {"name", SceneKeyType::string, nullptr, -1e300, 1e300, false, false, "",
     "built-in initial-condition generator"},
    {"dimension", SceneKeyType::integer, "3", 1, 3, false, false, "",
     "number of spatial dimensions"},
    {"particles_per_side", SceneKeyType::integer, "32", 1, 1e300, false, false, "",
     "lattice particles along each box side"},
};

// Scene keys not given explicitly take the scene's declared default, so a
// generator sees the same values whatever parameter source the caller has.
class WithDefaults final : public SceneParameters {
 public:
  WithDefaults(const SceneParameters& inner, const SceneEntry& entry) : inner_(inner) {
    for (std::span<const SceneKey> list : {common_scene_keys(), entry.keys})
      for (const SceneKey& k : list)
        if (k.default_value != nullptr)
          defaults_.set(std::string("Scene:") + k.name, k.default_value);
  }
  bool is_set(std::string_view s, std::string_view k) const override { return inner_.is_set(s, k); }
  double get_double(std::string_view s, std::string_view k) const override {
    return pick(s, k).get_double(s, k);
  }
  long long get_int(std::string_view s, std::string_view k) const override {
    return pick(s, k).get_int(s, k);
  }
  bool get_bool(std::string_view s, std::string_view k) const override {
    return pick(s, k).get_bool(s, k);
  }
  std::string get_string(std::string_view s, std::string_view k) const override {
    return pick(s, k).get_string(s, k);
  }
  std::vector<double> get_doubles(std::string_view s, std::string_view k) const override {
    return pick(s, k).get_doubles(s, k);
  }

 private:
  const SceneParameters& pick(std::string_view s, std::string_view k) const {
    if (s == "Scene" && !inner_.is_set(s, k) && defaults_.is_set(s, k)) return defaults_;
    return inner_;
  }
  const SceneParameters& inner_;
  MapParameters defaults_;
};

}  // namespace

std::span<const SceneKey> common_scene_keys() {
  return common_keys;
}

const std::vector<SceneEntry>& scenes() {
  static const std::vector<SceneEntry> list = builtin_scene_entries();
  return list;
}

const SceneEntry* find_scene(std::string_view name) {
  for (const SceneEntry& e : scenes())
    if (e.name == name) return &e;
  return nullptr;
}

InitialConditions generate_scene(std::string_view name, const SceneParameters& params) {
  const SceneEntry* entry = find_scene(name);
  if (entry == nullptr) {
    std::string known;
    for (const SceneEntry& e : scenes()) known += (known.empty() ? "" : ", ") + std::string(e.name);
    throw InputError("Scene:name: unknown scene '" + std::string(name) + "' (known: " + known +
                     ")");
  }
  InitialConditions ic = entry->generate(WithDefaults(params, *entry));
  ic.source = "scene " + std::string(name);
  return ic;
}

}  // namespace sphs
