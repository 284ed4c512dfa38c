#pragma once
// Writes several chunked, shuffled and deflated datasets with their chunks compressed in
// parallel (OpenMP): HDF5 1.10 compresses one chunk at a time, and deflate is what a frame
// write costs. The chunks are shuffled and deflated here exactly as HDF5's own filters
// would, then stored with H5Dwrite_chunk, so every HDF5 reader decodes them as usual.
// Without compression, or with checksums, add() writes through HDF5 directly.
#include <cstdint>
#include <string>
#include <vector>

#include "io/hdf5_file.hpp"

namespace crater::hdf5 {

class ParallelChunkWriter {
 public:
  explicit ParallelChunkWriter(const DatasetOptions& options) : options_(options) {}

  // Creates the dataset now; its data (which must stay alive until write()) is stored by write().
  void add(hid_t loc, const std::string& name, const double* data, std::size_t rows, std::size_t columns);
  void add(hid_t loc, const std::string& name, const std::int64_t* data, std::size_t rows, std::size_t columns);
  void add(hid_t loc, const std::string& name, const std::int32_t* data, std::size_t rows, std::size_t columns);
  void add(hid_t loc, const std::string& name, const std::uint8_t* data, std::size_t rows, std::size_t columns);
  // Compresses every pending chunk (in parallel) and writes them; then nothing is pending.
  void write();

 private:
  struct Chunk {
    std::size_t dataset = 0;               // index into datasets_
    hsize_t first_row = 0;
    const unsigned char* data = nullptr;   // first byte of the chunk's rows
    std::size_t data_bytes = 0;            // bytes of data (less than chunk_bytes at the edge)
    std::size_t chunk_bytes = 0;           // the full chunk, as HDF5 stores it
    std::size_t element_bytes = 0;
    bool shuffle = false;
    std::vector<unsigned char> compressed;
  };
  void add_bytes(hid_t loc, const std::string& name, hid_t type, std::size_t element_bytes, const void* data,
                 std::size_t rows, std::size_t columns);

  DatasetOptions options_;
  std::vector<Handle> datasets_;
  std::vector<Chunk> chunks_;
};

}  // namespace crater::hdf5
