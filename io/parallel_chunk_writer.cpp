// ParallelChunkWriter: HDF5's shuffle + deflate filters applied to whole chunks on all
// cores, then H5Dwrite_chunk. Shuffle (H5Z_filter_shuffle) stores byte k of every element
// together: out[k * count + i] = in[i * size + k]. Deflate (H5Z_filter_deflate) is zlib's
// compress2 at the dataset's level. Edge chunks are stored full size, zero padded, as
// HDF5 stores them.
#include "io/parallel_chunk_writer.hpp"

#include "io/chunk_filters.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace crater::hdf5 {

void ParallelChunkWriter::add(hid_t loc, const std::string& name, const double* data, std::size_t rows, std::size_t columns) {
  add_bytes(loc, name, H5T_NATIVE_DOUBLE, sizeof(double), data, rows, columns);
}
void ParallelChunkWriter::add(hid_t loc, const std::string& name, const std::int64_t* data, std::size_t rows, std::size_t columns) {
  add_bytes(loc, name, H5T_NATIVE_INT64, sizeof(std::int64_t), data, rows, columns);
}
void ParallelChunkWriter::add(hid_t loc, const std::string& name, const std::int32_t* data, std::size_t rows, std::size_t columns) {
  add_bytes(loc, name, H5T_NATIVE_INT32, sizeof(std::int32_t), data, rows, columns);
}
void ParallelChunkWriter::add(hid_t loc, const std::string& name, const std::uint8_t* data, std::size_t rows, std::size_t columns) {
  add_bytes(loc, name, H5T_NATIVE_UINT8, sizeof(std::uint8_t), data, rows, columns);
}

void ParallelChunkWriter::add_bytes(hid_t loc, const std::string& name, hid_t type, std::size_t element_bytes, const void* data,
                                    std::size_t rows, std::size_t columns) {
  ChunkedDataset set = create_chunked_dataset(loc, name, type, element_bytes, rows, columns, options_);
  if (rows == 0) return;
  if (options_.deflate_level == 0 || options_.checksum) {
    if (H5Dwrite(set.set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      throw std::runtime_error("HDF5: writing dataset " + name + ": " + innermost_error());
    return;
  }
  const std::size_t row_bytes = columns * element_bytes;
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t first = 0; first < rows; first += set.chunk_rows) {
    Chunk c;
    c.dataset = datasets_.size();
    c.first_row = first;
    c.data = bytes + first * row_bytes;
    c.data_bytes = std::min(set.chunk_rows, rows - first) * row_bytes;
    c.chunk_bytes = set.chunk_rows * row_bytes;
    c.element_bytes = element_bytes;
    c.shuffle = set.shuffled;
    chunks_.push_back(std::move(c));
  }
  datasets_.push_back(std::move(set.set));
}

void ParallelChunkWriter::write() {
  const int level = options_.deflate_level;
  const auto count = static_cast<std::ptrdiff_t>(chunks_.size());
  bool failed = false;
  // Largest first, so the threads finish together.
  std::vector<std::size_t> order(chunks_.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return chunks_[a].chunk_bytes > chunks_[b].chunk_bytes; });
#pragma omp parallel
  {
    std::vector<unsigned char> padded, shuffled;   // per thread, reused across its chunks
#pragma omp for schedule(dynamic, 1)
    for (std::ptrdiff_t k = 0; k < count; ++k) {
      Chunk& c = chunks_[order[static_cast<std::size_t>(k)]];
      const unsigned char* source = c.data;
      if (c.data_bytes < c.chunk_bytes) {
        padded.assign(c.chunk_bytes, 0);
        std::memcpy(padded.data(), c.data, c.data_bytes);
        source = padded.data();
      }
      if (c.shuffle) {
        shuffled.resize(c.chunk_bytes);
        shuffle_bytes(source, shuffled.data(), c.chunk_bytes, c.element_bytes);
        source = shuffled.data();
      }
      uLongf size = compressBound(static_cast<uLong>(c.chunk_bytes));
      c.compressed.resize(size);
      if (compress2(c.compressed.data(), &size, source, static_cast<uLong>(c.chunk_bytes), level) != Z_OK) {
#pragma omp atomic write
        failed = true;
      }
      c.compressed.resize(size);
    }
  }
  if (failed) throw std::runtime_error("HDF5 archive: zlib could not compress a chunk");
  for (const Chunk& c : chunks_) {
    const hsize_t offset[2] = {c.first_row, 0};
    if (H5Dwrite_chunk(datasets_[c.dataset].get(), H5P_DEFAULT, 0, offset, c.compressed.size(), c.compressed.data()) < 0)
      throw std::runtime_error("HDF5: writing a chunk: " + innermost_error());
  }
  chunks_.clear();
  datasets_.clear();
}

}  // namespace crater::hdf5
