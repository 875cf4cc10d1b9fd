#include <gtest/gtest.h>

#include <cmath>

#include "edenet_localization/core/odometry_check.hpp"
#include "edenet_localization/core/travelled_distance.hpp"

using edenet::TravelledDistance;

TEST(TravelledDistance, InterpolatesAlongACurvedPath) {
  TravelledDistance td(10.0, 0.1);
  // A circle of radius 10 m at 2 m/s, odometry at 20 Hz: arc length = 2 t (chords are
  // shorter than the arc by r * (theta - 2 sin(theta / 2)), ~1e-5 m per step here).
  for (int i = 0; i <= 100; ++i) {
    const double t = i * 0.05, a = 2.0 * t / 10.0;
    td.add(t, 10.0 * std::cos(a), 10.0 * std::sin(a));
  }
  double d = 0;
  ASSERT_TRUE(td.at(2.5, &d));
  EXPECT_NEAR(d, 5.0, 1e-3);
  ASSERT_TRUE(td.at(2.5123, &d));  // between samples
  EXPECT_NEAR(d, 2.0 * 2.5123, 1e-3);
  ASSERT_TRUE(td.at(5.05, &d));  // 50 ms past the newest: extrapolated at the last speed
  EXPECT_NEAR(d, 10.1, 1e-3);
  EXPECT_FALSE(td.at(5.2, &d));   // too far past the newest
  EXPECT_FALSE(td.at(-0.1, &d));  // before the history
}

TEST(TravelledDistance, ForgetsOldHistoryButKeepsCounting) {
  TravelledDistance td(1.0, 0.1);
  for (int i = 0; i <= 100; ++i) td.add(i * 0.1, i * 0.1, 0.0);  // 1 m/s for 10 s
  double d = 0;
  EXPECT_FALSE(td.at(5.0, &d));  // older than 1 s of history
  ASSERT_TRUE(td.at(9.5, &d));
  EXPECT_NEAR(d, 9.5, 1e-9);
  EXPECT_NEAR(td.total(), 10.0, 1e-9);
}

TEST(TravelledDistance, BackwardsStampRestartsWithoutGoingBack) {
  TravelledDistance td;
  td.add(0.0, 0.0, 0.0);
  td.add(1.0, 3.0, 4.0);
  EXPECT_EQ(td.add(0.5, 100.0, 100.0), TravelledDistance::Added::kRestarted);  // looped: restart from here
  EXPECT_NEAR(td.total(), 5.0, 1e-12);
  EXPECT_EQ(td.add(1.5, 100.0, 101.0), TravelledDistance::Added::kAppended);
  EXPECT_NEAR(td.total(), 6.0, 1e-12);
  double d = 0;
  ASSERT_TRUE(td.at(1.0, &d));
  EXPECT_NEAR(d, 5.5, 1e-12);
}

// One NaN, Inf or absurd odometry sample must not poison the distance: before, a NaN
// position made every later lookup NaN (every sweep rejected for want of a distance) and
// x = -1e300 made every later 5 cm step vanish in the sum.
TEST(TravelledDistance, RefusesNonFiniteAndAbsurdSamplesWithoutChangingState) {
  const double bad[][3] = {{2.0, NAN, 0.0}, {2.0, 0.0, INFINITY}, {2.0, -INFINITY, 0.0},
                           {2.0, -1e300, 0.0}, {2.0, 0.0, 2e8},  {NAN, 2.0, 0.0}, {INFINITY, 2.0, 0.0}};
  for (const auto& b : bad) {
    TravelledDistance td;
    for (int i = 0; i <= 10; ++i) td.add(i * 0.1, i * 0.1, 0.0);  // 1 m/s to t = 1 s
    EXPECT_EQ(td.add(b[0], b[1], b[2]), TravelledDistance::Added::kRefused) << b[0] << " " << b[1] << " " << b[2];
    EXPECT_NEAR(td.total(), 1.0, 1e-12);
    for (int i = 11; i <= 20; ++i) td.add(i * 0.1, i * 0.1, 0.0);  // the path goes on
    double d = 0;
    ASSERT_TRUE(td.at(1.95, &d));
    EXPECT_NEAR(d, 1.95, 1e-9);
    EXPECT_NEAR(td.total(), 2.0, 1e-9);
  }
}

TEST(OdometryCheck, NamesEachFault) {
  using edenet::OdometryFault;
  EXPECT_EQ(edenet::checkOdometry(1.0, 5e5, 5e6, 0.3), OdometryFault::kNone);  // a UTM position
  EXPECT_EQ(edenet::checkOdometry(1.0, 0.0, -1e7, 0.0), OdometryFault::kNone);
  EXPECT_EQ(edenet::checkOdometry(NAN, 0.0, 0.0, 0.0), OdometryFault::kBadStamp);
  EXPECT_EQ(edenet::checkOdometry(-1.0, 0.0, 0.0, 0.0), OdometryFault::kBadStamp);
  EXPECT_EQ(edenet::checkOdometry(1.0, NAN, 0.0, 0.0), OdometryFault::kNonFinite);
  EXPECT_EQ(edenet::checkOdometry(1.0, 0.0, 0.0, NAN), OdometryFault::kNonFinite);  // a NaN quaternion's yaw
  EXPECT_EQ(edenet::checkOdometry(1.0, 1e300, 0.0, 0.0), OdometryFault::kAbsurdPosition);
  EXPECT_STREQ(edenet::odometryFaultName(OdometryFault::kAbsurdPosition), "absurd_position");
}
