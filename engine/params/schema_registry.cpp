// Schema bookkeeping: the row constructors, range/default formatting and the
// registry that scenes and other modules append to.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "params/schema.hpp"
#include "params/value_parse.hpp"
#include "params/value_text.hpp"

namespace sphs {

std::string_view type_name(ParameterType type) {
  switch (type) {
    case ParameterType::real:
      return "real";
    case ParameterType::integer:
      return "integer";
    case ParameterType::boolean:
      return "bool";
    case ParameterType::string:
      return "string";
    case ParameterType::real_list:
      return "list of reals";
  }
  return "?";
}

bool ParameterSpec::has_range() const {
  return std::isfinite(min) || std::isfinite(max) || !allowed.empty() || min_items > 0 ||
         max_items != std::numeric_limits<std::size_t>::max();
}

std::string ParameterSpec::range_text() const {
  if (!allowed.empty()) {
    std::string out;
    for (const auto& a : allowed) out += (out.empty() ? "" : " | ") + a;
    return out;
  }
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  std::string out;
  if (lo && hi) {
    // std::string first: GCC 12 warns falsely (-Wrestrict) on "literal" + temporary.
    out = std::string(min_open ? "(" : "[");
    out += format_real(min) + ", " + format_real(max) + (max_open ? ")" : "]");
  } else if (lo) {
    out = std::string(min_open ? "> " : ">= ");
    out += format_real(min);
  } else if (hi) {
    out = std::string(max_open ? "< " : "<= ");
    out += format_real(max);
  }
  if (type == ParameterType::real_list &&
      (min_items > 0 || max_items != std::numeric_limits<std::size_t>::max())) {
    std::string n = max_items == std::numeric_limits<std::size_t>::max()
                        ? ">= " + std::to_string(min_items)
                        : std::to_string(min_items) + " to " + std::to_string(max_items);
    out = (out.empty() ? "" : "each " + out + ", ") + n + " values";
  }
  return out;
}

std::string ParameterSpec::default_text() const {
  return required ? "required" : format_value(default_value);
}

namespace {
ParameterSpec make(std::string section, std::string key, ParameterType type, ParameterValue value,
                   std::string unit, std::string description) {
  ParameterSpec s;
  s.section = std::move(section);
  s.key = std::move(key);
  s.type = type;
  s.default_value = std::move(value);
  s.unit = std::move(unit);
  s.description = std::move(description);
  return s;
}
}  // namespace

ParameterSpec real_key(std::string section, std::string key, double default_value, std::string unit,
                       std::string description) {
  return make(std::move(section), std::move(key), ParameterType::real, default_value,
              std::move(unit), std::move(description));
}
ParameterSpec int_key(std::string section, std::string key, long long default_value,
                      std::string description) {
  return make(std::move(section), std::move(key), ParameterType::integer, default_value, "",
              std::move(description));
}
ParameterSpec bool_key(std::string section, std::string key, bool default_value,
                       std::string description) {
  return make(std::move(section), std::move(key), ParameterType::boolean, default_value, "",
              std::move(description));
}
ParameterSpec string_key(std::string section, std::string key, std::string default_value,
                         std::string description) {
  return make(std::move(section), std::move(key), ParameterType::string, std::move(default_value),
              "", std::move(description));
}
ParameterSpec reals_key(std::string section, std::string key, std::vector<double> default_value,
                        std::string unit, std::string description) {
  return make(std::move(section), std::move(key), ParameterType::real_list,
              std::move(default_value), std::move(unit), std::move(description));
}
ParameterSpec required_key(std::string section, std::string key, ParameterType type,
                           std::string unit, std::string description) {
  ParameterSpec s = make(std::move(section), std::move(key), type, ParameterValue{},
                         std::move(unit), std::move(description));
  s.required = true;
  return s;
}

// ---------------------------------------------------------------------------

namespace {
// A row whose default has the wrong type or breaks its own range would make
// "use the defaults" an error: refuse it when it is registered.
void validate_row(const ParameterSpec& spec) {
  if (spec.required) return;
  const std::string name = spec.section + ":" + spec.key;
  if (spec.default_value.index() != static_cast<std::size_t>(spec.type))
    throw std::logic_error("parameter schema: default of " + name + " is not a " +
                           std::string(type_name(spec.type)));
  try {
    check_value(spec, spec.default_value);
  } catch (const std::invalid_argument& e) {
    throw std::logic_error("parameter schema: default of " + name + ": " + e.what());
  }
}
}  // namespace

Schema::Schema() {
  for (auto& s : builtin_sections()) add_section(std::move(s));
  for (auto& s : potential_sections()) add_section(std::move(s));
  for (auto& p : builtin_parameters()) add(std::move(p));
  for (auto& p : gravity_parameters()) add(std::move(p));
  for (auto& p : cosmology_parameters()) add(std::move(p));
  for (auto& p : cooling_parameters()) add(std::move(p));
  for (auto& p : potential_parameters()) add(std::move(p));
  for (auto& p : decomposition_parameters()) add(std::move(p));
  for (auto& c : builtin_checks()) add_check(std::move(c));
}

// A function-local static, so that scenes registering from static
// initialisers in other translation units always find a constructed schema.
Schema& Schema::instance() {
  static Schema schema;
  return schema;
}

const SectionSpec* Schema::find_section(std::string_view name) const {
  for (const auto& s : sections_)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<const ParameterSpec*> Schema::keys(std::string_view section,
                                               std::string_view scene) const {
  std::vector<const ParameterSpec*> out;
  for (const auto& k : keys_)
    if (k.section == section) out.push_back(&k);
  if (section == "Scene" && !scene.empty())
    for (const auto& s : scenes_)
      if (s.scene == scene)
        for (const auto& k : s.keys) out.push_back(&k);
  return out;
}

const ParameterSpec* Schema::find(std::string_view section, std::string_view key,
                                  std::string_view scene) const {
  for (const ParameterSpec* k : keys(section, scene))
    if (k->key == key) return k;
  return nullptr;
}

std::vector<std::string> Schema::scene_names() const {
  std::vector<std::string> out;
  for (const auto& s : scenes_) out.push_back(s.scene);
  std::sort(out.begin(), out.end());
  return out;
}

bool Schema::has_scene(std::string_view scene) const {
  return std::any_of(scenes_.begin(), scenes_.end(),
                     [&](const SceneKeys& s) { return s.scene == scene; });
}

void Schema::add_section(SectionSpec section) {
  if (find_section(section.name))
    throw std::logic_error("parameter schema: duplicate section " + section.name);
  sections_.push_back(std::move(section));
}

void Schema::add(ParameterSpec spec) {
  if (!find_section(spec.section))
    throw std::logic_error("parameter schema: unknown section " + spec.section);
  if (find(spec.section, spec.key))
    throw std::logic_error("parameter schema: duplicate key " + spec.section + ":" + spec.key);
  validate_row(spec);
  keys_.push_back(std::move(spec));
}

std::string Schema::scene_description(std::string_view scene) const {
  for (const auto& s : scenes_)
    if (s.scene == scene) return s.description;
  return {};
}

void Schema::add_scene(std::string scene, std::vector<ParameterSpec> keys,
                       std::string description) {
  if (has_scene(scene)) throw std::logic_error("parameter schema: duplicate scene " + scene);
  for (auto& k : keys) {
    k.section = "Scene";
    validate_row(k);
    if (find("Scene", k.key))
      throw std::logic_error("parameter schema: scene " + scene +
                             " redefines common key Scene:" + k.key);
  }
  scenes_.push_back({std::move(scene), std::move(keys), std::move(description)});
}

void Schema::add_scene_key(const std::string& scene, ParameterSpec key) {
  if (!has_scene(scene)) add_scene(scene, {});
  key.section = "Scene";
  if (find("Scene", key.key, scene))
    throw std::logic_error("parameter schema: duplicate key Scene:" + key.key + " of scene " +
                           scene);
  validate_row(key);
  for (auto& s : scenes_)
    if (s.scene == scene) s.keys.push_back(std::move(key));
}

bool register_scene(const std::string& scene, std::vector<ParameterSpec> keys,
                    const std::string& description) {
  Schema::instance().add_scene(scene, std::move(keys), description);
  return true;
}

bool register_scene_parameter(const std::string& scene, ParameterSpec key) {
  Schema::instance().add_scene_key(scene, std::move(key));
  return true;
}

bool register_parameter_check(ParameterCheck check) {
  Schema::instance().add_check(std::move(check));
  return true;
}

}  // namespace sphs
