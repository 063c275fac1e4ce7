#include "scene/map_parameters.hpp"

#include <cstdlib>

#include "core/error.hpp"

namespace sphs {
namespace {
std::string join(std::string_view section, std::string_view key) {
  std::string s(section);
  s += ':';
  s += key;
  return s;
}
}  // namespace

bool MapParameters::is_set(std::string_view section, std::string_view key) const {
  return values_.count(join(section, key)) != 0;
}

const std::string& MapParameters::text(std::string_view section, std::string_view key) const {
  const auto it = values_.find(join(section, key));
  if (it == values_.end()) throw InputError("missing parameter " + join(section, key));
  return it->second;
}

double MapParameters::get_double(std::string_view section, std::string_view key) const {
  const std::string& t = text(section, key);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end != '\0')
    throw InputError(join(section, key) + ": '" + t + "' is not a number");
  return v;
}

long long MapParameters::get_int(std::string_view section, std::string_view key) const {
  const std::string& t = text(section, key);
  char* end = nullptr;
  const long long v = std::strtoll(t.c_str(), &end, 10);
  if (t.empty() || *end != '\0')
    throw InputError(join(section, key) + ": '" + t + "' is not an integer");
  return v;
}

bool MapParameters::get_bool(std::string_view section, std::string_view key) const {
  const std::string& t = text(section, key);
  if (t == "true" || t == "1") return true;
  if (t == "false" || t == "0") return false;
  throw InputError(join(section, key) + ": '" + t + "' is not true or false");
}

std::string MapParameters::get_string(std::string_view section, std::string_view key) const {
  return text(section, key);
}

std::vector<double> MapParameters::get_doubles(std::string_view section,
                                               std::string_view key) const {
  const std::string& t = text(section, key);
  std::vector<double> out;
  const char* c = t.c_str();
  while (*c != '\0') {
    if (*c == '[' || *c == ']' || *c == ',' || *c == ' ') {
      ++c;
      continue;
    }
    char* end = nullptr;
    out.push_back(std::strtod(c, &end));
    if (end == c) throw InputError(join(section, key) + ": '" + t + "' is not a list of numbers");
    c = end;
  }
  return out;
}

}  // namespace sphs
