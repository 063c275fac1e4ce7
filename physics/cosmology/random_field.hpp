// A Gaussian random density field with a given power spectrum on a periodic
// grid (docs/cosmology.md "Gaussian random field"). Each mode's random
// numbers come from a counter-based generator keyed by (seed, mode index):
// the field depends on the seed and the grid only, not on the order or the
// threads in which modes are filled.
#pragma once

#include <complex>
#include <cstdint>
#include <functional>

#include "cosmology/fourier_grid.hpp"

namespace sphs::cosmology {

// A 64-bit hash of (seed, counter): splitmix64's finaliser (Steele, Lea &
// Flood 2014) applied to the seed and to the counter in turn.
std::uint64_t counter_hash(std::uint64_t seed, std::uint64_t counter);

// The complex unit Gaussian z of mode (i, j, k) of the full n^3 grid
// (i, j, k in [0, n)), <|z|^2> = 1: amplitude sqrt(-ln u1), phase 2 pi u2
// (Box-Muller), u1, u2 from counter_hash of the mode's signed wave numbers
// (the same on every grid holding the mode). Of each pair (k, -k) only the one
// with the lower key draws; the other is its complex conjugate, so the field is real. Excluded
// modes (FourierField::excluded: k = 0, Nyquist) are 0.
std::complex<double> unit_gaussian_mode(std::uint64_t seed, int n, int i, int j, int k);

// delta_k = sqrt(P(|k|) / L^3) z_k on every stored mode: <|delta_k|^2> = P / V,
// the discrete form of <delta_k delta_k'*> = (2 pi)^3 delta_D P. P takes k in
// the inverse length unit of box_size and returns (length unit)^3.
FourierField gaussian_random_field(int n, double box_size, std::uint64_t seed,
                                   const std::function<double(double)>& power);

}  // namespace sphs::cosmology
