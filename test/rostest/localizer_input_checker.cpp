// Drives a running localizer (nodelet or node) over its real topics: good sweeps fill
// the window, each kind of bad sweep is rejected and counted by name on /diagnostics,
// a backwards stamp resets the window, filling resumes afterwards, silence is an error.
// The localizer runs with the shipped config and a real map and weights, so the
// same sweeps also flow through EDENet, the search and the filter without harm.
#include "localizer_fixture.hpp"

namespace {

using edenet_test::LocalizerInput;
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
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "localizer_input_checker");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
