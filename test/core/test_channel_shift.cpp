// Moving a column across the array's channels (the localizer's channel shift search) and
// the list a user configures: known answers, edge channels held, depth untouched, and every
// malformed list named.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "edenet_localization/core/channel_shift.hpp"

using edenet::parseChannelShifts;
using edenet::shiftChannels;

namespace {

// Four channels of 3 bins: channel c, bin d holds 10 c + d.
std::vector<float> column() {
  std::vector<float> c(12);
  for (int ch = 0; ch < 4; ++ch) {
    for (int d = 0; d < 3; ++d) c[ch * 3 + d] = static_cast<float>(10 * ch + d);
  }
  return c;
}

std::vector<int> channelsOf(int shift) {
  const std::vector<float> in = column();
  std::vector<float> out(in.size(), -1.0f);
  shiftChannels(in.data(), 4, 3, shift, out.data());
  std::vector<int> source;
  for (int ch = 0; ch < 4; ++ch) {
    for (int d = 0; d < 3; ++d) EXPECT_EQ(static_cast<int>(out[ch * 3 + d]) % 10, d) << "depth moved";
    source.push_back(static_cast<int>(out[ch * 3]) / 10);
  }
  return source;
}

std::string refusal(const std::string& text) {
  try {
    parseChannelShifts(text, 3);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ChannelShift, ChannelCReadsChannelCMinusTheShiftAndHoldsTheEdges) {
  EXPECT_EQ(channelsOf(0), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(channelsOf(1), (std::vector<int>{0, 0, 1, 2}));
  EXPECT_EQ(channelsOf(2), (std::vector<int>{0, 0, 0, 1}));
  EXPECT_EQ(channelsOf(-1), (std::vector<int>{1, 2, 3, 3}));
  EXPECT_EQ(channelsOf(-5), (std::vector<int>{3, 3, 3, 3}));
}

TEST(ChannelShifts, ParsesSpacesAndCommasInOrderAndAnEmptyListIsNone) {
  EXPECT_EQ(parseChannelShifts("1 -1", 3), (std::vector<int>{1, -1}));
  EXPECT_EQ(parseChannelShifts(" 2,-2, 1 ", 3), (std::vector<int>{2, -2, 1}));
  EXPECT_TRUE(parseChannelShifts("", 3).empty());
  EXPECT_TRUE(parseChannelShifts("  ", 3).empty());
}

TEST(ChannelShifts, EveryMalformedListIsRefusedByItsFault) {
  EXPECT_NE(refusal("1 x").find("'x' is not a whole number"), std::string::npos);
  EXPECT_NE(refusal("0.5").find("'0.5' is not a whole number"), std::string::npos);
  EXPECT_NE(refusal("1 0").find("0 is the window as it is"), std::string::npos);
  EXPECT_NE(refusal("4").find("beyond +-3"), std::string::npos);
  EXPECT_NE(refusal("1 -1 1").find("1 is listed twice"), std::string::npos);
}
