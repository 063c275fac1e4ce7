// Defaults, explicit values, overrides and the used-parameters round trip.
#include <gtest/gtest.h>

#include <cmath>

#include "params/schema.hpp"
#include "params/schema_docs.hpp"
#include "yaml_files.hpp"

namespace sphs::test {
namespace {

Parameters load_text(const std::string& text, const std::vector<std::string>& overrides = {}) {
  TempFolder folder;
  return Parameters::load(folder.write("params.yml", text), overrides);
}

TEST(ParameterValues, DefaultsApplyToEveryKey) {
  const Parameters p = load_text(minimal_yaml);
  EXPECT_EQ(p.get_string("SPH", "scheme"), "sphs");
  EXPECT_EQ(p.get_string("SPH", "kernel"), "hoct4");
  EXPECT_DOUBLE_EQ(p.get_double("SPH", "CFL_condition"), 0.1);
  EXPECT_DOUBLE_EQ(p.get_double("EoS", "gamma"), 5.0 / 3.0);
  EXPECT_EQ(p.get_int("SPH", "max_ghost_iterations"), 30);
  EXPECT_TRUE(p.get_bool("InitialConditions", "periodic"));
  EXPECT_TRUE(p.get_doubles("InitialConditions", "box_size").empty());
  EXPECT_EQ(p.get_string("Snapshots", "subdir"), "");
  EXPECT_EQ(p.get_int("Scene", "dimension"), 3);
  EXPECT_DOUBLE_EQ(p.get_double("Scene", "perturbation"), 0.0);  // scene key default
  EXPECT_EQ(p.scene(), "test_box");
  EXPECT_FALSE(p.is_set("SPH", "kernel"));
  EXPECT_TRUE(p.is_set("TimeIntegration", "time_end"));
  EXPECT_TRUE(p.has_section("Scene"));
  EXPECT_FALSE(p.has_section("SPH"));
}

TEST(ParameterValues, EveryDefaultSatisfiesItsOwnRange) {
  // A schema row whose default breaks its own range would make defaults unusable.
  for (const SectionSpec& section : Schema::instance().sections())
    for (const ParameterSpec* spec : Schema::instance().keys(section.name)) {
      EXPECT_FALSE(spec->description.empty()) << spec->section << ":" << spec->key;
      if (spec->required) continue;
      std::vector<std::string> overrides{spec->section + ":" + spec->key + "=" +
                                         spec->default_text()};
      // A key of an optional section switches it on: give its required reals (the
      // Gravity softenings) a value in range, its required choices (Cooling:model) the
      // first allowed value.
      if (section.optional && section.name != "Scene")
        for (const ParameterSpec* other : Schema::instance().keys(section.name)) {
          if (other->required && other->type == ParameterType::real)
            overrides.push_back(section.name + ":" + other->key + "=1");
          if (other->required && other->type == ParameterType::string && !other->allowed.empty())
            overrides.push_back(section.name + ":" + other->key + "=" + other->allowed.front());
        }
      const std::string e = load_error(minimal_yaml, overrides);
      EXPECT_EQ(e, "") << spec->section << ":" << spec->key;
    }
}

TEST(ParameterValues, FileValuesAndTypes) {
  const Parameters p = load_text(
      "Scene: {name: test_box, dimension: 2, particles_per_side: 1e2, perturbation: 0.1}\n"
      "TimeIntegration: {time_begin: 0.5, time_end: 2}\n"
      "SPH:\n"
      "  kernel: wendland_c2\n"
      "  balsara: no\n"
      "  neighbours: 57.5\n"
      "InitialConditions: {periodic: 0, box_size: [1, 2.5], shift: 0.25}\n");
  EXPECT_EQ(p.get_int("Scene", "dimension"), 2);
  EXPECT_EQ(p.get_int("Scene", "particles_per_side"), 100);  // integral reals are integers
  EXPECT_DOUBLE_EQ(p.get_double("Scene", "perturbation"), 0.1);
  EXPECT_DOUBLE_EQ(p.get_double("TimeIntegration", "time_end"), 2.0);     // int text, real key
  EXPECT_DOUBLE_EQ(p.get_double("Scheduler", "cell_split_size"), 400.0);  // ints convert
  EXPECT_FALSE(p.get_bool("SPH", "balsara"));
  EXPECT_FALSE(p.get_bool("InitialConditions", "periodic"));  // SWIFT writes flags as 0/1
  EXPECT_EQ(p.get_doubles("InitialConditions", "box_size"), (std::vector<double>{1, 2.5}));
  EXPECT_EQ(p.get_doubles("InitialConditions", "shift"), (std::vector<double>{0.25}));
  const std::string origin = p.origin("SPH", "kernel");
  EXPECT_EQ(origin.substr(origin.size() - 13), "/params.yml:4");
}

TEST(ParameterValues, GettersRejectProgrammingErrors) {
  const Parameters p = load_text(minimal_yaml);
  EXPECT_THROW(p.get_int("SPH", "CFL_condition"), std::logic_error);
  EXPECT_THROW(p.get_double("SPH", "no_such_key"), std::logic_error);
}

TEST(ParameterValues, OverridesWinAndAreValidated) {
  const Parameters p =
      load_text(std::string(minimal_yaml) + "SPH: {kernel: cubic}\n",
                {"SPH:kernel=quintic", "EoS:gamma=1.4", "Scene:perturbation=0.2",
                 "Snapshots:basename=run # 1", "InitialConditions:box_size=[1,2,3]"});
  EXPECT_EQ(p.get_string("SPH", "kernel"), "quintic");
  EXPECT_DOUBLE_EQ(p.get_double("EoS", "gamma"), 1.4);
  EXPECT_DOUBLE_EQ(p.get_double("Scene", "perturbation"), 0.2);
  EXPECT_EQ(p.get_string("Snapshots", "basename"), "run # 1");  // verbatim, not a YAML comment
  EXPECT_EQ(p.get_doubles("InitialConditions", "box_size"), (std::vector<double>{1, 2, 3}));
  EXPECT_TRUE(p.is_set("EoS", "gamma"));
  EXPECT_TRUE(p.has_section("EoS"));
  EXPECT_NE(p.origin("EoS", "gamma").find("(-P EoS:gamma=1.4)"), std::string::npos);
  // An override may select the scene, which decides the Scene keys.
  const Parameters q = load_text("Scene: {name: test_box}\nTimeIntegration: {time_end: 1}\n",
                                 {"Scene:name=test_blast", "Scene:energy=3"});
  EXPECT_EQ(q.scene(), "test_blast");
  EXPECT_DOUBLE_EQ(q.get_double("Scene", "energy"), 3.0);
}

TEST(ParameterValues, UsedParametersRoundTrip) {
  const Parameters p = load_text(
      "Scene: {name: test_box, perturbation: 0.1234567890123456789}\n"
      "TimeIntegration: {time_end: 0.3}\n"
      "SPH: {kernel: quintic, h_tolerance: 1e-7}\n"
      "Snapshots: {basename: 'he said \"hi\"'}\n"
      "InitialConditions: {box_size: [0.1, 1e-30, 3]}\n",
      {"EoS:gamma=1.3333333333333333"});
  const std::string yaml = p.used_parameters_yaml();
  // Every key of every used section is written, defaults included...
  for (const std::string& section : p.used_sections())
    for (const ParameterSpec* spec : Schema::instance().keys(section, p.scene()))
      EXPECT_NE(yaml.find("  " + spec->key + ": "), std::string::npos) << spec->key;
  EXPECT_NE(yaml.find("  CFL_condition: 0.1\n"), std::string::npos) << yaml;
  // ...and reading it back gives the same values, bit for bit.
  const Parameters q = load_text(yaml);
  EXPECT_EQ(q.used_parameters(), p.used_parameters());
  EXPECT_EQ(q.get_double("Scene", "perturbation"), p.get_double("Scene", "perturbation"));
  EXPECT_EQ(q.get_double("EoS", "gamma"), 1.3333333333333333);
  EXPECT_EQ(q.get_string("Snapshots", "basename"), "he said \"hi\"");
  EXPECT_EQ(q.get_doubles("InitialConditions", "box_size"), (std::vector<double>{0.1, 1e-30, 3}));
}

TEST(ParameterValues, UnusedOptionalSectionsAreNotWritten) {
  const Parameters p = load_text(minimal_yaml);
  const std::string yaml = p.used_parameters_yaml();
  EXPECT_EQ(yaml.find("InitialConditions:"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("Scene:\n  name: \"test_box\"\n"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("  energy:"), std::string::npos) << "keys of another scene: " << yaml;
}

TEST(ParameterValues, SchemaMarkdownListsEverySectionAndScene) {
  const std::string md = schema_markdown();
  for (const SectionSpec& section : Schema::instance().sections())
    EXPECT_NE(md.find("\n## " + section.name + "\n"), std::string::npos) << section.name;
  EXPECT_NE(md.find("### Scene `test_box`"), std::string::npos);
  EXPECT_NE(md.find("| `kernel` | string | \"hoct4\" | cubic \\| quintic"), std::string::npos);
  EXPECT_NE(md.find("| `time_end` | real | required |"), std::string::npos);
}

}  // namespace
}  // namespace sphs::test
