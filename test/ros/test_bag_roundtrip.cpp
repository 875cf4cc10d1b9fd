// GprScan through a real rosbag file and back, bit for bit.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <ros/time.h>

#include <cstdio>
#include <string>
#include <unistd.h>

#include "edenet_localization/ros/conversions.hpp"

namespace {

edenet::Sweep patternSweep(int channels, int samples, int index) {
  edenet::Sweep s;
  s.stamp = 1700000000.0 + index / 126.0;
  s.channels = channels;
  s.samples = samples;
  s.sample_interval_ns = 0.0867;
  s.channel_spacing_m = channels > 1 ? 0.1524 : 0.0;
  s.data.resize(static_cast<size_t>(channels) * samples);
  for (size_t k = 0; k < s.data.size(); ++k) s.data[k] = static_cast<float>(index * 1000.0 + k * 0.25 - 7.0);
  return s;
}

std::string tempBagPath() {
  char name[] = "/tmp/edenet_roundtrip_XXXXXX";
  const int fd = mkstemp(name);
  close(fd);
  return std::string(name) + ".bag";
}

}  // namespace

TEST(BagRoundTrip, GprScanSurvivesWriteAndRead) {
  ros::Time::init();
  const std::string path = tempBagPath();
  const int kSweeps = 50;
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int i = 0; i < kSweeps; ++i) {
      const edenet::Sweep s = i < 25 ? patternSweep(11, 369, i) : patternSweep(1, 201, i);
      const auto msg = edenet::node::toMsg(s, "gpr_array");
      bag.write("/gpr/scan", msg->header.stamp, *msg);
    }
  }
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery("/gpr/scan"));
  ASSERT_EQ(view.size(), static_cast<uint32_t>(kSweeps));
  int i = 0;
  edenet::Sweep back;
  for (const rosbag::MessageInstance& m : view) {
    const auto msg = m.instantiate<edenet_localization::GprScan>();
    ASSERT_TRUE(msg) << "message " << i << " is not a GprScan";
    EXPECT_EQ(msg->header.frame_id, "gpr_array");
    edenet::node::fromMsg(*msg, &back);
    const edenet::Sweep sent = i < 25 ? patternSweep(11, 369, i) : patternSweep(1, 201, i);
    EXPECT_NEAR(back.stamp, sent.stamp, 1e-9);
    EXPECT_EQ(back.channels, sent.channels);
    EXPECT_EQ(back.samples, sent.samples);
    EXPECT_DOUBLE_EQ(back.sample_interval_ns, sent.sample_interval_ns);
    EXPECT_DOUBLE_EQ(back.channel_spacing_m, sent.channel_spacing_m);
    EXPECT_EQ(back.data, sent.data);
    EXPECT_TRUE(edenet::validateSweep(back).ok());
    ++i;
  }
  EXPECT_EQ(i, kSweeps);
  bag.close();
  std::remove(path.c_str());
}

TEST(Conversions, OversizedCountsAreRejectedByValidation) {
  edenet_localization::GprScan msg;
  msg.channels = 0x80000000u;  // does not fit an int
  msg.samples = 369;
  msg.sample_interval_ns = 0.1;
  msg.channel_spacing_m = 0.1;
  edenet::Sweep s;
  edenet::node::fromMsg(msg, &s);
  EXPECT_EQ(edenet::validateSweep(s).fault, edenet::SweepFault::kNoChannels);

  msg.channels = 11;
  msg.data.resize(11 * 368);  // one sample short per channel
  edenet::node::fromMsg(msg, &s);
  EXPECT_EQ(edenet::validateSweep(s).fault, edenet::SweepFault::kSizeMismatch);
}
