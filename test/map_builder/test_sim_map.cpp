// build_map on a short simulator bag with poses from GPS (the pose topic switched off):
// the count and spacing of entries, every entry on the simulator's ground truth within
// the GPS noise the bag states, and its UTM position equal to an independent GeographicLib
// projection (transverse Mercator about the zone's central meridian) of the bag's fixes.
#include <GeographicLib/TransverseMercator.hpp>
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/NavSatFix.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "edenet_localization/map/map_file.hpp"

namespace {

struct Sample {
  double t, x, y, yaw;
};

// Linear interpolation of a time series at t (t inside it).
Sample at(const std::vector<Sample>& v, double t) {
  auto it = std::upper_bound(v.begin(), v.end(), t, [](double a, const Sample& s) { return a < s.t; });
  if (it == v.begin() || it == v.end()) throw std::runtime_error("stamp " + std::to_string(t) + " outside the series");
  const Sample& a = *(it - 1);
  const Sample& b = *it;
  const double w = (t - a.t) / (b.t - a.t);
  return {t, a.x + w * (b.x - a.x), a.y + w * (b.y - a.y), a.yaw};
}

double angleDiff(double a, double b) { return std::fabs(std::atan2(std::sin(a - b), std::cos(a - b))); }

class SimMap : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = "/tmp/edenet_simmap_" + std::to_string(getpid());
    ASSERT_EQ(std::system(("mkdir -p " + dir_).c_str()), 0);
    const std::string bag = dir_ + "/sim.bag", map = dir_ + "/map.h5", log = dir_ + "/build.log";
    ASSERT_EQ(std::system((std::string(EDENET_GPR_SIMULATE) +
                           " --world-seed 1 --sensor grounded --condition sunny --length 40 --quiet --out " + bag)
                              .c_str()),
              0);
    const std::string src = EDENET_SOURCE_DIR;
    const int rc = std::system((std::string(EDENET_BUILD_MAP) + " --bag " + bag + " --weights " + src +
                                "/config/weights/edenet_grounded_v2.edenet --config " + src +
                                "/config/localizer.yaml --set window_spacing_m=0.05 --stride 0.5 --quiet"
                                " --pose-topic '' --index-type linear --out " + map + " > " + log + " 2>&1")
                                   .c_str());
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    log_ = text.str();
    ASSERT_EQ(rc, 0) << log_;
    map_ = edenet::readMapFile(map);

    rosbag::Bag b(bag, rosbag::bagmode::Read);
    const std::vector<std::string> topics = {"/gps/fix", "/ground_truth/pose"};
    for (const rosbag::MessageInstance& m : rosbag::View(b, rosbag::TopicQuery(topics))) {
      if (const auto f = m.instantiate<sensor_msgs::NavSatFix>()) {
        if (f->status.status < sensor_msgs::NavSatStatus::STATUS_FIX) continue;
        double x = 0.0, y = 0.0;  // zone 19: central meridian -69 deg, false easting 500 km
        GeographicLib::TransverseMercator::UTM().Forward(-69.0, f->latitude, f->longitude, x, y);
        fixes_.push_back({f->header.stamp.toSec(), x + 500000.0, y, 0.0});
        gps_sigma_ = std::sqrt(f->position_covariance[0]);
      } else if (const auto p = m.instantiate<geometry_msgs::PoseStamped>()) {
        const auto& q = p->pose.orientation;
        const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
        truth_.push_back({p->header.stamp.toSec(), p->pose.position.x, p->pose.position.y, yaw});
      }
    }
  }
  static void TearDownTestSuite() { (void)std::system(("rm -rf " + dir_).c_str()); }

  static std::string dir_, log_;
  static edenet::DescriptorMap map_;
  static std::vector<Sample> fixes_, truth_;
  static double gps_sigma_;
};
std::string SimMap::dir_, SimMap::log_;
edenet::DescriptorMap SimMap::map_;
std::vector<Sample> SimMap::fixes_, SimMap::truth_;
double SimMap::gps_sigma_ = 0.0;

}  // namespace

TEST_F(SimMap, UtmValuesEqualAnIndependentProjectionOfTheFixes) {
  ASSERT_GT(fixes_.size(), 20u);
  EXPECT_EQ(map_.meta.utm_zone, 19);
  EXPECT_TRUE(map_.meta.northern);
  ASSERT_GT(map_.size(), 0u);
  for (size_t i = 0; i < map_.size(); ++i) {
    const Sample f = at(fixes_, map_.stamp[i]);
    EXPECT_NEAR(map_.easting[i], f.x, 1e-3) << "entry " << i;
    EXPECT_NEAR(map_.northing[i], f.y, 1e-3) << "entry " << i;
  }
}

TEST_F(SimMap, EveryPoseLiesOnTheGroundTruthWithinTheGpsNoise) {
  ASSERT_GT(gps_sigma_, 0.0);
  ASSERT_LT(gps_sigma_, 0.05);  // RTK: the bag states ~1.8 cm
  double worst = 0.0;
  for (size_t i = 0; i < map_.size(); ++i) {
    const Sample t = at(truth_, map_.stamp[i]);
    worst = std::max(worst, std::hypot(map_.easting[i] - t.x, map_.northing[i] - t.y));
    EXPECT_LT(angleDiff(map_.heading[i], t.yaw), 5.0 * M_PI / 180.0) << "entry " << i;  // heading from the track
  }
  EXPECT_LT(worst, 5.0 * gps_sigma_) << "worst distance to the truth " << worst << " m";
}

TEST_F(SimMap, EntriesStartWithTheFirstFullWindowAndFollowEveryStride) {
  // Arc length of the ground truth up to each stamp.
  std::vector<double> arc(truth_.size(), 0.0);
  for (size_t k = 1; k < truth_.size(); ++k) {
    arc[k] = arc[k - 1] + std::hypot(truth_[k].x - truth_[k - 1].x, truth_[k].y - truth_[k - 1].y);
  }
  auto arcAt = [&](double t) {
    const size_t k = std::upper_bound(truth_.begin(), truth_.end(), t, [](double a, const Sample& s) { return a < s.t; }) -
                     truth_.begin();
    return arc[k - 1];
  };
  ASSERT_NE(log_.find(" 0 resets"), std::string::npos) << log_;  // one window through the run: no gaps
  const double start = arcAt(truth_.front().t + 1e-9);
  // The first window is full after L - 1 = 99 columns of 5 cm of travel.
  EXPECT_NEAR(arcAt(map_.stamp.front()) - start, 99 * 0.05, 0.3);
  for (size_t i = 1; i < map_.size(); ++i) {
    const double step = std::hypot(map_.easting[i] - map_.easting[i - 1], map_.northing[i] - map_.northing[i - 1]);
    EXPECT_GE(step, 0.5 - 1e-6) << "entry " << i;
    EXPECT_LT(step, 0.5 + 0.06) << "entry " << i;  // the first 5 cm column past the stride
  }
  const double mapped = arcAt(map_.stamp.back()) - arcAt(map_.stamp.front());
  EXPECT_GT(arcAt(truth_.back().t) - arcAt(map_.stamp.back()), -1e-6);
  EXPECT_LT(arcAt(truth_.back().t) - arcAt(map_.stamp.back()), 0.6);  // the last stride is taken
  EXPECT_GE(static_cast<double>(map_.size()), 1 + mapped / 0.56);
  EXPECT_LE(static_cast<double>(map_.size()), 1 + mapped / 0.5 + 1e-6);
  EXPECT_GT(arcAt(truth_.back().t) - start, 39.0);  // --length 40
}
