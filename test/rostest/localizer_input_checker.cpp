// Drives a running localizer (nodelet or node) over its real topics: good sweeps fill
// the window, each kind of bad sweep is rejected and counted by name on /diagnostics,
// a backwards stamp resets the window, filling resumes afterwards, silence is an error;
// the watchdogs: a stale estimate, bad odometry, a window that cannot fill (a stationary
// vehicle) and odometry gone silent are each reported while they last; the array's
// mounting is read from tf, and a scan frame tf does not know is a warning.
// The localizer runs with the shipped config and a real map and weights, so the
// same sweeps also flow through EDENet, the search and the filter without harm.
#include "localizer_fixture.hpp"

namespace {

using edenet::test::LocalizerInput;
using Status = diagnostic_msgs::DiagnosticStatus;

TEST_F(LocalizerInput, ValidatesFillsResetsAndReportsSilence) {
  // 1. Good sweeps fill the 100-column window.
  publishGood(60);
  Status window = waitFor("Rolling window", [](const Status& s) { return value(s, "window fill (%)") == 60.0; });
  EXPECT_EQ(window.level, Status::WARN);  // still filling
  publishGood(60);
  window = waitFor("Rolling window", valueIs("window fill (%)", 100.0));
  EXPECT_EQ(window.level, Status::OK) << window.message;

  // 2. Malformed sweeps are rejected, counted by reason, and change nothing.
  edenet_localization::GprScan bad = goodScan();
  bad.data.pop_back();
  pub_.publish(bad);
  bad = goodScan();
  bad.data[17] = NAN;
  pub_.publish(bad);
  bad = goodScan();
  bad.channels = 0;
  bad.data.clear();
  pub_.publish(bad);
  Status input = waitFor("GPR input", [](const Status& s) {
    return value(s, "rejected size_mismatch") == 1 && value(s, "rejected non_finite") == 1 &&
           value(s, "rejected no_channels") == 1;
  });
  EXPECT_EQ(value(input, "rejected"), 3.0);
  EXPECT_EQ(value(input, "accepted"), 120.0);
  waitFor("Rolling window", valueIs("window fill (%)", 100.0));

  // 3. A stamp going backwards (a looped bag) resets the window; filling resumes.
  edenet_localization::GprScan back = goodScan();
  back.header.stamp -= ros::Duration(10.0);
  restartOdom(back.header.stamp);
  pub_.publish(back);
  stamp_ = back.header.stamp;
  window = waitFor("Rolling window", valueIs("resets backwards_stamp", 1.0));
  EXPECT_EQ(value(window, "window fill (%)"), 1.0);
  publishGood(99);
  window = waitFor("Rolling window", valueIs("window fill (%)", 100.0));
  EXPECT_EQ(window.level, Status::OK);

  // 4. Silence longer than input_timeout_s is an error, not a stale OK.
  input = waitFor("GPR input", [](const Status& s) { return s.level == Status::ERROR; }, 10.0);
  EXPECT_NE(input.message.find("no GprScan"), std::string::npos) << input.message;
  // ... and the last estimate is not reported as if it were current.
  Status localization = waitFor("Localization", [](const Status& s) { return s.level == Status::ERROR; });
  EXPECT_NE(localization.message.find("no input"), std::string::npos) << localization.message;
}

TEST_F(LocalizerInput, WatchdogsReportBadOdometryAStationaryVehicleAndSilentOdometry) {
  const auto isError = [](const Status& s) { return s.level == Status::ERROR; };
  // Driving again (the window refills), with one NaN and one -1e300 m odometry sample:
  // refused, counted by reason, WARN while it is recent; the window fills regardless.
  publishGood(30);
  nav_msgs::Odometry bad;
  bad.header.stamp = stamp_;
  bad.pose.pose.position.x = NAN;
  bad.pose.pose.orientation.w = 1.0;
  odom_pub_.publish(bad);
  bad.pose.pose.position.x = -1e300;
  odom_pub_.publish(bad);
  Status input = waitFor("GPR input", [](const Status& s) {
    return s.level == Status::WARN && s.message.find("odometry messages rejected") != std::string::npos;
  });
  EXPECT_EQ(value(input, "odometry rejected non_finite"), 1.0);
  EXPECT_EQ(value(input, "odometry rejected absurd_position"), 1.0);
  publishGood(120);
  waitFor("Rolling window", valueIs("window fill (%)", 100.0));
  // Recent faults only: a clean period later the input is OK again.
  publishUntil([this] { publishGood(1); }, "GPR input", [](const Status& s) { return s.level == Status::OK; },
               "Rolling window", [](const Status& s) { return s.level == Status::OK; }, 10.0);

  // A stationary vehicle: sweeps arrive, odometry stays put, so no new column and no
  // estimate. After output_timeout_s both the window and the localization are ERROR.
  stamp_ += ros::Duration(1.0);  // a gap in the stamps: the window starts over
  const double x = odomX(odom_steps_);
  const auto stationary = [this, x] {
    edenet_localization::GprScan scan = goodScan();
    publishOdom(scan.header.stamp + ros::Duration(1.0 / 126.0), x);
    pub_.publish(scan);
    ros::WallDuration(0.008).sleep();
  };
  const auto [window, localization] =
      publishUntil(stationary, "Rolling window", isError, "Localization", isError, 15.0);
  EXPECT_NE(window.message.find("window not full"), std::string::npos) << window.message;
  EXPECT_NE(localization.message.find("no estimate for"), std::string::npos) << localization.message;

  // Odometry goes silent while sweeps keep coming: ERROR after odom_timeout_s.
  const auto no_odometry = [this] {
    pub_.publish(goodScan());
    ros::WallDuration(0.008).sleep();
  };
  const auto [silent, unused] = publishUntil(no_odometry, "GPR input", isError, "GPR input", isError, 10.0);
  EXPECT_NE(silent.message.find("no usable odometry"), std::string::npos) << silent.message;
}

TEST_F(LocalizerInput, TheArrayMountingComesFromTfAndAnUnknownFrameIsAWarning) {
  const auto mounted = [](const Status& s) {
    return text(s, "array mounting") == "'gpr_array' at x 0.4 y -0.1 m, yaw 0 rad in 'base_link'";
  };
  const auto drive = [this] { publishGood(1); };
  Status input = publishUntil(drive, "GPR input", mounted, "GPR input", mounted, 15.0).first;
  EXPECT_EQ(input.message.find("no tf"), std::string::npos) << input.message;

  // Sweeps in a frame tf has never heard of: WARN naming it; the last mounting is dropped.
  frame_ = "unmounted_array";
  const auto unmounted = [](const Status& s) {
    return s.level == Status::WARN && s.message.find("no tf from base_link to the array frame unmounted_array") == 0;
  };
  input = publishUntil(drive, "GPR input", unmounted, "GPR input", unmounted, 15.0).first;
  EXPECT_NE(input.message.find("the poses are the array's"), std::string::npos) << input.message;

  // Back on the mounted frame: the warning clears.
  frame_ = "gpr_array";
  const auto cleared = [&](const Status& s) { return mounted(s) && s.message.find("no tf") == std::string::npos; };
  publishUntil(drive, "GPR input", cleared, "GPR input", cleared, 15.0);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "localizer_input_checker");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
