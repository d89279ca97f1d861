// N rigid blades on hinges (structure/hinged_rigid_blade.hpp), optionally on a hub with
// in-plane degrees of freedom, with their strip aerodynamics: the rotor builder's rigid-blade
// route (build_rotor_model calls it for a rigid_blade case).
#pragma once

#include <memory>

#include "rotor/rotor_model.hpp"
#include "spec/case_spec.hpp"

namespace colibri {

std::unique_ptr<RotorModel> build_rigid_rotor(const CaseSpec& spec);

}  // namespace colibri
