// SWIFT's names in a parameter file: SWIFT keys sphs lacks are refused with one line
// saying so, never with a suggestion of an unrelated key; SWIFT's aliases of sphs
// keys are read; a renamed key names its new spelling.
#include <gtest/gtest.h>

#include "yaml_files.hpp"

namespace sphs::test {
namespace {

std::string error_with(const std::string& line) {
  return load_error(std::string(minimal_yaml) + line + "\n");
}

TEST(SwiftNames, KeysOfPhysicsSphsLacksAreRefusedPlainly) {
  struct Case {
    const char* line;
    const char* expected;
  };
  for (const Case& c : {
           Case{"SPH: {minimal_temperature: 0}",
                "params.yml:3: SPH:minimal_temperature: not supported by sphs"},
           Case{"SPH: {particle_splitting_mass_threshold: 7e-4}",
                "SPH:particle_splitting_mass_threshold: not supported by sphs"},
           Case{"Snapshots: {compression: 1}", "Snapshots:compression: not supported by sphs"},
           Case{"Statistics: {energy_file_name: stats}",
                "Statistics:energy_file_name: not supported by sphs (the file is "
                "Statistics:file_name)"},
           Case{"EoS: {planetary_use_Til_iron: 1}",
                "EoS:planetary_use_Til_iron: not supported by sphs"},
           Case{"Stars: {birth_time: 0}", "params.yml:3: Stars: not supported by sphs"},
           Case{"EAGLECooling: {dir_name: x}",
                "EAGLECooling: not supported by sphs (no metal cooling tables"},
           Case{"LambdaCooling: {lambda_nH2_cgs: 1e-22}",
                "LambdaCooling: not supported by sphs (its keys are section Cooling's"},
       }) {
    const std::string e = error_with(c.line);
    EXPECT_NE(e.find(c.expected), std::string::npos) << e;
    EXPECT_EQ(e.find("did you mean"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(SwiftNames, FarFetchedSuggestionsAreDropped) {
  // Not a SWIFT key either, and no sphs key is a plausible typo of it.
  const std::string e = error_with("SPH: {maximal_temperature: 0}");
  EXPECT_NE(e.find("unknown parameter SPH:maximal_temperature"), std::string::npos) << e;
  EXPECT_EQ(e.find("did you mean"), std::string::npos) << e;
  // A real typo still gets its suggestion.
  EXPECT_NE(error_with("SPH: {kernal: cubic}").find("did you mean SPH:kernel?"), std::string::npos);
}

TEST(SwiftNames, SwiftAliasesAreRead) {
  TempFolder folder;
  const auto file = folder.write(
      "params.yml",
      std::string(minimal_yaml) + "SPH: {viscosity_alpha_max: 1.5, viscosity_alpha_min: 0.05}\n");
  const Parameters p = Parameters::load(file, {"SPH:viscosity_alpha_max=1.25"});
  EXPECT_EQ(p.get_double("SPH", "alpha_max"), 1.25);
  EXPECT_EQ(p.get_double("SPH", "alpha_min"), 0.05);
  const std::string both = error_with("SPH: {alpha_max: 1, viscosity_alpha_max: 2}");
  EXPECT_NE(both.find("SPH:viscosity_alpha_max is given twice (as SPH:alpha_max)"),
            std::string::npos)
      << both;
}

TEST(SwiftNames, OldOutputListNamesItsNewSpelling) {
  const std::string e = error_with("Snapshots: {output_list: [0.1, 0.2]}");
  EXPECT_NE(e.find("params.yml:3: Snapshots:output_list: is the name of a file"), std::string::npos)
      << e;
  EXPECT_NE(e.find("a list of times is now Snapshots:output_times"), std::string::npos) << e;
}

TEST(SwiftNames, MetaDataRunNameIsAccepted) {
  TempFolder folder;
  const auto file =
      folder.write("params.yml", std::string(minimal_yaml) + "MetaData: {run_name: Sod}\n");
  EXPECT_EQ(Parameters::load(file, {}).get_string("MetaData", "run_name"), "Sod");
}

}  // namespace
}  // namespace sphs::test
