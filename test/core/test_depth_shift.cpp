// Moving a column along depth (the localizer's depth shift search) and the list of shifts
// a user configures: known answers on ramps, edges held, channels independent, and every
// malformed list named.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "edenet_localization/core/depth_shift.hpp"

using edenet::parseDepthShifts;
using edenet::shiftDepth;

namespace {

// Two channels of 6 bins: channel 0 the ramp d, channel 1 the ramp 10 + 2 d.
std::vector<float> ramps() {
  std::vector<float> c(12);
  for (int d = 0; d < 6; ++d) {
    c[d] = static_cast<float>(d);
    c[6 + d] = static_cast<float>(10 + 2 * d);
  }
  return c;
}

std::vector<float> shifted(double bins) {
  const std::vector<float> in = ramps();
  std::vector<float> out(in.size(), -1.0f);
  shiftDepth(in.data(), 2, 6, bins, out.data());
  return out;
}

}  // namespace

TEST(DepthShift, ZeroIsTheColumnItself) { EXPECT_EQ(shifted(0.0), ramps()); }

TEST(DepthShift, APositiveShiftMovesEchoesLaterAndHoldsTheTopValue) {
  // out[d] = in[d - 1.5]: channel 0 reads 0, 0, 0.5, 1.5, 2.5, 3.5 (bins before the top hold in[0]).
  const std::vector<float> out = shifted(1.5);
  const std::vector<float> want0 = {0.0f, 0.0f, 0.5f, 1.5f, 2.5f, 3.5f};
  const std::vector<float> want1 = {10.0f, 10.0f, 11.0f, 13.0f, 15.0f, 17.0f};
  for (int d = 0; d < 6; ++d) {
    EXPECT_FLOAT_EQ(out[d], want0[d]) << "channel 0 bin " << d;
    EXPECT_FLOAT_EQ(out[6 + d], want1[d]) << "channel 1 bin " << d;
  }
}

TEST(DepthShift, ANegativeShiftMovesEchoesEarlierAndHoldsTheBottomValue) {
  const std::vector<float> out = shifted(-2.0);
  const std::vector<float> want0 = {2.0f, 3.0f, 4.0f, 5.0f, 5.0f, 5.0f};
  for (int d = 0; d < 6; ++d) EXPECT_FLOAT_EQ(out[d], want0[d]) << "bin " << d;
  EXPECT_FLOAT_EQ(out[6], 14.0f);
  EXPECT_FLOAT_EQ(out[11], 20.0f);
}

TEST(DepthShifts, ParsesSpacesAndCommasInOrder) {
  EXPECT_EQ(parseDepthShifts("0 -1 0.5", 8.0), (std::vector<double>{0.0, -1.0, 0.5}));
  EXPECT_EQ(parseDepthShifts(" 0, -1,0.5 ", 8.0), (std::vector<double>{0.0, -1.0, 0.5}));
  EXPECT_EQ(parseDepthShifts("-8", 8.0), (std::vector<double>{-8.0}));
}

TEST(DepthShifts, NamesEveryMalformedList) {
  const auto error = [](const std::string& text) -> std::string {
    try {
      parseDepthShifts(text, 8.0);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error("").find("no shift"), std::string::npos);
  EXPECT_NE(error("0 one").find("'one' is not a number"), std::string::npos);
  EXPECT_NE(error("0 1x").find("'1x' is not a number"), std::string::npos);
  EXPECT_NE(error("nan").find("not finite"), std::string::npos);
  EXPECT_NE(error("0 9").find("9 ns is beyond +-8 ns"), std::string::npos);
  EXPECT_NE(error("0 1 1").find("1 ns is listed twice"), std::string::npos);
}
