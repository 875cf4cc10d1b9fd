// Drivers' trace arrays as sweeps (core/trace_layout.hpp) and the adapter's parameters
// (core/trace_config.hpp): known answers for each layout, each malformed case -> its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "edenet_localization/core/flat_yaml.hpp"
#include "edenet_localization/core/trace_layout.hpp"

using edenet::Sweep;
using edenet::TraceConfig;
using edenet::TraceFault;
using edenet::TraceLayout;

namespace {

TraceConfig config(int channels, double spacing = 0.0) {
  TraceConfig c;
  c.channels = channels;
  c.sample_interval_ns = 0.1;
  c.channel_spacing_m = spacing;
  return c;
}

TraceLayout twoDims(uint32_t channels, uint32_t samples, uint32_t row_stride, uint32_t offset = 0) {
  TraceLayout l;
  l.dims = {{channels, channels * row_stride}, {samples, row_stride}};
  l.data_offset = offset;
  return l;
}

TraceFault faultOf(const std::vector<float>& v, const TraceLayout& layout, const TraceConfig& c) {
  Sweep s;
  return edenet::traceToSweep(v.data(), v.size(), layout, c, 1.0, &s).fault;
}

std::string configError(const std::string& yaml) {
  try {
    const edenet::FlatYaml y = edenet::FlatYaml::parse(yaml, "adapter.yaml");
    edenet::ParamReader p(y);
    edenet::readTraceConfig(p);
    p.rejectUnknownKeys();
  } catch (const edenet::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TraceLayout, TwoDimsAreChannelsThenSamples) {
  const std::vector<float> v = {1, 2, 3, 4, 5, 6};
  Sweep s;
  const auto r = edenet::traceToSweep(v.data(), v.size(), twoDims(2, 3, 3), config(2, 0.1), 12.5, &s);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(s.channels, 2);
  EXPECT_EQ(s.samples, 3);
  EXPECT_DOUBLE_EQ(s.stamp, 12.5);
  EXPECT_DOUBLE_EQ(s.sample_interval_ns, 0.1);
  EXPECT_DOUBLE_EQ(s.channel_spacing_m, 0.1);
  EXPECT_EQ(s.data, v);
  EXPECT_TRUE(edenet::validateSweep(s).ok());
}

TEST(TraceLayout, RowStrideAndOffsetSkipPadding) {
  // offset 2, two channels of 3 samples in rows of 4: [x x | a b c p | d e f p]
  const std::vector<float> v = {-1, -1, 1, 2, 3, -9, 4, 5, 6, -9};
  Sweep s;
  ASSERT_TRUE(edenet::traceToSweep(v.data(), v.size(), twoDims(2, 3, 4, 2), config(2, 0.1), 0.0, &s).ok());
  EXPECT_EQ(s.data, (std::vector<float>{1, 2, 3, 4, 5, 6}));
  // The last row's padding may be left out.
  const std::vector<float> short_pad(v.begin(), v.end() - 1);
  ASSERT_TRUE(
      edenet::traceToSweep(short_pad.data(), short_pad.size(), twoDims(2, 3, 4, 2), config(2, 0.1), 0, &s).ok());
  EXPECT_EQ(s.data, (std::vector<float>{1, 2, 3, 4, 5, 6}));
}

TEST(TraceLayout, ZeroStrideMeansDenseRows) {
  TraceLayout l = twoDims(2, 2, 2);
  l.dims[0].stride = l.dims[1].stride = 0;  // publishers that leave the strides unset
  const std::vector<float> v = {1, 2, 3, 4};
  Sweep s;
  ASSERT_TRUE(edenet::traceToSweep(v.data(), v.size(), l, config(2, 0.5), 0.0, &s).ok());
  EXPECT_EQ(s.data, v);
}

TEST(TraceLayout, FlatUsesTheChannelParameter) {
  const std::vector<float> v = {1, 2, 3, 4, 5, 6, 7, 8};
  Sweep s;
  ASSERT_TRUE(edenet::traceToSweep(v.data(), v.size(), TraceLayout{}, config(2, 0.2), 0.0, &s).ok());
  EXPECT_EQ(s.channels, 2);
  EXPECT_EQ(s.samples, 4);
  EXPECT_EQ(s.data, v);
  // One dim: its size counts from data_offset; values after it are ignored.
  TraceLayout one;
  one.dims = {{4, 1}};
  one.data_offset = 1;
  ASSERT_TRUE(edenet::traceToSweep(v.data(), v.size(), one, config(1), 0.0, &s).ok());
  EXPECT_EQ(s.samples, 4);
  EXPECT_EQ(s.data, (std::vector<float>{2, 3, 4, 5}));
}

TEST(TraceLayout, Int16IsScaled) {
  const std::vector<int16_t> v = {-32768, -1, 0, 1, 32767};
  TraceConfig c = config(1);
  c.scale = 0.5;
  Sweep s;
  ASSERT_TRUE(edenet::traceToSweep(v.data(), v.size(), TraceLayout{}, c, 0.0, &s).ok());
  EXPECT_EQ(s.data, (std::vector<float>{-16384.0f, -0.5f, 0.0f, 0.5f, 16383.5f}));
}

TEST(TraceLayout, EachMalformedCaseHasItsReason) {
  const std::vector<float> six = {1, 2, 3, 4, 5, 6};
  EXPECT_EQ(faultOf({}, TraceLayout{}, config(1)), TraceFault::kEmpty);
  EXPECT_EQ(faultOf(six, twoDims(0, 3, 3), config(1)), TraceFault::kEmpty);
  EXPECT_EQ(faultOf({1}, TraceLayout{}, config(1)), TraceFault::kTooFewSamples);
  EXPECT_EQ(faultOf(six, TraceLayout{}, config(6, 0.1)), TraceFault::kTooFewSamples);  // 1 sample per channel
  EXPECT_EQ(faultOf(six, TraceLayout{}, config(4, 0.1)), TraceFault::kSizeMismatch);  // 6 / 4 channels
  EXPECT_EQ(faultOf(six, twoDims(2, 4, 4), config(2, 0.1)), TraceFault::kSizeMismatch);  // needs 8
  EXPECT_EQ(faultOf(six, twoDims(2, 2, 2), config(2, 0.1)), TraceFault::kSizeMismatch);  // 2 values too many
  EXPECT_EQ(faultOf(six, twoDims(3, 2, 2), config(2, 0.1)), TraceFault::kChannelMismatch);
  EXPECT_EQ(faultOf(six, twoDims(2, 3, 2), config(2, 0.1)), TraceFault::kBadLayout);  // rows overlap
  TraceLayout three = twoDims(1, 6, 6);
  three.dims.push_back({1, 1});
  EXPECT_EQ(faultOf(six, three, config(1)), TraceFault::kBadLayout);
  TraceLayout past;
  past.data_offset = 7;
  EXPECT_EQ(faultOf(six, past, config(1)), TraceFault::kSizeMismatch);
  TraceLayout long_dim;
  long_dim.dims = {{7, 1}};
  EXPECT_EQ(faultOf(six, long_dim, config(1)), TraceFault::kSizeMismatch);
  TraceConfig fixed = config(1);
  fixed.samples = 5;
  EXPECT_EQ(faultOf(six, TraceLayout{}, fixed), TraceFault::kSizeMismatch);  // not the configured length
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    std::vector<float> v = six;
    v[4] = bad;
    Sweep s;
    const auto r = edenet::traceToSweep(v.data(), v.size(), twoDims(2, 3, 3), config(2, 0.1), 0.0, &s);
    EXPECT_EQ(r.fault, TraceFault::kNonFinite);
    EXPECT_NE(r.message.find("channel 1, sample 1"), std::string::npos) << r.message;
  }
  TraceConfig huge = config(1);
  huge.scale = 1e300;  // finite values that overflow float once scaled
  EXPECT_EQ(faultOf(six, TraceLayout{}, huge), TraceFault::kNonFinite);
}

TEST(TraceLayout, FaultNamesAreDistinct) {
  std::set<std::string> names;
  for (int f = 0; f < static_cast<int>(TraceFault::kCount); ++f) {
    names.insert(edenet::traceFaultName(static_cast<TraceFault>(f)));
  }
  EXPECT_EQ(names.size(), static_cast<size_t>(TraceFault::kCount));
  EXPECT_EQ(names.count("unknown"), 0u);
}

TEST(TraceConfig, SampleIntervalIsRequiredAndEveryValueChecked) {
  EXPECT_NE(configError("channels: 1").find("sample_interval_ns is required"), std::string::npos);
  EXPECT_EQ(configError("sample_interval_ns: 0.1"), "");
  EXPECT_NE(configError("sample_interval_ns: 0").find("sample_interval_ns"), std::string::npos);
  EXPECT_NE(configError("sample_interval_ns: 0.1\nchannels: 0").find("channels"), std::string::npos);
  EXPECT_NE(configError("sample_interval_ns: 0.1\nchannels: 4").find("channel_spacing_m = 0 with channels = 4"),
            std::string::npos);
  EXPECT_EQ(configError("sample_interval_ns: 0.1\nchannels: 4\nchannel_spacing_m: 0.075"), "");
  EXPECT_NE(configError("sample_interval_ns: 0.1\nchannel_spacing_m: -1").find("channel_spacing_m"), std::string::npos);
  EXPECT_NE(configError("sample_interval_ns: 0.1\nscale: 0").find("scale"), std::string::npos);
  EXPECT_NE(configError("sample_interval_ns: 0.1\nsamples: 1").find("samples"), std::string::npos);
  EXPECT_NE(configError("sample_interval_ns: 0.1\nframe_id: ''").find("frame_id"), std::string::npos);
  EXPECT_NE(configError("sample_interval_ns: 0.1\nchanels: 2").find("chanels"), std::string::npos);
  // The mounting: only with a base frame, never onto the array frame itself, yaw in [-pi, pi].
  EXPECT_NE(configError("sample_interval_ns: 0.1\nmount_x: 0.5").find("base_frame"), std::string::npos);
  EXPECT_NE(configError("sample_interval_ns: 0.1\nbase_frame: gpr_array").find("the array frame itself"),
            std::string::npos);
  EXPECT_NE(configError("sample_interval_ns: 0.1\nbase_frame: base_link\nmount_yaw: 4").find("mount_yaw"),
            std::string::npos);
  EXPECT_EQ(configError("sample_interval_ns: 0.1\nbase_frame: base_link\nmount_x: -1.2\nmount_y: 0.3"), "");
  const edenet::FlatYaml y = edenet::FlatYaml::parse("sample_interval_ns: 0.1", "adapter.yaml");
  edenet::ParamReader p(y);
  const TraceConfig c = edenet::readTraceConfig(p);
  EXPECT_EQ(c.channels, 1);
  EXPECT_EQ(c.samples, 0);
  EXPECT_DOUBLE_EQ(c.scale, 1.0);
  EXPECT_EQ(c.frame_id, "gpr_array");
}
