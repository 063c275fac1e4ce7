// The particles of a run: one struct-of-arrays set per species.
#pragma once

#include <array>
#include <cstddef>

#include "particles/particle_data.hpp"
#include "particles/species.hpp"

namespace sphs {

class ParticleSet {
 public:
  ParticleSet() = default;
  explicit ParticleSet(ParticleData gas) { species_[index_of(Species::gas)] = std::move(gas); }

  ParticleData& operator[](Species s) { return species_[index_of(s)]; }
  const ParticleData& operator[](Species s) const { return species_[index_of(s)]; }
  ParticleData& gas() { return (*this)[Species::gas]; }
  const ParticleData& gas() const { return (*this)[Species::gas]; }
  ParticleData& dark_matter() { return (*this)[Species::dark_matter]; }
  const ParticleData& dark_matter() const { return (*this)[Species::dark_matter]; }

  std::size_t size(Species s) const { return (*this)[s].size(); }
  // Particles of every species.
  std::size_t total() const {
    std::size_t n = 0;
    for (const ParticleData& p : species_) n += p.size();
    return n;
  }
  std::size_t bytes() const {
    std::size_t b = 0;
    for (const ParticleData& p : species_) b += p.bytes();
    return b;
  }

 private:
  std::array<ParticleData, species_count> species_;
};

}  // namespace sphs
