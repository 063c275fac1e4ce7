// Which hydro scheme a run uses, with all its runtime parameters (only the chosen
// scheme's are used; one member per scheme of physics/hydro/scheme_registry.hpp,
// named as the scheme). Light: the parameter structs only, not the schemes.
#pragma once

#include <string>

#include "eos/equation_of_state.hpp"
#include "hydro/scheme_registry.hpp"

namespace sphs {

struct SchemeChoice {
  int dimension = 3;
  std::string scheme = "sphs";  // a name of scheme_registry.hpp
  std::string kernel = "hoct4";
  EquationOfState eos{};
#define SPHS_SCHEME_PARAMETERS(name, S, P) P name{};
  SPHS_SCHEMES(SPHS_SCHEME_PARAMETERS)
#undef SPHS_SCHEME_PARAMETERS
};

// "classic, osph, sphs" for messages.
inline std::string scheme_list() {
  std::string out;
  for (const char* name : scheme_names) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

}  // namespace sphs
