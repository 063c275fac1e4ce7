// The particle species of a run. Each species is its own struct-of-arrays set
// (ParticleData) with the fields its modules ask for; all of them share one
// cell tree, in which every cell knows its range of each species.
//
// Adding a species (stars, say): one enumerator and one row of species_table();
// the snapshot group is PartType<part_type>, as in GADGET and SWIFT.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace sphs {

enum class Species : unsigned { gas, dark_matter, count_ };

inline constexpr std::size_t species_count = static_cast<std::size_t>(Species::count_);

struct SpeciesInfo {
  Species species;
  std::string_view name;  // in messages: "gas particle id 12"
  int part_type;          // GADGET/SWIFT particle type: the HDF5 group PartType<n>
};

constexpr std::array<SpeciesInfo, species_count> species_table() {
  return {{{Species::gas, "gas", 0}, {Species::dark_matter, "dark matter", 1}}};
}

inline constexpr std::array<SpeciesInfo, species_count> species_rows_table = species_table();

constexpr const SpeciesInfo& species_info(Species s) {
  return species_rows_table[static_cast<std::size_t>(s)];
}
constexpr std::size_t index_of(Species s) {
  return static_cast<std::size_t>(s);
}

// Every species, in table order: for (Species s : all_species()) ...
constexpr std::array<Species, species_count> all_species() {
  std::array<Species, species_count> out{};
  for (std::size_t k = 0; k < species_count; ++k) out[k] = static_cast<Species>(k);
  return out;
}

}  // namespace sphs
