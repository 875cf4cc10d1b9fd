// The reverse pass of a survey (pushSurvey with SurveyDirection::reverse): what build_map
// --both-directions and export_windows --reverse feed the scan core. A small bag whose
// every sample is known: sweeps come newest first across the reader's blocks (none lost,
// none twice), stamps and distances mirrored so both increase, channels mirrored with each
// channel's own mean trace (the unit's signature) kept on it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "edenet_localization/offline/tool_common.hpp"
#include "survey_writer.hpp"

namespace {

namespace sw = edenet::test::survey_writer;

constexpr int kChannels = 3, kSamples = 4, kSweeps = 25;
constexpr double kT0 = 1000.0, kDt = 0.5;  // 12 s: three of the reader's 5 s blocks

// Channel c of sweep i: a fixed per-channel pattern (the unit) plus ground that changes.
float sample(int i, int c, int k) { return 10.0f * (c + 1) + k + 0.1f * i * (c + 2) + 0.01f * k * i; }

// The mean trace of channel c over all sweeps.
double meanOf(int c, int k) {
  double sum = 0.0;
  for (int i = 0; i < kSweeps; ++i) sum += sample(i, c, k);
  return sum / kSweeps;
}

std::string writeBag() {
  const std::string path = sw::tempBag("reverse_pass");
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  for (int i = 0; i < kSweeps; ++i) {
    const double t = kT0 + kDt * i;  // one sweep exactly on a block edge (1007 s)
    edenet_localization::GprScan m;
    m.header.stamp = ros::Time(t);
    m.header.frame_id = "gpr_array";
    m.channels = kChannels;
    m.samples = kSamples;
    m.sample_interval_ns = 0.1;
    m.channel_spacing_m = 0.075;
    for (int c = 0; c < kChannels; ++c) {
      for (int k = 0; k < kSamples; ++k) m.data.push_back(sample(i, c, k));
    }
    bag.write("/gpr/scan", ros::Time(t), m);
    sw::odom(bag, t, 0.4 * i);
    sw::pose(bag, t, 330000.0 + 0.4 * i, 4690000.0);
  }
  return path;
}

struct Pushed {
  double stamp, distance;
  std::vector<float> data;
};

std::vector<Pushed> push(const std::string& path, edenet::offline::SurveyDirection* direction) {
  const edenet::offline::SurveyBag bag(path, edenet::offline::SurveyTopics{});
  std::vector<Pushed> out;
  edenet::offline::pushSurvey(
      bag, /*distance_mode=*/true, "test", /*quiet=*/true,
      [&out](const edenet::Sweep& s, double distance) {
        out.push_back({s.stamp, distance, s.data});
        edenet::PushResult r;
        r.accepted = true;
        return r;
      },
      [](const edenet::Sweep&, const edenet::PushResult&) {}, direction);
  return out;
}

TEST(ReversePass, SweepsComeNewestFirstWithStampsAndDistancesMirrored) {
  const std::string path = writeBag();
  edenet::offline::SurveyDirection direction;
  direction.reverse = true;
  const std::vector<Pushed> pushed = push(path, &direction);
  ASSERT_EQ(pushed.size(), static_cast<size_t>(kSweeps));
  const double t_last = kT0 + kDt * (kSweeps - 1), d_last = 0.4 * (kSweeps - 1);
  EXPECT_DOUBLE_EQ(direction.mirror_stamp, 2.0 * t_last);
  EXPECT_NEAR(direction.mirror_distance, 2.0 * d_last, 1e-9);
  for (int j = 0; j < kSweeps; ++j) {
    const int i = kSweeps - 1 - j;  // the recorded sweep pushed j-th
    const double t = kT0 + kDt * i;
    EXPECT_NEAR(pushed[j].stamp, 2.0 * t_last - t, 1e-6) << j;
    EXPECT_NEAR(direction.recorded(pushed[j].stamp), t, 1e-6) << j;
    EXPECT_NEAR(pushed[j].distance, 2.0 * d_last - 0.4 * i, 1e-6) << j;
  }
  EXPECT_NEAR(direction.heading(0.3), 0.3 - M_PI, 1e-12);
  EXPECT_NEAR(direction.heading(-2.0), -2.0 + M_PI, 1e-12);
  std::remove(path.c_str());
}

TEST(ReversePass, ChannelsAreMirroredAndEachKeepsItsOwnSignature) {
  const std::string path = writeBag();
  edenet::offline::SurveyDirection direction;
  direction.reverse = true;
  const std::vector<Pushed> pushed = push(path, &direction);
  ASSERT_EQ(pushed.size(), static_cast<size_t>(kSweeps));
  for (int j = 0; j < kSweeps; ++j) {
    const int i = kSweeps - 1 - j;
    for (int c = 0; c < kChannels; ++c) {
      const int m = kChannels - 1 - c;  // the recorded channel now on c's side of the road
      for (int k = 0; k < kSamples; ++k) {
        const double expected = sample(i, m, k) - meanOf(m, k) + meanOf(c, k);
        EXPECT_NEAR(pushed[j].data[c * kSamples + k], expected, 1e-3) << "sweep " << i << " channel " << c;
      }
    }
  }
  // The forward pass is the bag as recorded.
  const std::vector<Pushed> forward = push(path, nullptr);
  ASSERT_EQ(forward.size(), static_cast<size_t>(kSweeps));
  for (int i = 0; i < kSweeps; ++i) {
    EXPECT_NEAR(forward[i].stamp, kT0 + kDt * i, 1e-6);
    EXPECT_FLOAT_EQ(forward[i].data[2 * kSamples + 1], sample(i, 2, 1));
  }
  std::remove(path.c_str());
}

}  // namespace
