// Self-gravity benchmark (docs/gravity.md; figures in the closing notes):
//   p2p    ns per softened pair of the near-field loop (gravity/p2p.hpp) on 32 x 32 leaf
//          pairs, open and periodic-truncated; against it, a symmetric evaluation of the
//          same pairs (each pair once, both sinks updated), which the engine does not use;
//   engine core-us per particle update of a full force computation (all particles active)
//          of a clustered dark-matter sphere, p = 4, adaptive MAC, on 1 and 2 threads.
// Lines are machine-readable: p2p,VARIANT,ns_per_pair / engine,N,THREADS,wall_s,cpu_s,
// core_us_per_update.
//   bench_gravity [--particles 100000] [--order 4] [--epsilon-fmm 1e-3]
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "gravity/p2p.hpp"
#include "runner/factory.hpp"
#include "runner/simulation.hpp"

namespace {

using namespace sphs;

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Leaf {
  std::vector<double> x, y, z, m, eps, ax, ay, az, pot;
};

Leaf random_leaf(std::mt19937_64& rng, double offset) {
  std::uniform_real_distribution<double> u(0.0, 0.1);
  Leaf l;
  for (int i = 0; i < 32; ++i) {
    l.x.push_back(offset + u(rng));
    l.y.push_back(u(rng));
    l.z.push_back(u(rng));
    l.m.push_back(1.0 / 64);
    l.eps.push_back(0.003);
  }
  l.ax = l.ay = l.az = l.pot = std::vector<double>(32, 0.0);
  return l;
}

template <bool Periodic, bool Truncated>
double gather_ns(Leaf& a, Leaf& b, int repeats) {
  const auto t0 = std::chrono::steady_clock::now();
  double sink = 0.0;
  for (int r = 0; r < repeats; ++r) {
    for (Leaf* s : {&a, &b}) {
      Leaf& src = s == &a ? b : a;
      for (std::size_t i = 0; i < 32; ++i) {
        const gravity::SinkSums f = gravity::p2p_gather<Periodic, Truncated>(
            s->x[i], s->y[i], s->z[i], s->eps[i], 99, src.x.data(), src.y.data(), src.z.data(),
            src.m.data(), src.eps.data(), 0, 32, 1.0, 0.05, 4.5 * 0.05);
        s->ax[i] += f.ax;
        sink += f.potential;
      }
    }
  }
  const double t = seconds_since(t0);
  if (sink == 42.0) std::puts("");
  return 1e9 * t / (double(repeats) * 2.0 * 32.0 * 32.0);  // each pair evaluated twice
}

// Each pair once: the force on i and its reaction on j.
double symmetric_ns(Leaf& a, Leaf& b, int repeats) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t i = 0; i < 32; ++i) {
      double ax = 0, ay = 0, az = 0, pot = 0;
      for (std::size_t j = 0; j < 32; ++j) {
        const double dx = a.x[i] - b.x[j], dy = a.y[i] - b.y[j], dz = a.z[i] - b.z[j];
        const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
        const gravity::PairKernel k =
            gravity::softened_kernel(r, 3.0 * std::max(a.eps[i], b.eps[j]));
        ax -= b.m[j] * k.force * dx;
        ay -= b.m[j] * k.force * dy;
        az -= b.m[j] * k.force * dz;
        pot -= b.m[j] * k.potential;
        b.ax[j] += a.m[i] * k.force * dx;
        b.ay[j] += a.m[i] * k.force * dy;
        b.az[j] += a.m[i] * k.force * dz;
        b.pot[j] -= a.m[i] * k.potential;
      }
      a.ax[i] += ax;
      a.ay[i] += ay;
      a.az[i] += az;
      a.pot[i] += pot;
    }
  }
  return 1e9 * seconds_since(t0) / (double(repeats) * 32.0 * 32.0);  // per pair (both sinks)
}

ParticleData plummer(std::size_t n) {
  ParticleData dm(n, collisionless_fields());
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    double r;
    do {
      r = 1.0 / std::sqrt(std::pow(u(rng), -2.0 / 3.0) - 1.0);
    } while (!(r < 8.0));
    const double c = 2 * u(rng) - 1, phi = 6.283185307179586 * u(rng), s = std::sqrt(1 - c * c);
    const double x[3] = {r * s * std::cos(phi), r * s * std::sin(phi), r * c};
    for (int d = 0; d < 3; ++d) dm.at(Field::position, i, d) = 10.0 + x[d];
    dm.at(Field::mass, i) = 1.0 / double(n);
    dm.id()[i] = static_cast<std::int64_t>(1 + i);
  }
  return dm;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 100000;
  int order = 4;
  double epsilon_fmm = 1e-3;
  for (int a = 1; a + 1 < argc; a += 2) {
    if (!std::strcmp(argv[a], "--particles")) n = std::stoul(argv[a + 1]);
    if (!std::strcmp(argv[a], "--order")) order = std::stoi(argv[a + 1]);
    if (!std::strcmp(argv[a], "--epsilon-fmm")) epsilon_fmm = std::stod(argv[a + 1]);
  }
  std::mt19937_64 rng(7);
  Leaf a = random_leaf(rng, 0.0), b = random_leaf(rng, 0.05);
  const int repeats = 20000;
  std::printf("p2p,gather_open,%.3f\n", gather_ns<false, false>(a, b, repeats));
  std::printf("p2p,gather_periodic_truncated,%.3f\n", gather_ns<true, true>(a, b, repeats));
  std::printf("p2p,symmetric_open,%.3f\n", symmetric_ns(a, b, repeats));

  SchemeChoice choice;
  choice.dimension = 3;
  choice.scheme = "classic";
  choice.kernel = "cubic";
  Box box;
  box.periodic = false;
  box.size = {20.0, 20.0, 20.0};
  for (int threads : {1, 2}) {
    EngineSettings es;
    es.threads = threads;
    es.gravity.enabled = true;
    es.gravity.multipole_order = order;
    es.gravity.epsilon_fmm = epsilon_fmm;
    es.gravity.max_physical_dm_softening = 0.01;
    es.gravity.max_physical_baryon_softening = 0.01;
    ParticleSet ic;
    ic.dark_matter() = plummer(n);
    auto sim = make_simulation(choice, ic, box, es);
    sim->compute_hydro();  // the first force computation (geometric MAC)
    const double cpu0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    sim->compute_hydro();  // adaptive MAC on the first's accelerations
    const double wall = seconds_since(t0), cpu = cpu_seconds() - cpu0;
    std::printf("engine,%zu,%d,%.3f,%.3f,%.3f\n", n, threads, wall, cpu,
                1e6 * wall * threads / double(n));
  }
  return 0;
}
