// The array's mounting: base <-> array poses with hand-computed answers, and a round trip.
#include <gtest/gtest.h>

#include <cmath>

#include "edenet_localization/core/mounting.hpp"

namespace {

using edenet::Mounting;
using edenet::PlanarPose;

TEST(Mounting, AnArrayAheadAndToTheLeftOfAVehicleHeadingNorth) {
  const PlanarPose base{5.0, 100.0, 200.0, M_PI / 2};  // heading north: forward is +y, left is -x
  const PlanarPose array = edenet::sensorPose(base, Mounting{1.0, 0.5, 0.0});
  EXPECT_NEAR(array.x, 99.5, 1e-12);
  EXPECT_NEAR(array.y, 201.0, 1e-12);
  EXPECT_NEAR(array.yaw, M_PI / 2, 1e-12);
  EXPECT_EQ(array.stamp, 5.0);
}

TEST(Mounting, AnArrayMountedBackwardsFacesTheOtherWay) {
  const PlanarPose array = edenet::sensorPose({0.0, 0.0, 0.0, 0.0}, Mounting{-2.0, 0.0, M_PI});
  EXPECT_NEAR(array.x, -2.0, 1e-12);
  EXPECT_NEAR(std::fabs(array.yaw), M_PI, 1e-12);
}

TEST(Mounting, BasePoseUndoesSensorPose) {
  const Mounting m{0.7, -0.3, 0.25};
  for (double yaw : {-3.0, -1.0, 0.0, 0.5, 3.1}) {
    const PlanarPose base{1.0, 10.0, -4.0, yaw};
    const PlanarPose back = edenet::basePose(edenet::sensorPose(base, m), m);
    EXPECT_NEAR(back.x, base.x, 1e-12);
    EXPECT_NEAR(back.y, base.y, 1e-12);
    EXPECT_NEAR(std::remainder(back.yaw - base.yaw, 2 * M_PI), 0.0, 1e-12);
  }
}

TEST(Mounting, IdentityAndOffset) {
  EXPECT_TRUE(Mounting{}.identity());
  EXPECT_FALSE((Mounting{0.0, 0.0, 0.1}.identity()));
  EXPECT_DOUBLE_EQ((Mounting{3.0, 4.0, 0.0}.offset()), 5.0);
}

}  // namespace
