// A cooling function tabulated on nodes of the specific internal energy u, a power law
// in u between neighbouring nodes, and the exact solution of the isochoric cooling
// equation du/dt = -(n_H^2 / rho) Lambda(u) over it (Townsend 2009, ApJS 181, 391;
// docs/cooling.md "Exact integration"). cgs throughout.
//
// Townsend's temporal evolution function Y(u) = int_u^u_ref du' / Lambda(u') turns the
// cooling equation into Y(u(t + dt)) = Y(u(t)) + (n_H^2 / rho) dt (eq. 26 in u rather
// than T: the gas's mean molecular weight varies with its ionisation). Y is analytic on
// each power-law segment (eq. A1), so its inverse is too (eq. A2), and the step is exact
// for the tabulated Lambda whatever its length: steps of 0.01 or 100 cooling times are
// equally stable and land on the same curve. The density dependence of Lambda / n_H^2
// (three-body He(2^3S) terms, Compton cooling) is kept by evaluating the nodes for each
// particle's n_H and accumulating Y segment by segment from its u downwards: the cost
// is the number of segments crossed, one for a step shorter than a segment's cooling time.
#pragma once

#include <cstddef>
#include <vector>

namespace sphs::cooling {

class CoolingCurve {
 public:
  // One node: Lambda / n_H^2 = two_body + n_H three_body + compton / n_H at (u, T).
  struct Node {
    double u = 0.0;           // specific internal energy [erg / g], increasing with the index
    double T = 0.0;           // its temperature [K], increasing
    double two_body = 0.0;    // [erg cm^3 s^-1]
    double three_body = 0.0;  // [erg cm^6 s^-1]
    double compton = 0.0;     // [erg s^-1]
  };

  CoolingCurve() = default;
  // At least two nodes, u and T strictly increasing (std::invalid_argument otherwise).
  explicit CoolingCurve(std::vector<Node> nodes);

  // Lambda / n_H^2 at u for hydrogen density n_H [cm^-3]: the power law of the
  // segment around u, extended beyond the last node; 0 below the first.
  double lambda(double u, double n_H) const;
  // u after dt [s] of du/dt = -rate Lambda(u, n_H), rate = n_H^2 / rho [g^-1 cm^-3]: the
  // exact solution for the tabulated Lambda, never below max(u_floor, the first node's
  // u) and never above u (a gas already below the floor is left alone).
  double cool(double u, double n_H, double rate, double dt, double u_floor) const;
  // The temperature of u: a power law between the nodes (below the first node and
  // beyond the last, the nearest segment's).
  double temperature(double u) const;

  // Replace the Compton column (a new redshift): one value per node.
  void set_compton(const std::vector<double>& compton);
  std::size_t size() const { return u_.size(); }
  const std::vector<double>& temperatures() const { return T_; }

 private:
  // Lambda / n_H^2 at node k for n_H, at least `tiny` (where the gas does not cool,
  // so that every segment is a power law).
  double node_lambda(std::size_t k, double n_H) const;
  // The segment [k, k + 1] holding u (the first or last one outside the table).
  std::size_t segment(double u) const;
  // The exponent alpha of Lambda = L1 (u / u1)^alpha on segment k, from its nodes' L0, L1.
  double exponent(std::size_t k, double L0, double L1) const;

  std::vector<double> u_, log_u_, T_, log_T_, two_body_, three_body_, compton_;
};

}  // namespace sphs::cooling
