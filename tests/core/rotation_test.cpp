#include <gtest/gtest.h>

#include "core/rotation.hpp"

using namespace fowt;

// Round trip of the documented z-y'-x'' sequence (docs/conventions.md) at large angles.
TEST(Rotation, EulerRoundTripAtLargeAngles) {
  const Vec3 rpy(0.4, -0.3, 2.5);
  const Vec3 back = euler_from_rotation(rotation_from_euler(rpy.x(), rpy.y(), rpy.z()));
  EXPECT_NEAR((back - rpy).norm(), 0.0, 1e-12);
}

// Rodrigues' formula against Eigen's AngleAxis (an independent implementation).
TEST(Rotation, ExponentialMapMatchesAngleAxis) {
  const Vec3 axis = Vec3(1, 2, -0.5).normalized();
  const double angle = 1.3;
  const Mat3 R = rotation_from_vector(angle * axis);
  const Mat3 ref = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  EXPECT_NEAR((R - ref).norm(), 0.0, 1e-12);
  EXPECT_NEAR((vector_from_rotation(R) - angle * axis).norm(), 0.0, 1e-12);
}
