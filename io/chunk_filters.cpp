#include "io/chunk_filters.hpp"

#include <zlib.h>

#include <cstring>

namespace crater::hdf5 {

void shuffle_bytes(const unsigned char* in, unsigned char* out, std::size_t bytes, std::size_t element_bytes) {
  const std::size_t count = bytes / element_bytes;
  for (std::size_t k = 0; k < element_bytes; ++k) {
    unsigned char* plane = out + k * count;
    for (std::size_t i = 0; i < count; ++i) plane[i] = in[i * element_bytes + k];
  }
  std::memcpy(out + count * element_bytes, in + count * element_bytes, bytes - count * element_bytes);
}

void unshuffle_bytes(const unsigned char* in, unsigned char* out, std::size_t bytes, std::size_t element_bytes) {
  const std::size_t count = bytes / element_bytes;
  for (std::size_t k = 0; k < element_bytes; ++k) {
    const unsigned char* plane = in + k * count;
    for (std::size_t i = 0; i < count; ++i) out[i * element_bytes + k] = plane[i];
  }
  std::memcpy(out + count * element_bytes, in + count * element_bytes, bytes - count * element_bytes);
}

std::uint32_t fletcher32(const unsigned char* data, std::size_t bytes) {
  // two 16-bit running sums, folded before they can overflow 32 bits (360 words at a time)
  std::uint32_t a = 0, b = 0;
  std::size_t words = bytes / 2;
  while (words > 0) {
    const std::size_t n = words < 360 ? words : 360;
    words -= n;
    for (std::size_t k = 0; k < n; ++k, data += 2) {
      a += static_cast<std::uint32_t>(data[0]) << 8 | data[1];
      b += a;
    }
    a = (a & 0xffff) + (a >> 16);
    b = (b & 0xffff) + (b >> 16);
  }
  if (bytes % 2) {  // the last byte, as the high half of a word
    a += static_cast<std::uint32_t>(data[0]) << 8;
    b += a;
    a = (a & 0xffff) + (a >> 16);
    b = (b & 0xffff) + (b >> 16);
  }
  a = (a & 0xffff) + (a >> 16);
  b = (b & 0xffff) + (b >> 16);
  return b << 16 | a;
}

bool decode_chunk(const std::vector<unsigned char>& stored, const ChunkFilters& filters, std::size_t chunk_bytes,
                  std::size_t element_bytes, std::vector<unsigned char>& out) {
  // the filters in pipeline order, each present one at the next position of the mask
  unsigned position = 0;
  const auto applied = [&](bool present) { return present && !(filters.skipped >> position++ & 1u); };
  const bool checked = applied(filters.fletcher32);
  const bool shuffled = applied(filters.shuffle);
  const bool deflated = applied(filters.deflate);
  const std::size_t expected = chunk_bytes + (checked ? 4 : 0);
  std::vector<unsigned char> plain;
  if (deflated) {
    plain.resize(expected);
    uLongf size = static_cast<uLongf>(expected);
    if (uncompress(plain.data(), &size, stored.data(), static_cast<uLong>(stored.size())) != Z_OK || size != expected) return false;
  } else {
    if (stored.size() != expected) return false;
    plain = stored;
  }
  out.resize(expected);
  if (shuffled) unshuffle_bytes(plain.data(), out.data(), expected, element_bytes);
  else out.swap(plain);
  if (checked) {
    const unsigned char* c = out.data() + chunk_bytes;  // stored little-endian
    const std::uint32_t stored_sum = c[0] | c[1] << 8 | c[2] << 16 | static_cast<std::uint32_t>(c[3]) << 24;
    const std::uint32_t sum = fletcher32(out.data(), chunk_bytes);
    // (HDF5 before 1.6.3 stored it with the bytes of each half swapped, and still takes that)
    const std::uint32_t swapped = (sum & 0x00ff00ffu) << 8 | (sum & 0xff00ff00u) >> 8;
    if (stored_sum != sum && stored_sum != swapped) return false;
    out.resize(chunk_bytes);
  }
  return true;
}

}  // namespace crater::hdf5
