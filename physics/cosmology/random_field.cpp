// The Gaussian random field (random_field.hpp; docs/cosmology.md "Gaussian random field").
#include "cosmology/random_field.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>

namespace sphs::cosmology {
namespace {

std::uint64_t splitmix64_finalise(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// (0, 1]: the top 53 bits, plus one.
double unit_interval(std::uint64_t h) {
  return (static_cast<double>(h >> 11) + 1.0) * 0x1.0p-53;
}

}  // namespace

std::uint64_t counter_hash(std::uint64_t seed, std::uint64_t counter) {
  const std::uint64_t golden = 0x9e3779b97f4a7c15ULL;
  return splitmix64_finalise(splitmix64_finalise(seed + golden) ^ (counter * golden + golden));
}

std::complex<double> unit_gaussian_mode(std::uint64_t seed, int n, int i, int j, int k) {
  const int h = n / 2;
  if ((i == 0 && j == 0 && k == 0) || i == h || j == h || k == h) return {0.0, 0.0};
  // The signed wave numbers m = i or i - n, packed with an offset: the key of a mode is
  // the same on every grid that holds it (docs/cosmology.md "Gaussian random field").
  constexpr std::int64_t offset = std::int64_t{1} << 20;
  auto key = [n](int a, int b, int c) {
    auto m = [n](int x) { return static_cast<std::int64_t>(x <= n / 2 ? x : x - n) + offset; };
    return static_cast<std::uint64_t>((m(a) << 42) | (m(b) << 21) | m(c));
  };
  const int pi = (n - i) % n, pj = (n - j) % n, pk = (n - k) % n;
  const std::uint64_t self = key(i, j, k), partner = key(pi, pj, pk);
  const std::uint64_t draw = self < partner ? self : partner;
  const double u1 = unit_interval(counter_hash(seed, 2 * draw));
  const double u2 = unit_interval(counter_hash(seed, 2 * draw + 1));
  const double amplitude = std::sqrt(-std::log(u1));
  const double phase = 2.0 * std::numbers::pi * u2;
  const std::complex<double> z(amplitude * std::cos(phase), amplitude * std::sin(phase));
  return self < partner ? z : std::conj(z);
}

FourierField gaussian_random_field(int n, double box_size, std::uint64_t seed,
                                   const std::function<double(double)>& power) {
  FourierField delta(n, box_size);
  const double inv_volume = 1.0 / delta.volume();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k <= n / 2; ++k) {
        if (delta.excluded(i, j, k)) continue;
        const auto kv = delta.wavevector(i, j, k);
        const double kk = std::sqrt(kv[0] * kv[0] + kv[1] * kv[1] + kv[2] * kv[2]);
        delta(i, j, k) = std::sqrt(power(kk) * inv_volume) * unit_gaussian_mode(seed, n, i, j, k);
      }
    }
  }
  return delta;
}

}  // namespace sphs::cosmology
