// Which hydro scheme a run uses, with all its runtime parameters (only the chosen
// scheme's are used). Light: the parameter structs only, not the schemes.
#pragma once

#include <string>

#include "eos/equation_of_state.hpp"
#include "hydro/classic/classic_parameters.hpp"
#include "hydro/osph/osph_parameters.hpp"
#include "hydro/sphs/sphs_parameters.hpp"

namespace sphs {

struct SchemeChoice {
  int dimension = 3;
  std::string scheme = "sphs";  // classic | osph | sphs
  std::string kernel = "hoct4";
  EquationOfState eos{};
  ClassicParameters classic{};
  OsphParameters osph{};
  SphsParameters sphs{};
};

}  // namespace sphs
