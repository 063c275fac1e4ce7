#include "cooling/cooling_curve.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sphs::cooling {
namespace {

// The smallest Lambda / n_H^2 a node takes [erg cm^3 s^-1]: below ~8000 K collisional
// equilibrium holds almost no electrons and Lambda underflows; at 1e-100 a gas of
// n_H = 1e-10 cm^-3 at 1e9 K would need 1e64 years to radiate its energy.
constexpr double tiny = 1e-100;

// g(a, d) = int_{e^d}^{1} x^(a - 1) dx = -expm1(a d) / a, d <= 0 (-d for a = 0): the
// integral of a power law over a segment in the log of its variable, without the
// cancellation of x^a / a - 1 / a near a = 0.
double segment_integral(double a, double d) {
  if (std::abs(a) < 1e-12) return -d;
  return -std::expm1(a * d) / a;
}

}  // namespace

CoolingCurve::CoolingCurve(std::vector<Node> nodes) {
  if (nodes.size() < 2) throw std::invalid_argument("a cooling curve needs two nodes");
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Node& n = nodes[k];
    if (!(n.u > 0.0) || !(n.T > 0.0) || (k > 0 && !(n.u > u_.back() && n.T > T_.back())))
      throw std::invalid_argument("cooling curve: u and T must increase from node to node");
    u_.push_back(n.u);
    log_u_.push_back(std::log(n.u));
    T_.push_back(n.T);
    log_T_.push_back(std::log(n.T));
    two_body_.push_back(n.two_body);
    three_body_.push_back(n.three_body);
    compton_.push_back(n.compton);
  }
}

void CoolingCurve::set_compton(const std::vector<double>& compton) {
  if (compton.size() != compton_.size())
    throw std::invalid_argument("cooling curve: one Compton value per node");
  compton_ = compton;
}

double CoolingCurve::node_lambda(std::size_t k, double n_H) const {
  double L = two_body_[k];
  if (three_body_[k] != 0.0) L += n_H * three_body_[k];
  if (compton_[k] != 0.0) L += compton_[k] / n_H;
  return L > tiny ? L : tiny;
}

std::size_t CoolingCurve::segment(double u) const {
  const auto it = std::upper_bound(u_.begin(), u_.end(), u);
  const std::size_t k = it == u_.begin() ? 0 : static_cast<std::size_t>(it - u_.begin()) - 1;
  return std::min(k, u_.size() - 2);
}

double CoolingCurve::exponent(std::size_t k, double L0, double L1) const {
  return std::log(L1 / L0) / (log_u_[k + 1] - log_u_[k]);
}

double CoolingCurve::lambda(double u, double n_H) const {
  if (!(u >= u_.front())) return 0.0;
  const std::size_t k = segment(u);
  const double L1 = node_lambda(k + 1, n_H);
  return L1 * std::exp(exponent(k, node_lambda(k, n_H), L1) * (std::log(u) - log_u_[k + 1]));
}

// Townsend (2009) eqs. A1-A2 on segment k, Lambda = L1 (u / u1)^alpha with (u1, L1) its
// upper node. In x = ln(u / u1) the time from u down to u_lo is
//   Y(u_lo) - Y(u) = (u1 / L1) int_{x_lo}^{x} e^((1 - alpha) x') dx'
//                  = (u1 / L1) e^(a x) g(a, x_lo - x),     a = 1 - alpha,
// and the end of a shorter step s = rate dt solves the same equation for x_lo:
//   x_end = x + log1p(-a S e^(-a x)) / a,                  S = s L1 / u1.
// Walking down, segment k - 1 starts at node k: its upper node's Lambda and ln u are
// those of segment k's lower node, so each segment crossed evaluates one node.
double CoolingCurve::cool(double u, double n_H, double rate, double dt, double u_floor) const {
  const double floor = std::max(u_floor, u_.front());
  if (!(dt > 0.0) || !(rate > 0.0) || !(n_H > 0.0) || !(u > floor)) return u;
  const double log_floor = std::log(floor);
  double s = rate * dt;  // what is left of the step, in units of Y
  std::size_t k = segment(u);
  double log_u = std::log(u), L1 = node_lambda(k + 1, n_H);
  for (;;) {
    const double L0 = node_lambda(k, n_H);
    const double a = 1.0 - exponent(k, L0, L1);
    const double x = log_u - log_u_[k + 1];
    const bool at_floor = !(u_[k] > floor);  // the walk ends in this segment
    const double lower = at_floor ? floor : u_[k];
    const double x_lo = (at_floor ? log_floor : log_u_[k]) - log_u_[k + 1];
    const double scale = u_[k + 1] / L1;
    const double crossing = scale * std::exp(a * x) * segment_integral(a, x_lo - x);
    if (crossing > s) {
      const double S = s / scale;
      const double x_end =
          std::abs(a) < 1e-12 ? x - S : x + std::log1p(-a * S * std::exp(-a * x)) / a;
      return std::clamp(u_[k + 1] * std::exp(x_end), lower, u);
    }
    if (at_floor || k == 0) return floor;
    s -= crossing;
    u = lower;
    log_u = log_u_[k];
    L1 = L0;
    --k;
  }
}

double CoolingCurve::temperature(double u) const {
  const std::size_t k = segment(u);
  const double slope = (log_T_[k + 1] - log_T_[k]) / (log_u_[k + 1] - log_u_[k]);
  return std::exp(log_T_[k + 1] + slope * (std::log(u) - log_u_[k + 1]));
}

}  // namespace sphs::cooling
