// Two particle sets bit for bit equal in their state (ids, time line, every field that
// is not scratch): the determinism tests (thread counts, restarts).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "particles/particle_data.hpp"

namespace sphs::test {

inline void expect_bitwise_equal(const ParticleData& a, const ParticleData& b, const char* what) {
  ASSERT_EQ(a.size(), b.size());
  const std::size_t n = a.size();
  EXPECT_EQ(0, std::memcmp(a.id(), b.id(), n * sizeof(std::int64_t))) << what;
  EXPECT_EQ(0, std::memcmp(a.time_bin(), b.time_bin(), n)) << what;
  EXPECT_EQ(0, std::memcmp(a.ti_begin(), b.ti_begin(), n * sizeof(integertime_t))) << what;
  for (std::size_t f = 0; f < field_count; ++f) {
    const Field field = static_cast<Field>(f);
    if (!a.has(field) || is_transient(field)) continue;  // scratch, not state
    for (int k = 0; k < components_of(field); ++k)
      EXPECT_EQ(0, std::memcmp(a.column(field, k), b.column(field, k), n * sizeof(double)))
          << name_of(field) << "[" << k << "] differs: " << what;
  }
}

}  // namespace sphs::test
