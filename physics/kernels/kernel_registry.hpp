// THE list of kernels: one #include and one X(name, Class) line per kernel. The
// type list (kernel_list.hpp), the runtime table, the parameter schema's allowed
// values and the engine's instantiations (engine/modules/CMakeLists.txt reads the
// X lines below) all come from here.
#pragma once

#include "kernels/cubic.hpp"
#include "kernels/hoct4.hpp"
#include "kernels/quintic.hpp"
#include "kernels/wendland.hpp"

// clang-format off
#define SPHS_KERNELS(X)          \
  X(cubic, CubicKernel)          \
  X(quintic, QuinticKernel)      \
  X(wendland_c2, WendlandC2Kernel) \
  X(wendland_c4, WendlandC4Kernel) \
  X(wendland_c6, WendlandC6Kernel) \
  X(hoct4, Hoct4Kernel)
// clang-format on
