// Distance resampling in the running localizer: without odometry every sweep is rejected
// as missing_distance; with odometry at 50 Hz and sweeps at 126 Hz the window fills after
// window_length * window_spacing_m of travel, not after window_length sweeps.
#include "localizer_fixture.hpp"

namespace {

using edenet::test::LocalizerInput;
using Status = diagnostic_msgs::DiagnosticStatus;

TEST_F(LocalizerInput, ResamplesByTravelledDistance) {
  publishGood(20, false);
  Status input = waitFor("GPR input", valueIs("rejected missing_distance", 20.0));
  EXPECT_EQ(value(input, "accepted"), 0.0);

  // Drive at 2 m/s: odometry every 20 ms, a sweep every 1/126 s.
  const ros::Time start = stamp_;
  const double speed = 2.0, spacing = 0.05;
  double next_odom = 0.0;
  bool checked_half = false;
  for (int sweeps = 0; sweeps < 400; ++sweeps) {
    const double t = (stamp_ - start).toSec();
    while (next_odom <= t + 0.02) {  // odometry may lead the sweeps a little
      publishOdom(start + ros::Duration(next_odom), speed * next_odom);
      next_odom += 0.02;
    }
    pub_.publish(goodScan());
    ros::WallDuration(0.002).sleep();
    if (!checked_half && speed * t >= 2.5) {
      // 2.5 m in, ~158 sweeps accepted: resampled by distance the window holds the columns
      // of 2.5 m (51 at 0.05 m), where one column per sweep would have filled it long ago.
      checked_half = true;
      const double accepted = sweeps + 1;
      input = waitFor("GPR input", valueIs("accepted", accepted));
      EXPECT_GT(value(input, "accepted"), 150.0);
      const Status half = waitFor("Rolling window", [](const Status& s) { return value(s, "window fill (%)") > 0; });
      EXPECT_NEAR(value(half, "window fill (%)"), 100.0 * (2.5 / spacing + 1) / 100.0, 2.0);
      EXPECT_EQ(half.level, Status::WARN) << half.message;  // still filling
    }
    // 100 columns span 99 spacings: the window is full after 4.95 m (313 sweeps).
    if (speed * t > 99 * spacing + 0.2) break;
  }
  EXPECT_TRUE(checked_half);
  Status window = waitFor("Rolling window", valueIs("window fill (%)", 100.0));
  EXPECT_EQ(window.level, Status::OK);
  input = waitFor("GPR input", [](const Status& s) { return value(s, "odometry messages") > 100; });
  EXPECT_GT(value(input, "accepted"), 300.0);  // far more sweeps than columns
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "localizer_odometry_checker");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
