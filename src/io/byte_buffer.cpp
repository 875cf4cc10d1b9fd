#include "edenet_localization/io/byte_buffer.hpp"

#include <fstream>
#include <iterator>

namespace edenet::io {

namespace {
std::vector<uint8_t> readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ImportError(path, "file", "cannot be opened");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw ImportError(path, "file", "size cannot be determined");
  if (static_cast<uint64_t>(size) > kMaxFileBytes)
    throw ImportError(path, "file", "larger than " + std::to_string(kMaxFileBytes) + " bytes");
  in.seekg(0, std::ios::beg);
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
    throw ImportError(path, "file", "read failed");
  return bytes;
}
}  // namespace

ByteBuffer ByteBuffer::load(const std::string& path) { return ByteBuffer(path, readAll(path)); }

void ByteBuffer::require(size_t offset, size_t count, const std::string& field) const {
  if (offset > bytes_.size() || count > bytes_.size() - offset)
    fail(field, "needs bytes " + std::to_string(offset) + ".." + std::to_string(offset + count) +
                    " but the file has " + std::to_string(bytes_.size()));
}

void readSignedSamples(const uint8_t* p, size_t bytes, size_t count, float* out) {
  for (size_t k = 0; k < count; ++k) {
    if (bytes == 2) {
      int16_t v;
      std::memcpy(&v, p + 2 * k, 2);
      out[k] = v;
    } else {
      int32_t v;
      std::memcpy(&v, p + 4 * k, 4);
      out[k] = static_cast<float>(v);
    }
  }
}

std::string loadText(const std::string& path) {
  const std::vector<uint8_t> bytes = readAll(path);
  return std::string(bytes.begin(), bytes.end());
}

}  // namespace edenet::io
