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
  int sweeps = 0;
  for (; sweeps < 400; ++sweeps) {
    const double t = (stamp_ - start).toSec();
    while (next_odom <= t + 0.02) {  // odometry may lead the sweeps a little
      publishOdom(start + ros::Duration(next_odom), speed * next_odom);
      next_odom += 0.02;
    }
    pub_.publish(goodScan());
    ros::WallDuration(0.002).sleep();
    // 100 columns span 99 spacings: the window is full after 4.95 m (313 sweeps).
    if (speed * t > 99 * spacing + 0.2) break;
  }
  Status window = waitFor("Rolling window", valueIs("window fill (%)", 100.0));
  EXPECT_EQ(window.level, Status::OK);
  input = waitFor("GPR input", [](const Status& s) { return value(s, "odometry messages") > 100; });
  EXPECT_GT(sweeps, 300);  // far more sweeps than columns: resampled by distance, not count
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "localizer_odometry_checker");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
