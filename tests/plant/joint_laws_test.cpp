#include "telecosim/plant/joint_laws.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace telecosim::plant {
namespace {

TEST(Friction, StribeckCurveOfEq3) {
  const FrictionParameters p{100, 60, 5, 0.02, 2};
  EXPECT_NEAR(sliding_friction(p, 1e-9), -100, 1e-6);  // tau_s at the start of sliding
  EXPECT_NEAR(sliding_friction(p, -1e-9), 100, 1e-6);
  EXPECT_NEAR(sliding_friction(p, 0.02), -(60 + 40 * std::exp(-1.0)) - 0.1, 1e-12);
  EXPECT_NEAR(sliding_friction(p, 1.0), -(60 + 40 * std::exp(-2500.0)) - 5, 1e-12);
  EXPECT_EQ(sliding_friction(p, 0.0), 0.0);
}

TEST(Backlash, ImpactConservesMomentumAndEnergyAtEpsOne) {
  const double jl = 50, jm = 2, v = 0.0, vm = 1.0;
  for (double eps : {0.0, 0.4, 1.0}) {
    const ImpactVelocities after = restitution_impact(v, vm, jl, jm, eps);
    EXPECT_NEAR(jl * after.link + jm * after.motor, jl * v + jm * vm, 1e-12);
    // Newton's law: separation speed = eps * approach speed.
    EXPECT_NEAR(after.link - after.motor, -eps * (v - vm), 1e-12);
  }
  const ImpactVelocities elastic = restitution_impact(v, vm, jl, jm, 1.0);
  EXPECT_NEAR(jl * elastic.link * elastic.link + jm * elastic.motor * elastic.motor,
              jl * v * v + jm * vm * vm, 1e-12);
  const ImpactVelocities plastic = restitution_impact(v, vm, jl, jm, 0.0);
  EXPECT_NEAR(plastic.link, plastic.motor, 1e-15);
  EXPECT_NEAR(plastic.link, jm * vm / (jl + jm), 1e-15);
}

TEST(Backlash, DeadZoneTransmission) {
  EXPECT_EQ(transmission_effort(1000, 0.01, 0.005, 0.0), 0.0);
  EXPECT_NEAR(transmission_effort(1000, 0.01, 0.03, 0.0), 20.0, 1e-12);
  EXPECT_NEAR(transmission_effort(1000, 0.01, -0.03, 0.0), -20.0, 1e-12);
  EXPECT_NEAR(transmission_effort(1000, 0.0, 0.03, 0.01), 20.0, 1e-12);
}

TEST(Drive, Int8Quantisation) {
  EXPECT_EQ(quantise_drive(1.0), 127);
  EXPECT_EQ(quantise_drive(-1.0), -127);
  EXPECT_EQ(quantise_drive(2.0), 127);
  EXPECT_EQ(quantise_drive(0.5), 64);  // 63.5 rounds away from zero
  EXPECT_EQ(quantise_drive(NAN), 0);
  EXPECT_NEAR(drive_fraction(quantise_drive(0.3)), 38.0 / 127, 1e-15);
}

TEST(Encoder, ResolutionWrapAndRange) {
  constexpr double kPi = 3.14159265358979323846;
  const EncoderModel fine{0.001, false, 0};
  const EncoderModel single_turn{0, true, 0};
  const EncoderModel multi_turn{0, false, 12};
  EXPECT_NEAR(fine.read(0.12345), 0.123, 1e-15);
  EXPECT_NEAR(single_turn.read(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(single_turn.read(-kPi), -kPi, 1e-12);
  EXPECT_EQ(multi_turn.read(13.0), 12.0);
  EXPECT_EQ(multi_turn.read(-0.5), 0.0);
}

}  // namespace
}  // namespace telecosim::plant
