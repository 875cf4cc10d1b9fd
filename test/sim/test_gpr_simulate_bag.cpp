// The gpr_simulate tool end to end: same flags give byte-identical bags, another seed
// differs, and the bag holds the documented topics, types, frames and rates.
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/NavSatFix.h>
#include <std_msgs/String.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

#include "edenet_localization/GprScan.h"

namespace {

std::string tmpDir() {
  char name[] = "/tmp/edenet_simbag_XXXXXX";
  return mkdtemp(name);
}

int simulate(const std::string& out, const std::string& extra) {
  const std::string cmd = std::string(GPR_SIMULATE_EXE) + " --quiet --route-length 600 --start 100 --length 25 --out " +
                          out + " " + extra;
  return std::system(cmd.c_str());
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

}  // namespace

TEST(GprSimulate, SameFlagsSameBytesOtherSeedOtherBytes) {
  const std::string dir = tmpDir();
  ASSERT_EQ(simulate(dir + "/a.bag", "--world-seed 5 --run-seed 2 --condition rainy"), 0);
  ASSERT_EQ(simulate(dir + "/b.bag", "--world-seed 5 --run-seed 2 --condition rainy"), 0);
  ASSERT_EQ(simulate(dir + "/c.bag", "--world-seed 6 --run-seed 2 --condition rainy"), 0);
  const std::string a = slurp(dir + "/a.bag"), b = slurp(dir + "/b.bag"), c = slurp(dir + "/c.bag");
  EXPECT_GT(a.size(), 1000000u);
  EXPECT_TRUE(a == b) << "same flags, different bytes";
  EXPECT_FALSE(a == c) << "different world seed, same bytes";
  for (const char* f : {"/a.bag", "/b.bag", "/c.bag"}) std::remove((dir + f).c_str());
  EXPECT_EQ(rmdir(dir.c_str()), 0) << "a temporary file was left behind";
}

TEST(GprSimulate, BagHoldsTheDocumentedTopicsFramesAndRates) {
  const std::string dir = tmpDir(), path = dir + "/run.bag";
  ASSERT_EQ(simulate(path, "--world-seed 1 --speed 5"), 0);
  EXPECT_NE(simulate(dir + "/bad.bag", "--sensor nosuch 2>/dev/null"), 0);
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  int scans = 0, truths = 0, fixes = 0, odoms = 0, infos = 0;
  double t0 = 1e300, t1 = 0;
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
    const double t = m.getTime().toSec();
    t0 = std::min(t0, t), t1 = std::max(t1, t);
    if (auto s = m.instantiate<edenet_localization::GprScan>()) {
      ++scans;
      ASSERT_EQ(m.getTopic(), "/gpr/scan");
      ASSERT_EQ(s->channels, 11u);
      ASSERT_EQ(s->samples, 369u);
      ASSERT_EQ(s->data.size(), 11u * 369u);
      ASSERT_EQ(s->header.stamp, m.getTime());
    } else if (auto p = m.instantiate<geometry_msgs::PoseStamped>()) {
      ++truths;
      ASSERT_EQ(m.getTopic(), "/ground_truth/pose");
      ASSERT_EQ(p->header.frame_id, "utm");
      ASSERT_GT(p->pose.position.x, 100000.0);  // UTM easting, not a local frame
    } else if (auto f = m.instantiate<sensor_msgs::NavSatFix>()) {
      ++fixes;
      ASSERT_EQ(m.getTopic(), "/gps/fix");
      ASSERT_NEAR(f->latitude, 42.36, 0.5);
    } else if (m.instantiate<nav_msgs::Odometry>()) {
      ++odoms;
      ASSERT_EQ(m.getTopic(), "/odom");
    } else if (auto i = m.instantiate<std_msgs::String>()) {
      ++infos;
      EXPECT_NE(i->data.find("utm_zone: 19"), std::string::npos);
    }
  }
  const double duration = t1 - t0;
  EXPECT_NEAR(duration, 25.0 / 5.0, 1.5);            // 25 m at ~5 m/s
  EXPECT_NEAR(truths / duration, 126.0, 3.0);          // every trigger has a true pose
  EXPECT_GT(scans, 0.97 * truths);                     // a few may be dropped
  EXPECT_NEAR(fixes / duration, 10.0, 0.5);
  EXPECT_NEAR(odoms / duration, 50.0, 1.5);
  EXPECT_EQ(infos, 1);
  bag.close();
  std::remove(path.c_str());
  rmdir(dir.c_str());
}
