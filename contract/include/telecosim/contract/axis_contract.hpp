#pragma once
/// @file
/// The telehandler's axis contract (DESIGN.md section 4): the one variable
/// table shared by telehandler_twin.fmu and telehandler_can.fmu, so that
/// swapping the twin for the machine is a one-line config change. Each FMU
/// appends its own parameters (model files; bus settings) to this table.

#include <array>
#include <cstddef>
#include <vector>

#include "telecosim/fmu/model_info.hpp"

namespace telecosim::fmu::axis_contract {

struct AxisName {
  const char* name;
  bool revolute;
};
inline constexpr std::array<AxisName, 7> kAxes{{{"slew", true},
                                                {"luff", true},
                                                {"extension", false},
                                                {"fork", true},
                                                {"basket", true},
                                                {"crane", true},
                                                {"winch", false}}};
/// URDF joints reported as joint.<name> (for visualisation).
inline constexpr std::array<const char*, 9> kJoints{
    "base_to_cylinder_joint",         "cylinder_to_arm1_joint",
    "arm_link1_to_arm2_joint",        "arm_link2_to_arm3_joint",
    "arm_link3_to_arm4_joint",        "arm_link4_to_armFork_joint",
    "basket_link_to_armFork_joint",   "basket_crane_link_to_basket_link",
    "winch_link_to_basket_crane_link"};
/// The axis each URDF joint belongs to (the three telescope stages share the
/// extension).
inline constexpr std::array<std::size_t, 9> kJointAxis{0, 1, 2, 2, 2, 3, 4, 5, 6};
inline constexpr std::array<double, 7> kInitialPose{0.0, 0.3, 2.0, -0.3, 0.0, 0.0, 1.0};

// Value references: per-axis blocks of ten, then the scalars.
inline constexpr fmi2ValueReference kCmd = 0, kTauExt = 10, kQ = 20, kQd = 30, kInitial = 40,
                                    kJoint = 50, kPayload = 100;
inline constexpr fmi2ValueReference kSaturated = 0, kStalled = 10, kFault = 20, kReady = 21;
/// First Boolean, Real, Integer and String references free for an FMU's own
/// variables.
inline constexpr fmi2ValueReference kFirstOwnBoolean = 30, kFirstOwnReal = 200,
                                    kFirstOwnInteger = 0, kFirstOwnString = 0;

[[nodiscard]] inline fmi2ValueReference at(fmi2ValueReference block, std::size_t i) {
  return block + static_cast<fmi2ValueReference>(i);
}

/// The contract's variables; `fault_description` says what `fault` means
/// for the component.
[[nodiscard]] std::vector<Variable> variables(const char* fault_description);

}  // namespace telecosim::fmu::axis_contract
