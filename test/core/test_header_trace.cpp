// `Header` + `float32[]` messages (e.g. GPRTrace) from their definition and wire bytes
// (core/header_trace.hpp): the shape check, the decoding, every length checked.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "edenet_localization/core/header_trace.hpp"

using edenet::HeaderTrace;
using edenet::TraceFault;

namespace {

const char* kHeaderDefinition =
    "\n================================================================================\n"
    "MSG: std_msgs/Header\nuint32 seq\ntime stamp\nstring frame_id\n";

void put32(std::vector<uint8_t>* b, uint32_t v) {
  const auto* p = reinterpret_cast<const uint8_t*>(&v);
  b->insert(b->end(), p, p + 4);
}

std::vector<uint8_t> wire(uint32_t seq, uint32_t sec, uint32_t nsec, const std::string& frame,
                          const std::vector<float>& trace) {
  std::vector<uint8_t> b;
  put32(&b, seq);
  put32(&b, sec);
  put32(&b, nsec);
  put32(&b, static_cast<uint32_t>(frame.size()));
  b.insert(b.end(), frame.begin(), frame.end());
  put32(&b, static_cast<uint32_t>(trace.size()));
  for (float f : trace) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    put32(&b, u);
  }
  return b;
}

TraceFault decodeFault(const std::vector<uint8_t>& b, bool extra = false) {
  HeaderTrace t;
  return edenet::decodeHeaderTrace(b.data(), b.size(), extra, &t).fault;
}

}  // namespace

TEST(HeaderTraceShape, HeaderThenFloatArray) {
  EXPECT_TRUE(edenet::headerTraceShape(std::string("Header header\nfloat32[] trace\n") + kHeaderDefinition).matches);
  const auto commented = edenet::headerTraceShape(
      "# One A-scan of the Noggin.\n\n  std_msgs/Header header  # stamp of the trace\nuint8 VERSION=1\n"
      "float32[]   trace\n");
  EXPECT_TRUE(commented.matches);
  EXPECT_FALSE(commented.extra_fields);
  const auto extra = edenet::headerTraceShape("Header header\nfloat32[] trace\nfloat64 x\nfloat64 y\n");
  EXPECT_TRUE(extra.matches);
  EXPECT_TRUE(extra.extra_fields);
}

TEST(HeaderTraceShape, OtherShapesAreRefusedWithWhatTheyHave) {
  // Fields in another order (the trace is not where the bytes would be read).
  const auto other = edenet::headerTraceShape("Header header\nfloat64 x\nfloat32[] trace\n");
  EXPECT_FALSE(other.matches);
  EXPECT_NE(other.why.find("float64 x"), std::string::npos) << other.why;
  EXPECT_FALSE(edenet::headerTraceShape("float32[] trace\n").matches);
  EXPECT_FALSE(edenet::headerTraceShape("Header header\nfloat64[] trace\n").matches);
  EXPECT_FALSE(edenet::headerTraceShape("Header header\nint16[] trace\n").matches);
  EXPECT_FALSE(edenet::headerTraceShape("").matches);
  // Only the message's own fields count, not those of its dependencies.
  EXPECT_FALSE(edenet::headerTraceShape(std::string("Header header\n") + kHeaderDefinition + "float32[] x\n").matches);
}

TEST(HeaderTrace, DecodesEveryField) {
  const auto b = wire(7, 1700000000, 123456789, "noggin", {0.5f, -1.25f, 3.0f});
  HeaderTrace t;
  const auto r = edenet::decodeHeaderTrace(b.data(), b.size(), false, &t);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(t.seq, 7u);
  EXPECT_EQ(t.stamp_sec, 1700000000u);
  EXPECT_EQ(t.stamp_nsec, 123456789u);
  EXPECT_EQ(t.frame_id, "noggin");
  EXPECT_EQ(t.trace, (std::vector<float>{0.5f, -1.25f, 3.0f}));
  const auto empty = wire(0, 0, 0, "", {});
  ASSERT_TRUE(edenet::decodeHeaderTrace(empty.data(), empty.size(), false, &t).ok());
  EXPECT_TRUE(t.frame_id.empty());
  EXPECT_TRUE(t.trace.empty());
}

TEST(HeaderTrace, EveryLengthIsCheckedAgainstTheBuffer) {
  const auto good = wire(1, 2, 3, "gpr", {1.0f, 2.0f});
  for (size_t cut = 0; cut < good.size(); ++cut) {  // every truncation is refused
    const std::vector<uint8_t> b(good.begin(), good.begin() + cut);
    EXPECT_EQ(decodeFault(b), TraceFault::kMalformed) << cut << " bytes";
  }
  auto long_frame = good;
  long_frame[12] = 0xff;  // frame_id length 255 + ...
  EXPECT_EQ(decodeFault(long_frame), TraceFault::kMalformed);
  auto huge_trace = wire(1, 2, 3, "gpr", {});
  huge_trace.resize(huge_trace.size() - 4);
  put32(&huge_trace, 0xffffffffu);  // 4 G floats announced, none there
  HeaderTrace t;
  const auto r = edenet::decodeHeaderTrace(huge_trace.data(), huge_trace.size(), false, &t);
  EXPECT_EQ(r.fault, TraceFault::kMalformed);
  EXPECT_NE(r.message.find("trace"), std::string::npos) << r.message;
  // Trailing bytes: only where the definition lists fields after the trace.
  auto trailing = good;
  put32(&trailing, 42);
  EXPECT_EQ(decodeFault(trailing, false), TraceFault::kMalformed);
  EXPECT_EQ(decodeFault(trailing, true), TraceFault::kNone);
}
