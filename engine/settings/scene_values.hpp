// The values a scene's generator reads, copied from the parameter file by
// read_run_settings: every key of the Scene section (the common ones and those the
// selected scene declares), EoS:gamma, which scenes use for the entropy of their
// states, and the InternalUnitSystem mass, length and velocity units, which give
// the self-gravity scenes Newton's G in internal units. Scenes are plug-in
// generators with their own schema rows, so they read their keys by name through
// SceneParameters; a copy keeps the settings a value that does not refer to the
// Parameters it came from.
#pragma once

#include <map>
#include <string>
#include <string_view>

#include "params/schema.hpp"
#include "scene/scene.hpp"

namespace sphs {

class SceneValues final : public SceneParameters {
 public:
  // `given`: explicitly in the file or an override (is_set), not a default.
  void set(std::string_view section, std::string_view key, ParameterValue value, bool given);

  bool is_set(std::string_view section, std::string_view key) const override;
  double get_double(std::string_view section, std::string_view key) const override;  // ints too
  long long get_int(std::string_view section, std::string_view key) const override;
  bool get_bool(std::string_view section, std::string_view key) const override;
  std::string get_string(std::string_view section, std::string_view key) const override;
  std::vector<double> get_doubles(std::string_view section, std::string_view key) const override;

 private:
  struct Value {
    ParameterValue value;
    bool given = false;
  };
  const ParameterValue& value(std::string_view section, std::string_view key) const;
  std::map<std::string, Value, std::less<>> values_;  // by "Section:key"
};

}  // namespace sphs
