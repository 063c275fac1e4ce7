// THE list of hydro schemes: one #include of its parameters and one
// X(name, Scheme, Parameters) line per scheme, whose folder is physics/hydro/<name>/
// (<name>_scheme.hpp, <name>_parameters.hpp). SchemeChoice, the factory's names, the
// parameter schema's allowed values and the engine's instantiations
// (engine/modules/CMakeLists.txt reads the X lines below) come from here.
#pragma once

#include "hydro/classic/classic_parameters.hpp"
#include "hydro/osph/osph_parameters.hpp"
#include "hydro/sphs/sphs_parameters.hpp"

// clang-format off
#define SPHS_SCHEMES(X)                           \
  X(classic, ClassicScheme, ClassicParameters)    \
  X(osph, OsphScheme, OsphParameters)             \
  X(sphs, SphsScheme, SphsParameters)
// clang-format on

namespace sphs {

// The schemes' runtime names, in registry order.
inline constexpr const char* scheme_names[] = {
#define SPHS_SCHEME_NAME(name, S, P) #name,
    SPHS_SCHEMES(SPHS_SCHEME_NAME)
#undef SPHS_SCHEME_NAME
};

}  // namespace sphs
