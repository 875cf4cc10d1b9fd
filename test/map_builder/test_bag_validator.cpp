// The validation pass on bags with known faults: every count, first stamp and verdict.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "edenet_localization/offline/bag_validator.hpp"
#include "survey_writer.hpp"

using edenet::offline::BagReport;
using edenet::offline::Finding;
using edenet::offline::SurveyTopics;
using edenet::offline::ValidationOptions;
namespace sw = edenet::test::survey_writer;

namespace {

constexpr double kT0 = 1000.0;
constexpr double kRate = 126.0;

BagReport validate(const std::string& path, ValidationOptions options = {}) {
  ros::Time::init();
  return edenet::offline::validateBag(path, SurveyTopics(), options);
}

const Finding& get(const BagReport& r, const std::string& kind) {
  const Finding* f = r.find(kind);
  if (!f) throw std::runtime_error("no finding '" + kind + "' in:\n" + r.text());
  return *f;
}

}  // namespace

TEST(BagValidator, CleanGpsSurveyHasNoFindings) {
  const std::string path = sw::tempBag("clean");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int i = 0; i < 252; ++i) {
      const double t = kT0 + i / kRate;
      sw::scan(bag, t);
      if (i % 3 == 0) sw::odom(bag, t, 0.01 * i);
      if (i % 13 == 0) sw::fix(bag, t, 42.0 + 1e-7 * i, -71.0);
    }
  }
  const BagReport r = validate(path);
  EXPECT_TRUE(r.findings.size() == 1 && r.find("missing topic")) << r.text();  // the pose topic only
  EXPECT_EQ(get(r, "missing topic").detail, "/ground_truth/pose");
  EXPECT_FALSE(r.fatal());
  EXPECT_EQ(r.scans, 252u);
  EXPECT_EQ(r.odometry, 84u);
  EXPECT_EQ(r.fixes, 20u);
  EXPECT_EQ(r.usable_fixes, 20u);
  EXPECT_EQ(r.pose_source, "GPS /gps/fix");
  EXPECT_DOUBLE_EQ(r.first_scan, kT0);
  EXPECT_NEAR(r.last_scan, kT0 + 251 / kRate, 1e-6);
  EXPECT_EQ(r.firstFatal(), "");
  std::remove(path.c_str());
}

TEST(BagValidator, CountsGapsBackwardsStampsShapeChangesAndGpsOutages) {
  const std::string path = sw::tempBag("faults");
  std::vector<double> scan_t, fix_t;
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int i = 0; i < 504; ++i) {
      const double t = kT0 + i / kRate;
      const bool dropped = (i >= 126 && i < 227) || (i >= 315 && i < 403);  // 0.81 s and 0.71 s silences
      if (!dropped) {
        const uint32_t channels = i < 460 ? 11 : 8;
        const uint32_t samples = i < 430 ? 64 : 32;
        const double interval = i < 445 ? 0.1 : 0.2;
        sw::scan(bag, t, channels, samples, interval);
        scan_t.push_back(t);
      }
      if (i == 420) sw::scan(bag, t, 11, 64, 0.1, -0.5);  // recorded in order, stamped 0.5 s back
      if (i % 3 == 0) sw::pose(bag, t, 0.02 * i, 0.0);
    }
    // Fixes at 10 Hz over 4 s; no fix for fixes 10..14 (0.6 s between usable ones: not
    // an outage) and 20..34 (1.6 s: an outage).
    for (int k = 0; k < 40; ++k) {
      const double t = kT0 + 0.1 * k;
      sw::fix(bag, t, 42.0, -71.0, !((k >= 10 && k < 15) || (k >= 20 && k < 35)));
      fix_t.push_back(t);
    }
  }
  const BagReport r = validate(path);
  EXPECT_EQ(r.scans, scan_t.size() + 1);
  EXPECT_EQ(r.pose_source, "/ground_truth/pose");
  EXPECT_EQ(r.usable_fixes, 20u);

  const Finding& gap = get(r, "scan time gap");
  EXPECT_EQ(gap.count, 2u);
  EXPECT_NEAR(gap.first_stamp, kT0 + 125 / kRate, 1e-6);  // the last sweep before the silence
  EXPECT_FALSE(gap.fatal);
  EXPECT_NE(gap.detail.find("longest 0.81 s"), std::string::npos) << gap.detail;

  const Finding& back = get(r, "scan stamp backwards");
  EXPECT_EQ(back.count, 1u);
  EXPECT_NEAR(back.first_stamp, kT0 + 420 / kRate - 0.5, 1e-6);

  const Finding& samples = get(r, "sample count change");
  EXPECT_EQ(samples.count, 1u);
  EXPECT_NEAR(samples.first_stamp, kT0 + 430 / kRate, 1e-6);
  EXPECT_EQ(samples.detail, "64 -> 32 samples");
  EXPECT_FALSE(samples.fatal);
  const Finding& interval = get(r, "sample interval change");
  EXPECT_EQ(interval.count, 1u);
  EXPECT_NEAR(interval.first_stamp, kT0 + 445 / kRate, 1e-6);

  const Finding& channels = get(r, "channel count change");
  EXPECT_TRUE(channels.fatal);
  EXPECT_EQ(channels.count, 1u);
  EXPECT_NEAR(channels.first_stamp, kT0 + 460 / kRate, 1e-6);
  EXPECT_EQ(channels.detail, "11 -> 8 channels");

  const Finding& no_fix = get(r, "GPS no-fix run");
  EXPECT_EQ(no_fix.count, 2u);
  EXPECT_NEAR(no_fix.first_stamp, fix_t[10], 1e-9);
  const Finding& outage = get(r, "GPS outage");
  EXPECT_EQ(outage.count, 1u);  // fixes 19 -> 35; the last usable fix (3.9 s) is 0.09 s before the last sweep
  EXPECT_NEAR(outage.first_stamp, fix_t[19], 1e-9);
  EXPECT_NE(outage.detail.find("longest 1.60 s"), std::string::npos) << outage.detail;

  EXPECT_TRUE(r.fatal());
  const std::string first = r.firstFatal();
  EXPECT_NE(first.find("bag " + path), std::string::npos) << first;
  EXPECT_NE(first.find("channel count change"), std::string::npos) << first;
  EXPECT_NE(r.text().find("FATAL channel count change"), std::string::npos) << r.text();
  std::remove(path.c_str());
}

TEST(BagValidator, NoUsablePoseSourceIsFatalAndNamesWhatWasThere) {
  const std::string none = sw::tempBag("no_gps"), no_fix = sw::tempBag("no_fix");
  {
    rosbag::Bag a(none, rosbag::bagmode::Write), b(no_fix, rosbag::bagmode::Write);
    for (int i = 0; i < 252; ++i) {
      const double t = kT0 + i / kRate;
      sw::scan(a, t);
      sw::odom(a, t, 0.01 * i);
      sw::scan(b, t);
      if (i % 13 == 0) sw::fix(b, t, 42.0, -71.0, false);
    }
  }
  const BagReport r = validate(none);
  ASSERT_TRUE(r.fatal());
  EXPECT_EQ(get(r, "missing topic").detail, "/ground_truth/pose, /gps/fix");
  EXPECT_NE(r.firstFatal().find("no usable pose source"), std::string::npos) << r.firstFatal();
  EXPECT_NE(r.firstFatal().find("0 usable of 0 fixes on /gps/fix"), std::string::npos) << r.firstFatal();

  const BagReport q = validate(no_fix);
  ASSERT_TRUE(q.fatal());
  EXPECT_NE(q.firstFatal().find("0 usable of 20 fixes on /gps/fix (20 without a fix)"), std::string::npos)
      << q.firstFatal();
  EXPECT_EQ(get(q, "GPS no-fix run").count, 1u);
  EXPECT_EQ(get(q, "GPS outage").count, 1u);  // the whole 2 s run: no usable fix at all
  std::remove(none.c_str());
  std::remove(no_fix.c_str());
}

TEST(BagValidator, WrongTypesMissingOdometryAndAnotherArrayAreFatal) {
  const std::string path = sw::tempBag("types");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int i = 0; i < 126; ++i) {
      const double t = kT0 + i / kRate;
      sw::scan(bag, t, 8);
      if (i % 3 == 0) sw::pose(bag, t, 0.02 * i, 0.0);
    }
  }
  ValidationOptions need;
  need.need_odometry = true;
  need.expected_channels = 11;
  const BagReport r = validate(path, need);
  EXPECT_TRUE(get(r, "no odometry").fatal);
  const Finding& array = get(r, "channel count differs from the weights");
  EXPECT_TRUE(array.fatal);
  EXPECT_EQ(array.detail, "sweeps have 8 channels, the weights expect 11");
  EXPECT_EQ(r.find("no usable pose source"), nullptr);
  EXPECT_EQ(validate(path).findings.size(), 1u) << validate(path).text();  // "missing topic": fine otherwise

  {
    rosbag::Bag bag(path, rosbag::bagmode::Append);
    sw::pose(bag, kT0 + 2.0, 0.0, 0.0, "/odom");  // a PoseStamped where odometry belongs
  }
  const BagReport w = validate(path);
  const Finding& type = get(w, "wrong message type");
  EXPECT_TRUE(type.fatal);
  EXPECT_EQ(type.detail, "/odom carries geometry_msgs/PoseStamped, not nav_msgs/Odometry");
  std::remove(path.c_str());
}

TEST(BagValidator, UnreadableBagThrowsNamingIt) {
  const std::string path = sw::tempBag("garbage");
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("not a bag", f);
  std::fclose(f);
  try {
    validate(path);
    FAIL() << "no exception";
  } catch (const edenet::offline::SurveyBagError& e) {
    EXPECT_NE(std::string(e.what()).find("bag " + path), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}
