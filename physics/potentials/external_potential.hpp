// Static external potentials (docs/external-potentials.md): SWIFT's isothermal sphere,
// Hernquist and NFW haloes, as pure functions of the position relative to the centre.
// Each model gives the acceleration, the potential and the circular velocity at a radius;
// G is folded into the parameters (gm = G M), so the functions need no units.
//
//   isothermal: a = -v^2 x / (r^2 + eps^2),        phi = v^2 ln sqrt(r^2 + eps^2)
//   Hernquist:  a = -G M x / (s (s + a_l)^2),      phi = -G M / (s + a_l),  s^2 = r^2 + eps^2
//   NFW:        a = -G M(<r) x / r^3,              phi = -G M_200 ln(1 + r/r_s) / (f(c) r)
//               M(<r) = M_200 (ln(1 + r/r_s) - r/(r + r_s)) / f(c),
//               f(c) = ln(1 + c) - c/(1 + c)
//
// The isothermal sphere is the singular one, rho = v^2 / (4 pi G r^2), M(<r) = v^2 r / G.
// Hernquist: Hernquist 1990, ApJ 356, 359, sec. 2 (M(<r) = M r^2 / (r + a)^2 its eq. 3),
// with r -> s as SWIFT's src/potential/hernquist/potential.h. NFW: the density of Navarro,
// Frenk & White 1997, ApJ 490, 493, eq. 1, rho_0 / (x (1 + x)^2) with x = r / r_s,
// normalised by M(<c r_s) = M_200 (their eq. 2: 4 pi rho_0 r_s^3 = M_200 / f(c)); M(<r) and
// phi are its integrals (softening: docs/external-potentials.md "Decisions").
//
// The time-step criteria are SWIFT's (src/potential/*/potential.h): the isothermal sphere
// dt <= mult |a| / |da/dt| along the orbit; Hernquist and NFW dt <= mult × the circular
// period at the softened radius, never below mult × the period at the softening length
// (SWIFT's mintime).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace sphs::potentials {

enum class Model { none, isothermal, hernquist, nfw };

// NFW: m(x) = ln(1 + x) - x / (1 + x), so that M(<x r_s) = M_200 m(x) / m(c).
inline double nfw_mass_profile(double x) {
  return std::log1p(x) - x / (1.0 + x);
}

struct ExternalPotential {
  Model model = Model::none;
  std::array<double, 3> centre{0.0, 0.0, 0.0};
  double epsilon = 0.0;        // softening length
  double timestep_mult = 0.0;  // 0: no time-step criterion
  double vrot = 0.0;           // isothermal: the circular velocity
  double gm = 0.0;             // Hernquist: G M (total mass); NFW: G M_200
  double scale_length = 0.0;   // Hernquist: a; NFW: r_s = R_200 / c
  double concentration = 0.0;  // NFW: c

  // NFW: f(c) = m(c) = ln(1 + c) - c / (1 + c).
  double nfw_mass_term() const { return nfw_mass_profile(concentration); }
};

// G M(<r): the mass enclosed by the sphere of radius r (unsoftened), times G.
inline double enclosed_gm(const ExternalPotential& p, double r) {
  switch (p.model) {
    case Model::isothermal:
      return p.vrot * p.vrot * r;
    case Model::hernquist:
      return p.gm * r * r / ((r + p.scale_length) * (r + p.scale_length));
    case Model::nfw:
      return p.gm * nfw_mass_profile(r / p.scale_length) / p.nfw_mass_term();
    case Model::none:
      break;
  }
  return 0.0;
}

// The acceleration at dx = x - centre, and the potential there.
struct PotentialSample {
  std::array<double, 3> acceleration{0.0, 0.0, 0.0};
  double potential = 0.0;
};

inline PotentialSample evaluate(const ExternalPotential& p, const std::array<double, 3>& dx) {
  PotentialSample out;
  const double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
  double factor = 0.0;  // a = factor * dx
  switch (p.model) {
    case Model::isothermal: {
      const double s2 = r2 + p.epsilon * p.epsilon;
      factor = -p.vrot * p.vrot / s2;
      out.potential = 0.5 * p.vrot * p.vrot * std::log(s2);
      break;
    }
    case Model::hernquist: {
      const double s = std::sqrt(r2 + p.epsilon * p.epsilon);
      const double sa = s + p.scale_length;
      factor = -p.gm / (s * sa * sa);
      out.potential = -p.gm / sa;
      break;
    }
    case Model::nfw: {
      // Softened as SWIFT's potential energy: r -> sqrt(r^2 + eps^2) in both, so that
      // a = -grad phi holds exactly (SWIFT softens only the potential).
      const double s = std::sqrt(r2 + p.epsilon * p.epsilon);
      const double x = s / p.scale_length;
      const double f = p.nfw_mass_term();
      factor = -p.gm * nfw_mass_profile(x) / (f * s * s * s);
      out.potential = -p.gm * std::log1p(x) / (f * s);
      break;
    }
    case Model::none:
      return out;
  }
  for (int d = 0; d < 3; ++d) out.acceleration[d] = factor * dx[d];
  return out;
}

// The circular velocity at radius r (unsoftened): sqrt(G M(<r) / r).
inline double circular_velocity(const ExternalPotential& p, double r) {
  return r > 0.0 ? std::sqrt(enclosed_gm(p, r) / r) : 0.0;
}

// The longest step the potential allows a particle at dx with velocity v and
// acceleration a (SWIFT's criteria, header comment); infinity without a criterion.
inline double time_step(const ExternalPotential& p, const std::array<double, 3>& dx,
                        const std::array<double, 3>& v, const std::array<double, 3>& a) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (!(p.timestep_mult > 0.0)) return inf;
  const double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
  if (p.model == Model::isothermal) {
    const double inv = 1.0 / (r2 + p.epsilon * p.epsilon);
    const double rv = dx[0] * v[0] + dx[1] * v[1] + dx[2] * v[2];
    double dota2 = 0.0, a2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double dota = p.vrot * p.vrot * inv * (v[d] - 2.0 * rv * dx[d] * inv);
      dota2 += dota * dota;
      a2 += a[d] * a[d];
    }
    return dota2 > 0.0 ? p.timestep_mult * std::sqrt(a2 / dota2) : inf;
  }
  if (p.model != Model::hernquist && p.model != Model::nfw) return inf;
  // The circular period 2 pi s / v_c(s) at the softened radius s, floored at the period
  // at the softening length (SWIFT's mintime).
  const auto period = [&](double s) {
    const double gm = enclosed_gm(p, s);
    return gm > 0.0 ? 2.0 * std::numbers::pi * s * std::sqrt(s / gm) : 0.0;
  };
  const double s = std::sqrt(r2 + p.epsilon * p.epsilon);
  return p.timestep_mult * std::max(period(s), period(p.epsilon));
}

}  // namespace sphs::potentials
