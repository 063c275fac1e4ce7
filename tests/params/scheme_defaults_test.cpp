// The parameter record of a run shows the switch bounds the run used: the schema's
// defaults of SPH:alpha_min / alpha_max are SPHS's own (SphsParameters), and classic /
// OSPH keep theirs unless the keys are given (engine/settings/read_run_settings.cpp).
#include <gtest/gtest.h>

#include <string>

#include "hydro/classic/classic_scheme.hpp"
#include "hydro/sphs/sphs_scheme.hpp"
#include "runner/commands.hpp"
#include "settings/run_settings.hpp"
#include "yaml_files.hpp"

namespace sphs::test {
namespace {

SchemeChoice scheme_choice(const Parameters& p, int dimension) {
  return read_run_settings(p, RunOptions{}).scheme_in(dimension);
}

double recorded(const Parameters& p, const std::string& key) {
  for (const auto& [k, v] : p.used_parameters())
    if (k == key) return std::stod(v);
  ADD_FAILURE() << key << " missing from the parameter record";
  return -1.0;
}

TEST(SchemeDefaults, SphsRunRecordsTheSwitchBoundsItUses) {
  TempFolder folder;
  const Parameters p = Parameters::load(folder.write("params.yml", minimal_yaml), {});
  const SchemeChoice c = scheme_choice(p, 3);
  const SphsParameters sphs_defaults;
  EXPECT_EQ(c.sphs.alpha_min, sphs_defaults.alpha_min);
  EXPECT_EQ(c.sphs.alpha_max, sphs_defaults.alpha_max);
  EXPECT_EQ(recorded(p, "SPH:alpha_min"), c.sphs.alpha_min);
  EXPECT_EQ(recorded(p, "SPH:alpha_max"), c.sphs.alpha_max);
}

TEST(SchemeDefaults, ClassicKeepsItsOwnBoundsUnlessGiven) {
  TempFolder folder;
  const Parameters p = Parameters::load(folder.write("params.yml", minimal_yaml),
                                        {"SPH:scheme=classic", "SPH:kernel=cubic"});
  const ClassicParameters classic_defaults;
  const SchemeChoice c = scheme_choice(p, 3);
  EXPECT_EQ(c.classic.alpha_min, classic_defaults.alpha_min);
  EXPECT_EQ(c.classic.alpha_max, classic_defaults.alpha_max);
  const Parameters given = Parameters::load(folder.write("given.yml", minimal_yaml),
                                            {"SPH:scheme=classic", "SPH:alpha_min=0.05"});
  EXPECT_EQ(scheme_choice(given, 3).classic.alpha_min, 0.05);
}

}  // namespace
}  // namespace sphs::test
