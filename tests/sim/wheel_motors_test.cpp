#include "sim/wheel_motors.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace navbed::sim {
namespace {

constexpr double kDt = 1.0 / 240.0;

// From rest, a target above the ramp rises by exactly accel * dt per step, then holds, and
// never exceeds the speed limit.
TEST(WheelMotors, RampsAtTheAccelerationLimitAndSaturates) {
  WheelMotors motors(WheelMotorConfig{10.0, 20.0, 0.0, 0.0});
  motors.Command(0.0, 15.0, -15.0);
  double previous = 0.0;
  for (int step = 1; step <= 240; ++step) {
    motors.Step(step * kDt, kDt);
    const double expected = std::min(10.0, 20.0 * kDt * step);
    ASSERT_NEAR(motors.left_radps(), expected, 1e-9) << step;
    ASSERT_NEAR(motors.right_radps(), -expected, 1e-9) << step;
    ASSERT_LE(std::abs(motors.left_radps() - previous), 20.0 * kDt + 1e-12);
    previous = motors.left_radps();
  }
}

// With a latency, nothing moves until exactly that time has passed.
TEST(WheelMotors, LatencyDelaysTheResponseByItsTime) {
  WheelMotors motors(WheelMotorConfig{10.0, 20.0, 0.1, 0.0});  // 0.1 s = 24 steps
  motors.Command(0.0, 5.0, 5.0);
  for (int step = 1; step <= 24; ++step) {
    motors.Step(step * kDt, kDt);
    ASSERT_EQ(motors.left_radps(), 0.0) << step;
  }
  motors.Step(25 * kDt, kDt);
  EXPECT_NEAR(motors.left_radps(), 20.0 * kDt, 1e-12);
}

// A first-order lag approaches the target as 1 - exp(-t / tau) while under the ramp limit.
TEST(WheelMotors, LagFollowsAFirstOrderResponse) {
  WheelMotors motors(WheelMotorConfig{10.0, 1000.0, 0.0, 0.2});
  motors.Command(0.0, 1.0, 1.0);
  for (int step = 1; step <= 240; ++step) motors.Step(step * kDt, kDt);
  EXPECT_NEAR(motors.left_radps(), 1.0 - std::exp(-1.0 / 0.2), 1e-9);
}

// The kinematics and their inverse agree, with the textbook values.
TEST(DiffDriveKinematics, ForwardAndInverseAgree) {
  const DiffDriveGeometry geometry{0.05, 0.3};
  const Twist2 twist = TwistFromWheels(geometry, 10.0, 14.0);
  EXPECT_DOUBLE_EQ(twist.v_mps, 0.05 * 12.0);
  EXPECT_DOUBLE_EQ(twist.w_radps, 0.05 * 4.0 / 0.3);
  const auto [left, right] = WheelsFromTwist(geometry, twist);
  EXPECT_NEAR(left, 10.0, 1e-12);
  EXPECT_NEAR(right, 14.0, 1e-12);
}

}  // namespace
}  // namespace navbed::sim
