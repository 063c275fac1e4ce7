// SceneParameters from a "Section:key" -> text map (tests, tools).
#pragma once

#include <map>
#include <string>

#include "scene/scene.hpp"

namespace sphs {

class MapParameters final : public SceneParameters {
 public:
  MapParameters() = default;
  explicit MapParameters(std::map<std::string, std::string> values) : values_(std::move(values)) {}
  void set(const std::string& section_key, const std::string& value) {
    values_[section_key] = value;
  }

  bool is_set(std::string_view section, std::string_view key) const override;
  double get_double(std::string_view section, std::string_view key) const override;
  long long get_int(std::string_view section, std::string_view key) const override;
  bool get_bool(std::string_view section, std::string_view key) const override;
  std::string get_string(std::string_view section, std::string_view key) const override;
  // "[a, b, c]" or "a, b, c".
  std::vector<double> get_doubles(std::string_view section, std::string_view key) const override;

 private:
  const std::string& text(std::string_view section, std::string_view key) const;
  std::map<std::string, std::string> values_;
};

}  // namespace sphs
