#include "edenet_localization/io/npy.hpp"

#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>

namespace edenet::io {

namespace {
constexpr char kMagic[] = "\x93NUMPY";

// The header dict {'descr': '<f4', 'fortran_order': False, 'shape': (3, 4), } as key ->
// value text. Parsed in order, not searched: numpy takes the last of a repeated key, a
// substring search the first, so a repeated (or unknown) key is refused outright.
std::map<std::string, std::string> parseDict(const ByteBuffer& b, const std::string& header) {
  std::map<std::string, std::string> dict;
  size_t p = header.find('{');
  if (p == std::string::npos || header.find('}') == std::string::npos) b.fail("npy header", "is not a dictionary");
  const auto skip = [&]() {
    while (p < header.size() && (header[p] == ' ' || header[p] == ',')) ++p;
  };
  ++p;
  for (skip(); p < header.size() && header[p] != '}'; skip()) {
    if (header[p] != '\'') b.fail("npy header", "a key is not a quoted string");
    const size_t key_end = header.find('\'', p + 1);
    if (key_end == std::string::npos) b.fail("npy header", "a key is not closed");
    const std::string key = header.substr(p + 1, key_end - p - 1), field = "npy header '" + key + "'";
    if (key != "descr" && key != "fortran_order" && key != "shape") b.fail(field, "is not a key of the .npy format");
    p = header.find_first_not_of(' ', key_end + 1);
    if (p == std::string::npos || header[p] != ':') b.fail(field, "has no value");
    p = header.find_first_not_of(' ', p + 1);
    if (p == std::string::npos) b.fail(field, "has no value");
    const char open = header[p];
    size_t value_begin = p, value_end = 0;
    if (open == '\'' || open == '(') {
      const size_t close = header.find(open == '(' ? ')' : '\'', p + 1);
      if (close == std::string::npos) b.fail(field, "is not closed");
      value_begin = p + 1, value_end = close, p = close + 1;
    } else {
      value_end = header.find_first_of(",}", p);
      if (value_end == std::string::npos) b.fail(field, "is not terminated");
      p = value_end;
    }
    std::string value = header.substr(value_begin, value_end - value_begin);
    if (open != '\'' && open != '(') value = value.substr(0, value.find_last_not_of(' ') + 1);
    if (!dict.emplace(key, value).second) b.fail(field, "appears twice (numpy would take the last one)");
  }
  if (p >= header.size()) b.fail("npy header", "the dictionary is not closed");
  for (const char* key : {"descr", "fortran_order", "shape"})
    if (!dict.count(key)) b.fail(std::string("npy header '") + key + "'", "missing");
  return dict;
}

std::vector<size_t> parseShape(const ByteBuffer& b, const std::string& text) {
  std::vector<size_t> shape;
  size_t p = 0;
  while (p < text.size()) {
    while (p < text.size() && (text[p] == ' ' || text[p] == ',')) ++p;
    if (p >= text.size()) break;
    size_t e = p;
    while (e < text.size() && text[e] >= '0' && text[e] <= '9') ++e;
    if (e == p || e - p > 12) b.fail("npy header 'shape'", "'" + text + "' is not a tuple of sizes");
    shape.push_back(std::stoull(text.substr(p, e - p)));
    p = e;
    if (p < text.size() && text[p] != ',' && text[p] != ' ') b.fail("npy header 'shape'", "'" + text + "' is malformed");
  }
  if (shape.size() > 8) b.fail("npy header 'shape'", "more than 8 dimensions");
  return shape;
}
}  // namespace

NpyArray NpyArray::load(const std::string& path) { return parse(ByteBuffer::load(path)); }

NpyArray NpyArray::parse(ByteBuffer bytes) {
  NpyArray a(std::move(bytes));
  const ByteBuffer& b = a.bytes_;
  b.require(0, 8, "npy magic");
  if (std::memcmp(b.data(), kMagic, 6) != 0) b.fail("npy magic", "not a .npy file (no \\x93NUMPY)");
  const uint8_t major = b.read<uint8_t>(6, "npy version"), minor = b.read<uint8_t>(7, "npy version");
  if (minor != 0) b.fail("npy version", std::to_string(major) + "." + std::to_string(minor) + " is not 1.0, 2.0 or 3.0");
  size_t header_len = 0, header_start = 0;
  if (major == 1) {
    header_len = b.read<uint16_t>(8, "npy header length");
    header_start = 10;
  } else if (major == 2 || major == 3) {
    header_len = b.read<uint32_t>(8, "npy header length");
    header_start = 12;
  } else {
    b.fail("npy version", "major version " + std::to_string(major) + " is not 1, 2 or 3");
  }
  b.require(header_start, header_len, "npy header");
  const std::string header(reinterpret_cast<const char*>(b.data() + header_start), header_len);
  const std::map<std::string, std::string> dict = parseDict(b, header);
  a.descr_ = dict.at("descr");
  const std::string& order = dict.at("fortran_order");
  if (order == "True") a.fortran_ = true;
  else if (order != "False") b.fail("npy header 'fortran_order'", "'" + order + "' is not True or False");
  a.shape_ = parseShape(b, dict.at("shape"));

  const std::string& d = a.descr_;
  if (d.size() < 3 || (d[0] != '<' && d[0] != '|' && d[0] != '='))
    b.fail("npy header 'descr'", "'" + d + "' is not a little-endian scalar type");
  a.kind_ = d[1];
  const std::string width = d.substr(2);
  if (width != "1" && width != "2" && width != "4" && width != "8")
    b.fail("npy header 'descr'", "'" + d + "' has an unsupported item size");
  a.item_ = static_cast<size_t>(width[0] - '0');
  if (a.kind_ != 'f' && a.kind_ != 'i' && a.kind_ != 'u')
    b.fail("npy header 'descr'", "'" + d + "' is not a float or integer type");
  if (a.kind_ == 'f' && a.item_ < 4) b.fail("npy header 'descr'", "'" + d + "' (half floats) is not supported");
  if (a.item_ > 1 && d[0] == '|') b.fail("npy header 'descr'", "'" + d + "' has no byte order");

  size_t count = 1;
  for (size_t dim : a.shape_) {
    if (dim != 0 && count > (kMaxFileBytes / a.item_) / dim) b.fail("npy header 'shape'", "too many elements for the file");
    count *= dim;
  }
  a.count_ = count;
  a.offset_ = header_start + header_len;
  const size_t expect = count * a.item_;
  if (b.size() - a.offset_ != expect)
    b.fail("npy data", "shape and dtype need " + std::to_string(expect) + " bytes after the header, the file has " +
                           std::to_string(b.size() - a.offset_));
  return a;
}

double NpyArray::at(const std::vector<size_t>& index) const {
  if (index.size() != shape_.size()) throw std::out_of_range("npy index rank");
  size_t flat = 0;
  for (size_t k = 0; k < index.size(); ++k) {
    if (index[k] >= shape_[k]) throw std::out_of_range("npy index");
    flat = flat * shape_[k] + index[k];
  }
  return atFlat(flat);
}

double NpyArray::atFlat(size_t flat) const {
  if (flat >= count_) throw std::out_of_range("npy flat index");
  size_t storage = flat;
  if (fortran_ && shape_.size() > 1) {  // C-order number -> column-major storage number
    size_t rest = flat, stride = 1;
    storage = 0;
    std::vector<size_t> idx(shape_.size());
    for (size_t k = shape_.size(); k-- > 0;) {
      idx[k] = rest % shape_[k];
      rest /= shape_[k];
    }
    for (size_t k = 0; k < shape_.size(); ++k) {
      storage += idx[k] * stride;
      stride *= shape_[k];
    }
  }
  const uint8_t* p = bytes_.data() + offset_ + storage * item_;
  auto get = [p](auto v) {
    std::memcpy(&v, p, sizeof(v));
    return static_cast<double>(v);
  };
  switch (kind_) {
    case 'f': return item_ == 4 ? get(float{}) : get(double{});
    case 'i': return item_ == 1 ? get(int8_t{}) : item_ == 2 ? get(int16_t{}) : item_ == 4 ? get(int32_t{}) : get(int64_t{});
    default: return item_ == 1 ? get(uint8_t{}) : item_ == 2 ? get(uint16_t{}) : item_ == 4 ? get(uint32_t{}) : get(uint64_t{});
  }
}

void writeNpyRaw(const std::string& path, const std::string& descr, const std::vector<size_t>& shape, const void* data,
                 size_t bytes, bool fortran_order) {
  std::string dims;
  size_t count = 1;
  for (size_t k = 0; k < shape.size(); ++k) {
    dims += (k ? ", " : "") + std::to_string(shape[k]);
    count *= shape[k];
  }
  if (shape.size() == 1) dims += ",";  // Python's one-element tuple
  if (descr.size() < 3 || count * static_cast<size_t>(descr[2] - '0') != bytes)
    throw std::runtime_error(path + ": npy shape does not match the data size");
  std::string header = "{'descr': '" + descr + "', 'fortran_order': " + (fortran_order ? "True" : "False") +
                       ", 'shape': (" + dims + "), }";
  const size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  const uint16_t len = static_cast<uint16_t>(header.size());
  out.write(kMagic, 6);
  out.put(1);
  out.put(0);
  out.write(reinterpret_cast<const char*>(&len), 2);
  out << header;
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  out.flush();
  if (!out) throw std::runtime_error(path + ": write failed");
}

void writeNpy(const std::string& path, const std::vector<size_t>& shape, const std::vector<float>& data) {
  writeNpyRaw(path, "<f4", shape, data.data(), data.size() * sizeof(float));
}

void writeNpy(const std::string& path, const std::vector<size_t>& shape, const std::vector<double>& data) {
  writeNpyRaw(path, "<f8", shape, data.data(), data.size() * sizeof(double));
}

}  // namespace edenet::io
