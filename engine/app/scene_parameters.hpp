// Bridge between the scene registry (engine/scene) and the parameter
// schema (engine/params): the keys each built-in scene declares become the
// schema rows its `Scene:` section is validated against. Call once before
// Parameters::load; repeated calls do nothing.
#pragma once

namespace sphs {

void register_builtin_scene_parameters();

}  // namespace sphs
