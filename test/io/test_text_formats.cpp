// Text pieces shared by the readers: key/value headers, numeric tables, NMEA GGA, the
// calendar, and track interpolation — with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "edenet_localization/io/civil_time.hpp"
#include "edenet_localization/io/import_error.hpp"
#include "edenet_localization/io/nmea.hpp"
#include "edenet_localization/io/text_table.hpp"
#include "edenet_localization/io/track.hpp"

using namespace edenet::io;

TEST(CivilTime, KnownEpochs) {
  double t = 0.0;
  // Python: datetime(..., tzinfo=timezone.utc).timestamp()
  ASSERT_TRUE(civilToEpoch(2017, 3, 21, 0, 36, 46.0, &t));
  EXPECT_DOUBLE_EQ(t, 1490056606.0);
  ASSERT_TRUE(civilToEpoch(2000, 2, 29, 12, 0, 0.0, &t));
  EXPECT_DOUBLE_EQ(t, 951825600.0);
  ASSERT_TRUE(civilToEpoch(1970, 1, 1, 0, 0, 0.0, &t));
  EXPECT_DOUBLE_EQ(t, 0.0);
  EXPECT_FALSE(civilToEpoch(2017, 13, 1, 0, 0, 0.0, &t));
  EXPECT_FALSE(civilToEpoch(1980, 0, 0, 0, 0, 0.0, &t));  // an all-zero DZT date field
}

TEST(KeyValues, HdAndRadStyles) {
  const auto hd = parseKeyValues("1234\nNUMBER OF TRACES   = 531 \nposition units = ft\n", '=');
  EXPECT_EQ(hd.at("NUMBER OF TRACES"), "531");
  EXPECT_EQ(hd.at("POSITION UNITS"), "ft");
  EXPECT_EQ(hd.at("#1"), "1234");
  const auto rad = parseKeyValues("SAMPLES:512\r\nTIME INTERVAL: 0.100000\n", ':');
  EXPECT_DOUBLE_EQ(requireNumber(rad, "SAMPLES", "x.rad"), 512.0);
  EXPECT_DOUBLE_EQ(requireNumber(rad, "TIME INTERVAL", "x.rad"), 0.1);
  EXPECT_THROW(requireNumber(rad, "FREQUENCY", "x.rad"), ImportError);
}

TEST(NumericTable, HeaderSeparatorsAndFaults) {
  const NumericTable t = parseNumericTable("E\tN\tZ\n1\t2\t3\n\n4, 5, 6\n", "t.txt", 3);
  EXPECT_TRUE(t.had_header);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1], (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(t.line_numbers[1], 4);
  try {
    parseNumericTable("1 2 3\n4 5\n", "t.txt", 3);
    FAIL();
  } catch (const ImportError& e) {
    EXPECT_EQ(e.field(), "line 2");
  }
  EXPECT_THROW(parseNumericTable("1 2 3\n4 x 6\n", "t.txt", 3), ImportError);
  EXPECT_THROW(parseNumericTable("1 2 3\n1 nan 3\n", "t.txt", 3), ImportError);  // finite only
  EXPECT_THROW(parseNumber("1e999", "f", "k"), ImportError);
}

TEST(Nmea, GgaKnownAnswerAndChecksum) {
  // A line of ../shared/data/real/dlilien_ImpDAR/test_gssi.DZG (checksum 46 is correct).
  const GgaFix fix = parseGga("$GPGGA,000320,4739.2552,N,12218.5815,W,0,00,,,M,,M,,*46", "f.DZG", 2);
  EXPECT_DOUBLE_EQ(fix.utc_seconds_of_day, 200.0);
  EXPECT_DOUBLE_EQ(fix.latitude_deg, 47.0 + 39.2552 / 60.0);
  EXPECT_DOUBLE_EQ(fix.longitude_deg, -(122.0 + 18.5815 / 60.0));
  EXPECT_TRUE(std::isnan(fix.altitude_m));
  EXPECT_EQ(fix.quality, 0);
  EXPECT_EQ(fixStatusFromGgaQuality(0), kFixNone);
  EXPECT_EQ(fixStatusFromGgaQuality(4), kFixGbas);
  EXPECT_THROW(parseGga("$GPGGA,000320,4739.2552,N,12218.5815,W,0,00,,,M,,M,,*47", "f", 1), ImportError);
  EXPECT_THROW(parseGga("$GPGGA,000320,4799.0000,N,12218.5815,W,0,00,,,M,,M,,", "f", 1), ImportError);  // 99 min
  EXPECT_THROW(parseGga("$GPGGA,000320,4739.2552,X,12218.5815,W,0,00,,,M,,M,,", "f", 1), ImportError);
  EXPECT_THROW(parseGga("$GPGGA,000320,4739.2552", "f", 1), ImportError);
}

TEST(Track, InterpolatesInsideNeverOutside) {
  std::vector<TrackPoint> track(2);
  track[0].key = 10.0, track[0].xyz = {0.0, 0.0, 0.0};
  track[1].key = 20.0, track[1].xyz = {10.0, -4.0, 2.0}, track[1].fix_status = kFixNone;
  const TracePosition mid = interpolateTrack(track, 12.5);
  ASSERT_TRUE(mid.valid);
  EXPECT_DOUBLE_EQ(mid.x, 2.5);
  EXPECT_DOUBLE_EQ(mid.y, -1.0);
  EXPECT_DOUBLE_EQ(mid.z, 0.5);
  EXPECT_EQ(mid.fix_status, kFixNone);  // the weaker neighbour
  EXPECT_TRUE(interpolateTrack(track, 20.0).valid);
  EXPECT_FALSE(interpolateTrack(track, 9.999).valid);
  EXPECT_FALSE(interpolateTrack(track, 20.001).valid);
  EXPECT_FALSE(interpolateTrack(track, std::nan("")).valid);
  std::vector<TracePosition> p(3);
  for (int i = 0; i < 3; ++i) p[i].valid = true, p[i].x = 0.0, p[i].y = i;  // due north
  fillHeadings(PositionKind::kLocal, &p);
  EXPECT_DOUBLE_EQ(p[1].yaw, M_PI / 2.0);
}
