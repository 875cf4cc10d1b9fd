#include "edenet_localization/core/header_trace.hpp"

#include <cstring>
#include <sstream>
#include <utility>

namespace edenet {

namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// The (type, name) of each field of the message itself, in order.
std::vector<std::pair<std::string, std::string>> ownFields(const std::string& definition) {
  std::vector<std::pair<std::string, std::string>> fields;
  std::istringstream in(definition);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, 3, "===") == 0) break;  // the dependencies' definitions follow
    line = trim(line.substr(0, line.find('#')));
    if (line.empty() || line.find('=') != std::string::npos) continue;  // blank, or a constant
    std::istringstream words(line);
    std::string type, name;
    words >> type >> name;
    fields.emplace_back(type, name);
  }
  return fields;
}

// Bounds-checked little-endian reads over the message's bytes.
class Cursor {
 public:
  Cursor(const uint8_t* bytes, size_t size) : bytes_(bytes), size_(size) {}
  size_t left() const { return size_ - at_; }
  bool u32(uint32_t* v) { return take(v, sizeof *v); }
  bool take(void* dst, size_t n) {
    if (n > left()) return false;
    if (n > 0) std::memcpy(dst, bytes_ + at_, n);  // host is little-endian (x86/ARM), as ROS 1's wire
    at_ += n;
    return true;
  }

 private:
  const uint8_t* bytes_;
  size_t size_;
  size_t at_ = 0;
};

TraceResult malformed(const std::string& field, size_t need, size_t left) {
  std::ostringstream msg;
  msg << field << " needs " << need << " bytes, " << left << " left in the message";
  return {TraceFault::kMalformed, msg.str()};
}

}  // namespace

HeaderTraceShape headerTraceShape(const std::string& definition) {
  const auto fields = ownFields(definition);
  HeaderTraceShape shape;
  const bool header = !fields.empty() && (fields[0].first == "Header" || fields[0].first == "std_msgs/Header");
  const bool trace = fields.size() >= 2 && fields[1].first == "float32[]";
  if (header && trace) {
    shape.matches = true;
    shape.extra_fields = fields.size() > 2;
    return shape;
  }
  std::ostringstream why;
  why << "its fields start with";
  for (size_t i = 0; i < fields.size() && i < 2; ++i) {
    why << (i ? ", " : " ") << fields[i].first << " " << fields[i].second;
  }
  if (fields.empty()) why << " nothing";
  why << "; expected Header, then float32[]";
  shape.why = why.str();
  return shape;
}

TraceResult decodeHeaderTrace(const uint8_t* bytes, size_t size, bool extra_fields, HeaderTrace* out) {
  Cursor in(bytes, size);
  if (!in.u32(&out->seq) || !in.u32(&out->stamp_sec) || !in.u32(&out->stamp_nsec)) {
    return malformed("header (seq, stamp)", 12, size);
  }
  uint32_t n = 0;
  if (!in.u32(&n)) return malformed("header.frame_id length", 4, in.left());
  if (n > in.left()) return malformed("header.frame_id", n, in.left());
  out->frame_id.resize(n);
  in.take(&out->frame_id[0], n);
  if (!in.u32(&n)) return malformed("trace length", 4, in.left());
  const size_t trace_bytes = static_cast<size_t>(n) * sizeof(float);
  if (trace_bytes > in.left()) return malformed("trace (" + std::to_string(n) + " float32)", trace_bytes, in.left());
  out->trace.resize(n);
  in.take(out->trace.data(), trace_bytes);
  if (in.left() > 0 && !extra_fields) {
    return {TraceFault::kMalformed, std::to_string(in.left()) +
                                        " bytes after the trace, but the definition has no more fields"};
  }
  return {};
}

}  // namespace edenet
