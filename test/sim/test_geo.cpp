// UTM / lat-lon known answers and polyline geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "edenet_localization/geo/polyline.hpp"
#include "edenet_localization/geo/utm.hpp"

using namespace edenet::geo;

TEST(Utm, CentralMeridianKnownAnswers) {
  // On zone 19's central meridian (69 W): easting 500 km; at the equator northing 0.
  Utm u = toUtm({0.0, -69.0});
  EXPECT_EQ(u.zone, 19);
  EXPECT_TRUE(u.north);
  EXPECT_NEAR(u.easting, 500000.0, 1e-6);
  EXPECT_NEAR(u.northing, 0.0, 1e-6);
  // At 45 N the northing is k0 x the WGS84 meridian arc, 0.9996 x 4 984 944.378 m.
  u = toUtm({45.0, -69.0});
  EXPECT_NEAR(u.northing, 0.9996 * 4984944.378, 0.01);
}

TEST(Utm, RoundTripAndForcedZone) {
  const LatLon mit{42.3601, -71.0942};
  EXPECT_EQ(standardZone(mit), 19);
  const Utm u = toUtm(mit);
  const LatLon back = toLatLon(u);
  EXPECT_NEAR(back.lat_deg, mit.lat_deg, 1e-9);
  EXPECT_NEAR(back.lon_deg, mit.lon_deg, 1e-9);
  // Forcing the neighbouring zone gives another easting for the same place, same round trip.
  const Utm u18 = toUtm(mit, 18);
  EXPECT_EQ(u18.zone, 18);
  EXPECT_GT(std::fabs(u18.easting - u.easting), 100000.0);
  EXPECT_NEAR(toLatLon(u18).lon_deg, mit.lon_deg, 1e-9);
}

TEST(Polyline, ArcLengthPoseAndProjection) {
  const Polyline p({{0, 0}, {10, 0}, {10, 10}});
  EXPECT_DOUBLE_EQ(p.length(), 20.0);
  LinePose a = p.at(5.0);
  EXPECT_NEAR(a.p.x, 5.0, 1e-12);
  EXPECT_NEAR(a.heading, 0.0, 1e-12);
  a = p.at(15.0);
  EXPECT_NEAR(a.p.y, 5.0, 1e-12);
  EXPECT_NEAR(a.heading, M_PI / 2, 1e-12);
  // Left of travel is +y on the first leg, -x on the second.
  const Point2 q = p.toWorld(15.0, 2.0);
  EXPECT_NEAR(q.x, 8.0, 1e-12);
  double s, l;
  p.project(q, &s, &l);
  EXPECT_NEAR(s, 15.0, 1e-12);
  EXPECT_NEAR(l, 2.0, 1e-12);
  p.project({3.0, -1.5}, &s, &l);
  EXPECT_NEAR(s, 3.0, 1e-12);
  EXPECT_NEAR(l, -1.5, 1e-12);
}
