// The list of kernels sphs knows, for compile-time instantiation per kernel
// (for_each_kernel, dispatch_kernel) and a runtime descriptor table for the
// plan printout (`sphs check`) and parameter validation.
//
// The kernels themselves are listed once, in kernel_registry.hpp.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "kernels/kernel.hpp"

namespace sphs {

template <class... Ks>
struct KernelList {
  static constexpr std::size_t size = sizeof...(Ks);
};

namespace kernels_detail {
template <class First, class... Ks>
KernelList<Ks...> drop_first(KernelList<First, Ks...>);
}  // namespace kernels_detail

#define SPHS_KERNEL_TYPE(name, K) , K
using AllKernels =
    decltype(kernels_detail::drop_first(KernelList<void SPHS_KERNELS(SPHS_KERNEL_TYPE)>{}));
#undef SPHS_KERNEL_TYPE

// Calls f(std::type_identity<K>{}) for every kernel K of a list, in list order.
//   for_each_kernel([&](auto tag) { using K = typename decltype(tag)::type; ... });
template <class... Ks, class F>
constexpr void for_each_kernel_in(KernelList<Ks...>, F&& f) {
  (f(std::type_identity<Ks>{}), ...);
}
template <class F>
constexpr void for_each_kernel(F&& f) {
  for_each_kernel_in(AllKernels{}, std::forward<F>(f));
}

// Calls f(std::type_identity<K>{}) for the kernel named `name`; returns false
// (and calls nothing) for an unknown name, so the caller can throw InputError
// with the file and key. Use to instantiate one template per kernel name:
//   dispatch_kernel(name, [&](auto tag) { run<Dim, typename decltype(tag)::type>(...); });
template <class... Ks, class F>
bool dispatch_kernel_in(KernelList<Ks...>, std::string_view name, F&& f) {
  bool found = false;
  ((!found && Ks::name == name ? (f(std::type_identity<Ks>{}), found = true) : false), ...);
  return found;
}
template <class F>
bool dispatch_kernel(std::string_view name, F&& f) {
  return dispatch_kernel_in(AllKernels{}, name, std::forward<F>(f));
}

// Runtime description of one kernel, index [dim - 1] for per-dimension values.
struct KernelDescriptor {
  std::string_view name;
  std::array<double, 3> normalisation;           // C_nu (physics.md 2.1-2.3)
  std::array<double, 3> support_over_h;          // gamma_K = H/h
  std::array<double, 3> recommended_neighbours;  // N_H inside the support at recommended_eta
  double recommended_eta;                        // h (rho/m)^(1/nu), the same in every dimension
  std::array<double, 3> self_neighbours;         // V_nu C_nu f(0): SPH:neighbours must exceed it
  bool zero_gradient_at_origin;                  // f'(0) == 0 (false for HOCT4)

  double normalisation_in(int dim) const { return normalisation[dim - 1]; }
  double support_over_h_in(int dim) const { return support_over_h[dim - 1]; }
  double recommended_neighbours_in(int dim) const { return recommended_neighbours[dim - 1]; }
  double self_neighbours_in(int dim) const { return self_neighbours[dim - 1]; }
  // N_H = V_nu (gamma_K eta)^nu and its inverse (physics.md 2.4).
  double neighbours_from_eta(int dim, double eta) const {
    double x = support_over_h_in(dim) * eta, p = 1.0;
    for (int d = 0; d < dim; ++d) p *= x;
    return kernels::unit_ball_volume(dim) * p;
  }
  double eta_from_neighbours(int dim, double neighbours) const {
    return std::pow(neighbours / kernels::unit_ball_volume(dim), 1.0 / dim) /
           support_over_h_in(dim);
  }
};

template <class K>
constexpr KernelDescriptor make_kernel_descriptor() {
  return {K::name,
          {K::template normalisation<1>(), K::template normalisation<2>(),
           K::template normalisation<3>()},
          {K::template support_over_h<1>(), K::template support_over_h<2>(),
           K::template support_over_h<3>()},
          {K::template recommended_neighbours<1>(), K::template recommended_neighbours<2>(),
           K::template recommended_neighbours<3>()},
          K::recommended_eta(),
          {self_neighbours<1, K>(), self_neighbours<2, K>(), self_neighbours<3, K>()},
          K::template df_dq<3>(0.0) == 0.0};
}

template <class... Ks>
constexpr std::array<KernelDescriptor, sizeof...(Ks)> make_kernel_table(KernelList<Ks...>) {
  return {make_kernel_descriptor<Ks>()...};
}

// One row per kernel, in AllKernels order.
inline constexpr auto kernel_table = make_kernel_table(AllKernels{});

// nullptr for an unknown name.
inline const KernelDescriptor* find_kernel(std::string_view name) {
  for (const auto& k : kernel_table)
    if (k.name == name) return &k;
  return nullptr;
}

// "cubic, quintic, ..." for error messages.
inline std::string kernel_names() {
  std::string out;
  for (const auto& k : kernel_table) {
    if (!out.empty()) out += ", ";
    out += k.name;
  }
  return out;
}

}  // namespace sphs
