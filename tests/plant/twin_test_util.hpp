#pragma once
// The telehandler model files the plant tests load.
#include <stdexcept>
#include <string>

#include "telecosim/plant/twin.hpp"

namespace telecosim::plant::test {

enum Axis : std::size_t { kSlew, kLuff, kExtension, kFork, kBasket, kCrane, kWinch };

inline RobotDescription urdf() { return load_urdf(TELECOSIM_TELEHANDLER_URDF); }

inline TwinParameters parameters() {
  const RobotDescription r = urdf();
  return load_twin_parameters(TELECOSIM_TELEHANDLER_PARAMETERS, [&](const std::string& joint) {
    const auto j = r.find_joint(joint);
    if (!j) throw std::runtime_error("no joint '" + joint + "'");
    return r.joints[*j].type != JointType::kPrismatic;
  });
}

}  // namespace telecosim::plant::test
