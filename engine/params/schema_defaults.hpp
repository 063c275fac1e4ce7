// The whole schema as a parameter file: every key of every section at its default,
// with its unit and a one-line comment (type, range, description). `sphs check
// --print-defaults` prints it and params/defaults.yml is generated from that output.
#pragma once

#include <string>
#include <string_view>

namespace sphs {

// The file is a valid run as it stands: its initial conditions come from the built-in
// `scene` (a Scene:name registered in the schema; std::logic_error otherwise), the
// keys without a default get the values of default_file_choices (schema_defaults.cpp),
// and what a run does not use by default is commented out: the InitialConditions
// section and the keys of each scene.
std::string schema_defaults_yaml(std::string_view scene);

}  // namespace sphs
