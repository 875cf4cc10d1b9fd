// A GPS run across the UTM zone 18/19 boundary (longitude -72 deg): every fix lands in the
// map's one zone, equal to an independent projection (GeographicLib's transverse Mercator
// about the zone's central meridian, not the UTMUPS path SurveyBag takes), with no jump at
// the boundary, and the fixes outside the zone are counted.
#include <GeographicLib/TransverseMercator.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "edenet_localization/offline/survey_bag.hpp"
#include "survey_writer.hpp"

namespace sw = edenet::test::survey_writer;
using edenet::offline::SurveyBag;
using edenet::offline::UtmZone;

namespace {

constexpr int kFixes = 400;
constexpr double kT0 = 1000.0;

// Driving west along 42 deg N at 10 Hz, 1e-5 deg (0.83 m) per fix; no fix exactly on -72.
double lonOf(int k) { return -71.998005 - 1e-5 * k; }
double latOf(int k) { return 42.0 + 2e-7 * k; }

// Independent UTM: transverse Mercator (k0 = 0.9996) about 6 * zone - 183 deg.
void independentUtm(int zone, bool north, double lat, double lon, double* e, double* n) {
  double x = 0.0, y = 0.0;
  GeographicLib::TransverseMercator::UTM().Forward(6.0 * zone - 183.0, lat, lon, x, y);
  *e = x + 500000.0;
  *n = north ? y : y + 10000000.0;
}

int standardZoneHere(double lon) { return static_cast<int>(std::floor((lon + 180.0) / 6.0)) + 1; }

class ZoneCrossing : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ros::Time::init();
    path_ = sw::tempBag("zone_crossing");
    rosbag::Bag bag(path_, rosbag::bagmode::Write);
    for (int i = 0; i < 5; ++i) sw::scan(bag, kT0 + i);
    for (int k = 0; k < kFixes; ++k) sw::fix(bag, kT0 + 0.1 * k, latOf(k), lonOf(k));
  }
  static void TearDownTestSuite() { std::remove(path_.c_str()); }

  // Every fix's pose against the independent projection; returns the fixes outside `zone`.
  static size_t checkAgainstIndependent(const SurveyBag& bag, int zone, bool north) {
    size_t outside = 0;
    double last_e = 0.0;
    for (int k = 0; k < kFixes; ++k) {
      edenet::PlanarPose p;
      EXPECT_TRUE(bag.poseAt(kT0 + 0.1 * k, &p)) << k;
      double e = 0.0, n = 0.0;
      independentUtm(zone, north, latOf(k), lonOf(k), &e, &n);
      EXPECT_NEAR(p.x, e, 1e-3) << "fix " << k << " lon " << lonOf(k);
      EXPECT_NEAR(p.y, n, 1e-3) << "fix " << k << " lon " << lonOf(k);
      // One metric frame: each step is the same ~0.83 m west, across the boundary too.
      if (k > 0) {
        EXPECT_NEAR(last_e - p.x, 0.83, 0.02) << "fix " << k;
      }
      last_e = p.x;
      if (standardZoneHere(lonOf(k)) != zone || !north) ++outside;
    }
    return outside;
  }

  static std::string path_;
};
std::string ZoneCrossing::path_;

}  // namespace

TEST_F(ZoneCrossing, FirstFixFixesTheZoneAndTheRestFollowIt) {
  const SurveyBag bag(path_, edenet::offline::SurveyTopics());
  EXPECT_EQ(bag.utmZone(), 19);  // the first fix is east of -72
  EXPECT_TRUE(bag.utmNorth());
  const size_t outside = checkAgainstIndependent(bag, 19, true);
  EXPECT_EQ(outside, 200u);  // k = 200..399 lie west of -72 deg
  EXPECT_EQ(bag.fixesOutsideZone(), outside);
  EXPECT_EQ(bag.poseFrame(), "utm_19N");
}

TEST_F(ZoneCrossing, TheMapsZoneIsForcedOnTheBag) {
  const SurveyBag bag(path_, edenet::offline::SurveyTopics(), UtmZone{18, true});
  EXPECT_EQ(bag.utmZone(), 18);
  const size_t outside = checkAgainstIndependent(bag, 18, true);
  EXPECT_EQ(outside, 200u);  // k = 0..199 lie east of -72 deg
  EXPECT_EQ(bag.fixesOutsideZone(), outside);
}

TEST_F(ZoneCrossing, ForcedHemisphereMovesOnlyTheFalseNorthing) {
  const SurveyBag bag(path_, edenet::offline::SurveyTopics(), UtmZone{19, false});
  EXPECT_FALSE(bag.utmNorth());
  EXPECT_EQ(checkAgainstIndependent(bag, 19, false), static_cast<size_t>(kFixes));
  EXPECT_EQ(bag.fixesOutsideZone(), static_cast<size_t>(kFixes));
}

TEST_F(ZoneCrossing, AZoneTooFarAwayIsRefusedNamingIt) {
  try {
    SurveyBag bag(path_, edenet::offline::SurveyTopics(), UtmZone{30, true});
    FAIL() << "no exception";
  } catch (const edenet::offline::SurveyBagError& e) {
    EXPECT_NE(std::string(e.what()).find("too far outside UTM zone 30"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path_), std::string::npos) << e.what();
  }
}

// Sparse positions (a push-cart survey with a fix per trace, ~16 s apart): a sweep stamped
// exactly at a fix gets it, one between two fixes farther apart than the gap limit gets none.
TEST(SurveyBagPoses, ExactStampIgnoresTheGapLimitInterpolationDoesNot) {
  ros::Time::init();
  const std::string path = sw::tempBag("sparse_poses");
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int i = 0; i < 3; ++i) sw::scan(bag, kT0 + 16.0 * i);
    for (int i = 0; i < 3; ++i) sw::pose(bag, kT0 + 16.0 * i, 10.0 * i, 1.0);
  }
  const SurveyBag bag(path, edenet::offline::SurveyTopics(), UtmZone{19, true});
  edenet::PlanarPose p;
  ASSERT_TRUE(bag.poseAt(kT0 + 16.0, &p));
  EXPECT_DOUBLE_EQ(p.x, 10.0);
  EXPECT_DOUBLE_EQ(p.y, 1.0);
  EXPECT_TRUE(bag.poseAt(kT0, &p));
  EXPECT_TRUE(bag.poseAt(kT0 + 32.0, &p));
  EXPECT_DOUBLE_EQ(p.x, 20.0);
  EXPECT_FALSE(bag.poseAt(kT0 + 8.0, &p));          // 16 s between the fixes > 1 s
  EXPECT_TRUE(bag.poseAt(kT0 + 8.0, &p, 20.0));     // unless the caller allows it
  EXPECT_DOUBLE_EQ(p.x, 5.0);
  std::remove(path.c_str());
}
