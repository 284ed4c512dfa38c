#pragma once
// HDF5's filters on whole chunks, as the datasets crater writes use them (fletcher32, then
// shuffle, then deflate: create_chunked_dataset): ParallelChunkWriter encodes with them,
// and the readers decode every chunk with them (hdf5_file.cpp), with every size checked,
// instead of HDF5's own read path, which reads some malformed chunks out of bounds
// (docs/reliability.md).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace crater::hdf5 {

// Shuffle (H5Z_FILTER_SHUFFLE): byte k of every element together, out[k * count + i] =
// in[i * size + k] for the count = bytes / size whole elements, the rest copied as it is.
void shuffle_bytes(const unsigned char* in, unsigned char* out, std::size_t bytes, std::size_t element_bytes);
void unshuffle_bytes(const unsigned char* in, unsigned char* out, std::size_t bytes, std::size_t element_bytes);

// HDF5's Fletcher-32 (H5Z_FILTER_FLETCHER32): sums of the big-endian 16-bit words.
std::uint32_t fletcher32(const unsigned char* data, std::size_t bytes);

// A stored chunk's filters, in pipeline order, and which of them were skipped (the chunk's
// filter mask: bit k set, filter k not applied).
struct ChunkFilters {
  bool fletcher32 = false, shuffle = false, deflate = false;
  unsigned skipped = 0;
};

// Decodes a stored chunk into out (chunk_bytes bytes, every element of the chunk); false if
// it is not what the filters make of chunk_bytes bytes (a wrong size, a bad deflate stream,
// a checksum that does not match).
bool decode_chunk(const std::vector<unsigned char>& stored, const ChunkFilters& filters, std::size_t chunk_bytes,
                  std::size_t element_bytes, std::vector<unsigned char>& out);

}  // namespace crater::hdf5
