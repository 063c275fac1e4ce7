// The Gaussian random field and the constrained peak
// (physics/cosmology/random_field.hpp, constrained_peak.hpp, fourier_grid.hpp).
#include <fftw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include "cosmology/constrained_peak.hpp"
#include "cosmology/fourier_grid.hpp"
#include "cosmology/power_spectrum.hpp"
#include "cosmology/random_field.hpp"

namespace sphs::cosmology {
namespace {

// The Santa Barbara spectrum in a 64 Mpc box (lengths in Mpc).
std::function<double(double)> santa_barbara_power() {
  PowerSpectrumParameters pp;
  pp.transfer = TransferModel::bbks;
  pp.sigma_8 = 0.9;
  return LinearPowerSpectrum(pp, 1.0, 0.1, 0.5).in_length_unit(1.0);
}

// Binned |delta_k|^2 V / P(k) of a 64^3 realisation: 1 within cosmic variance.
// Each independent complex mode has |z|^2 exponentially distributed (mean 1,
// variance 1), so a bin of N independent modes has mean 1 +- 1/sqrt(N).
TEST(CosmologyRandomField, MeasuredPowerMatchesTheInput) {
  const int n = 64;
  const double L = 64.0;
  const auto P = santa_barbara_power();
  const FourierField delta = gaussian_random_field(n, L, 20240601, P);
  // Through real space and back: what a particle code would see.
  const FourierField measured = to_fourier_space(to_real_space(delta), n, L);
  const int bins = n / 2 - 1;
  std::vector<double> sum(bins, 0.0), count(bins, 0.0);
  double worst_round_trip = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k <= n / 2; ++k) {
        if (delta.excluded(i, j, k)) continue;
        worst_round_trip = std::max(worst_round_trip, std::abs(measured(i, j, k) - delta(i, j, k)));
        const auto kv = delta.wavevector(i, j, k);
        const double kk = std::sqrt(kv[0] * kv[0] + kv[1] * kv[1] + kv[2] * kv[2]);
        const int b = static_cast<int>(kk / (2.0 * std::numbers::pi / L)) - 1;  // |m| in [b+1, b+2)
        if (b < 0 || b >= bins) continue;
        const double w = delta.hermitian_weight(k);  // the full grid's modes
        sum[b] += w * std::norm(measured(i, j, k)) * delta.volume() / P(kk);
        count[b] += w;
      }
    }
  }
  EXPECT_LT(worst_round_trip, 1e-14);
  double chi2 = 0.0, worst_sigma = 0.0;
  for (int b = 0; b < bins; ++b) {
    const double independent = count[b] / 2.0;  // k and -k are one mode
    const double mean = sum[b] / count[b];
    const double dev = (mean - 1.0) * std::sqrt(independent);
    chi2 += dev * dev;
    worst_sigma = std::max(worst_sigma, std::abs(dev));
    EXPECT_LT(std::abs(dev), 4.0) << "bin " << b << ": " << mean << " of " << independent;
  }
  std::printf("P(k) of a 64^3 field: chi^2 = %.1f for %d bins, worst bin %.2f sigma\n", chi2, bins,
              worst_sigma);
  EXPECT_LT(chi2, 2.0 * bins);
}

TEST(CosmologyRandomField, SameSeedSameBitsOtherSeedOtherField) {
  const auto P = santa_barbara_power();
  const auto a = to_real_space(gaussian_random_field(16, 64.0, 7, P));
  const auto b = to_real_space(gaussian_random_field(16, 64.0, 7, P));
  const auto c = to_real_space(gaussian_random_field(16, 64.0, 8, P));
  EXPECT_TRUE(a == b);
  double differ = 0.0, rms = 0.0;
  for (std::size_t q = 0; q < a.size(); ++q) {
    differ += (a[q] - c[q]) * (a[q] - c[q]);
    rms += a[q] * a[q];
  }
  EXPECT_GT(differ, 0.5 * rms);  // independent fields: <(a - c)^2> = 2 <a^2>
  // Each mode is a function of (seed, mode) only: the order of filling does not matter.
  const FourierField f = gaussian_random_field(16, 64.0, 7, P);
  const auto kv = f.wavevector(3, 14, 5);
  const double kk = std::sqrt(kv[0] * kv[0] + kv[1] * kv[1] + kv[2] * kv[2]);
  EXPECT_EQ(f(3, 14, 5), std::sqrt(P(kk) / f.volume()) * unit_gaussian_mode(7, 16, 3, 14, 5));
}

// A mode's amplitude depends on its wave numbers, not on the grid: every mode of a 16^3
// grid has the same unit Gaussian on the 32^3 grid of the same seed (the 32^3 box adds
// small scales to the 16^3 one instead of being another universe), and the field's
// large-scale part is therefore the same at both resolutions.
TEST(CosmologyRandomField, ModesAreTheSameOnEveryGrid) {
  const int small = 16, large = 32;
  int compared = 0;
  for (int mx = -small / 2 + 1; mx < small / 2; ++mx)
    for (int my = -small / 2 + 1; my < small / 2; ++my)
      for (int mz = 0; mz < small / 2; ++mz) {
        auto index = [](int m, int n) { return m >= 0 ? m : m + n; };
        const auto z16 = unit_gaussian_mode(3, small, index(mx, small), index(my, small), mz);
        const auto z32 = unit_gaussian_mode(3, large, index(mx, large), index(my, large), mz);
        EXPECT_EQ(z16, z32) << "mode " << mx << " " << my << " " << mz;
        ++compared;
      }
  EXPECT_EQ(compared, 15 * 15 * 8);
  // Another seed gives other modes.
  EXPECT_NE(unit_gaussian_mode(3, small, 1, 2, 3), unit_gaussian_mode(4, small, 1, 2, 3));
}

// The full grid, each mode from unit_gaussian_mode, through a complex 3D
// transform: the Hermitian pairing makes the field real up to rounding, and
// equal to the real transform of the stored half.
TEST(CosmologyRandomField, HermitianSymmetryMakesTheFieldReal) {
  const int n = 32;
  const double L = 64.0;
  const auto P = santa_barbara_power();
  const FourierField half = gaussian_random_field(n, L, 99, P);
  const std::size_t N = static_cast<std::size_t>(n) * n * n;
  auto* grid = static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * N));
  fftw_plan plan = fftw_plan_dft_3d(n, n, n, grid, grid, FFTW_BACKWARD, FFTW_ESTIMATE);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const auto kv = half.wavevector(i, j, 0);
        const double kz = 2.0 * std::numbers::pi / L * half.signed_mode(k);
        const double kk = std::sqrt(kv[0] * kv[0] + kv[1] * kv[1] + kz * kz);
        const auto z = std::sqrt(P(kk) / half.volume()) * unit_gaussian_mode(99, n, i, j, k);
        const std::size_t q = (static_cast<std::size_t>(i) * n + j) * n + k;
        grid[q][0] = z.real();
        grid[q][1] = z.imag();
      }
    }
  }
  fftw_execute(plan);
  const auto real = to_real_space(half);
  double max_real = 0.0, max_imag = 0.0, max_diff = 0.0;
  for (std::size_t q = 0; q < N; ++q) {
    max_real = std::max(max_real, std::abs(grid[q][0]));
    max_imag = std::max(max_imag, std::abs(grid[q][1]));
    max_diff = std::max(max_diff, std::abs(grid[q][0] - real[q]));
  }
  fftw_destroy_plan(plan);
  fftw_free(grid);
  std::printf("complex transform: max |Im| / max |Re| = %.2e, vs r2c half %.2e\n",
              max_imag / max_real, max_diff / max_real);
  EXPECT_LT(max_imag / max_real, 1e-14);
  EXPECT_LT(max_diff / max_real, 1e-14);
}

// Hoffman-Ribak: the field smoothed with a Gaussian of radius R at the centre
// equals the asked height, checked by a direct sum in real space,
// sum_j delta(x_j) G(x_j - x0) dV, G the normalised Gaussian (periodic nearest
// image): equal to the Fourier filter up to aliases of order exp(-(pi R / dx)^2 / 2).
TEST(CosmologyConstrainedPeak, SmoothedFieldAtTheCentreHasTheAskedHeight) {
  const int n = 64;
  const double L = 64.0, R = 4.0;  // R = 4 cells: aliases ~ exp(-79)
  const auto P = santa_barbara_power();
  FourierField delta = gaussian_random_field(n, L, 12345, P);
  const PeakConstraint peak{3.0, R, {L / 2, L / 2, L / 2}};
  const double sigma = std::sqrt(gaussian_smoothed_variance(delta, P, R));
  const double before = gaussian_smoothed_value(delta, R, peak.centre);
  EXPECT_NEAR(impose_peak(delta, P, peak), before / sigma, 1e-12);
  EXPECT_NEAR(gaussian_smoothed_value(delta, R, peak.centre) / sigma, 3.0, 1e-12);

  const auto field = to_real_space(delta);
  const double dx = L / n, norm = std::pow(2.0 * std::numbers::pi * R * R, -1.5) * dx * dx * dx;
  double direct = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        double r2 = 0.0;
        for (int c = 0; c < 3; ++c) {
          double d = (c == 0 ? i : c == 1 ? j : k) * dx - L / 2;
          d -= L * std::round(d / L);
          r2 += d * d;
        }
        direct += field[(static_cast<std::size_t>(i) * n + j) * n + k] * norm *
                  std::exp(-0.5 * r2 / (R * R));
      }
    }
  }
  std::printf("peak: before %.3f sigma, after (direct sum) %.12f sigma, sigma_R = %.4f\n",
              before / sigma, direct / sigma, sigma);
  EXPECT_NEAR(direct / sigma, 3.0, 1e-10);
}

}  // namespace
}  // namespace sphs::cosmology
