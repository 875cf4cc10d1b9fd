#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "edenet_localization/core/sweep.hpp"
#include "sweep_fixtures.hpp"

using edenet::SweepFault;
using edenet::validateSweep;
using edenet::testing::constantSweep;

TEST(ValidateSweep, AcceptsGroundedAndCmuShapes) {
  EXPECT_TRUE(validateSweep(constantSweep(11, 369, 1.0f)).ok());
  edenet::Sweep cmu = constantSweep(1, 201, 1.0f);
  cmu.channel_spacing_m = 0.0;
  EXPECT_TRUE(validateSweep(cmu).ok());
}

TEST(ValidateSweep, NamesEachFault) {
  edenet::Sweep s = constantSweep(11, 369, 1.0f);
  s.channels = 0;
  EXPECT_EQ(validateSweep(s).fault, SweepFault::kNoChannels);

  s = constantSweep(11, 369, 1.0f);
  s.samples = 1;
  EXPECT_EQ(validateSweep(s).fault, SweepFault::kTooFewSamples);

  s = constantSweep(11, 369, 1.0f);
  s.data.pop_back();
  const edenet::SweepCheck size = validateSweep(s);
  EXPECT_EQ(size.fault, SweepFault::kSizeMismatch);
  EXPECT_NE(size.message.find("4058"), std::string::npos) << size.message;
  EXPECT_NE(size.message.find("4059"), std::string::npos) << size.message;

  s = constantSweep(11, 369, 1.0f);
  s.data[2 * 369 + 7] = std::numeric_limits<float>::quiet_NaN();
  const edenet::SweepCheck nan = validateSweep(s);
  EXPECT_EQ(nan.fault, SweepFault::kNonFinite);
  EXPECT_NE(nan.message.find("channel 2, sample 7"), std::string::npos) << nan.message;

  s = constantSweep(11, 369, 1.0f);
  s.data[0] = std::numeric_limits<float>::infinity();
  EXPECT_EQ(validateSweep(s).fault, SweepFault::kNonFinite);

  s = constantSweep(11, 369, 1.0f);
  s.sample_interval_ns = 0.0;
  EXPECT_EQ(validateSweep(s).fault, SweepFault::kBadSampleInterval);

  // Finite but absurd intervals were accepted and reset every window (1e300) or blew up
  // the depth resampling (1e-300); the message names the field and the allowed range.
  for (double absurd : {1e300, 1e-300, 1e4, 1e-4, -1.0, std::nan("")}) {
    s = constantSweep(11, 369, 1.0f);
    s.sample_interval_ns = absurd;
    const edenet::SweepCheck check = validateSweep(s);
    EXPECT_EQ(check.fault, SweepFault::kBadSampleInterval) << absurd;
    EXPECT_NE(check.message.find("sample_interval_ns"), std::string::npos) << check.message;
  }
  for (double plausible : {0.01, 0.1, 0.8, 10.0}) {
    s = constantSweep(11, 369, 1.0f);
    s.sample_interval_ns = plausible;
    EXPECT_TRUE(validateSweep(s).ok()) << plausible;
  }

  s = constantSweep(11, 369, 1.0f);
  s.channel_spacing_m = 1e300;
  EXPECT_EQ(validateSweep(s).fault, SweepFault::kBadChannelSpacing);

  s = constantSweep(11, 369, 1.0f);
  s.channel_spacing_m = 0.0;  // eleven channels cannot sit at one place
  EXPECT_EQ(validateSweep(s).fault, SweepFault::kBadChannelSpacing);

  s = constantSweep(11, 369, 1.0f);
  s.stamp = std::nan("");
  EXPECT_EQ(validateSweep(s).fault, SweepFault::kBadStamp);
}

TEST(ValidateSweep, FaultNamesAreDistinct) {
  for (int a = 0; a < static_cast<int>(SweepFault::kCount); ++a)
    for (int b = a + 1; b < static_cast<int>(SweepFault::kCount); ++b)
      EXPECT_STRNE(edenet::faultName(static_cast<SweepFault>(a)),
                   edenet::faultName(static_cast<SweepFault>(b)));
}
