#include "settings/scene_values.hpp"

#include <stdexcept>

namespace sphs {
namespace {

std::string name_of(std::string_view section, std::string_view key) {
  std::string out(section);
  out += ':';
  out += key;
  return out;
}

// A scene asking for a key it did not declare, or with the wrong type, is a bug of the
// scene, as it is with Parameters' getters.
template <class T>
const T& typed(const ParameterValue& v, std::string_view section, std::string_view key,
               std::string_view wanted) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw std::logic_error("programming error: parameter " + name_of(section, key) +
                         " is not of type " + std::string(wanted));
}

}  // namespace

void SceneValues::set(std::string_view section, std::string_view key, ParameterValue value,
                      bool given) {
  values_[name_of(section, key)] = Value{std::move(value), given};
}

bool SceneValues::is_set(std::string_view section, std::string_view key) const {
  const auto it = values_.find(name_of(section, key));
  return it != values_.end() && it->second.given;
}

const ParameterValue& SceneValues::value(std::string_view section, std::string_view key) const {
  const auto it = values_.find(name_of(section, key));
  if (it == values_.end())
    throw std::logic_error("programming error: parameter " + name_of(section, key) +
                           " is not one a scene may read (its Scene keys and EoS:gamma)");
  return it->second.value;
}

double SceneValues::get_double(std::string_view section, std::string_view key) const {
  const ParameterValue& v = value(section, key);
  if (const auto* i = std::get_if<long long>(&v)) return static_cast<double>(*i);
  return typed<double>(v, section, key, "real");
}

long long SceneValues::get_int(std::string_view section, std::string_view key) const {
  return typed<long long>(value(section, key), section, key, "integer");
}

bool SceneValues::get_bool(std::string_view section, std::string_view key) const {
  return typed<bool>(value(section, key), section, key, "bool");
}

std::string SceneValues::get_string(std::string_view section, std::string_view key) const {
  return typed<std::string>(value(section, key), section, key, "string");
}

std::vector<double> SceneValues::get_doubles(std::string_view section, std::string_view key) const {
  return typed<std::vector<double>>(value(section, key), section, key, "real list");
}

}  // namespace sphs
