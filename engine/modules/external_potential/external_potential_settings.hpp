// The settings of a static external potential (sections IsothermalPotential,
// HernquistPotential, NFWPotential; docs/external-potentials.md).
#pragma once

#include "potentials/external_potential.hpp"

namespace sphs {

struct ExternalPotentialSettings {
  // The model with G folded in; its centre as the file gives it.
  potentials::ExternalPotential physics;
  // useabspos 0: the centre is relative to the centre of the box (SWIFT's meaning).
  bool relative_to_box_centre = false;
  const char* section = "";  // the parameter-file section, for messages

  bool enabled() const { return physics.model != potentials::Model::none; }
};

}  // namespace sphs
