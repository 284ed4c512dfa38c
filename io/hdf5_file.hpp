#pragma once
// Thin RAII and typed helpers over the HDF5 C API, shared by the run archive (run.h5),
// its reader and the checkpoint. Errors become InputError (reading) or std::runtime_error
// (writing) with one line: the file, the object and HDF5's own innermost message.
#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sim/fork_guard.hpp"

namespace crater::hdf5 {

// An owned HDF5 identifier closed with the right H5?close for its type.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) { close(); id_ = std::exchange(o.id_, H5I_INVALID_HID); }
    return *this;
  }
  ~Handle() { close(); }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  herr_t close();   // the H5?close status (0 if nothing was open)

 private:
  hid_t id_ = H5I_INVALID_HID;
};

// While alive, HDF5 prints nothing to stderr; failures are reported through
// innermost_error() instead. Restores the previous handler when destroyed.
class QuietErrors {
 public:
  QuietErrors();
  ~QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t old_func_ = nullptr;
  void* old_data_ = nullptr;
};

// The most specific message on HDF5's current error stack (e.g. "truncated file: eof =
// 1000, sblock->base_addr = 0, stored_eof = 4096"), or "unknown HDF5 error".
std::string innermost_error();

// Options of a file that must stay readable if the writer is killed: metadata reaches the
// disk only at flush or close (no cache evictions in between), and freed file space is
// never reused (so nothing the last flushed state points to is overwritten). File locking
// off so readers can open the file while the run writes it.
Handle create_crash_safe_file(const std::string& path);
// Opens such a file again for writing, with the same cache settings.
Handle reopen_crash_safe_file(const std::string& path);
// With evictions off the metadata cache only grows (about 40 kB per archive frame); past
// its nominal size the writer closes and reopens the file to empty it.
bool metadata_cache_full(hid_t file);
Handle open_read_only(const std::string& path);  // throws InputError naming the file

// Files from elsewhere: HDF5 1.10.8 has memory errors in the code that decodes metadata
// (object headers and their attribute messages), which a malformed file reaches (the
// fuzzers found use-after-free reads there; docs/reliability.md). So a reader runs its
// reading first in a child process with the chunks' data left out (metadata_only()), and
// reads in its own process only once the child came through: a crash or a hang in HDF5
// then becomes one InputError naming the file, never the death of crater. `read` throws
// as the reader does; its InputError is left for the reader's own reading to report.
void probe_in_child(const std::string& path, const std::function<void()>& read);
// True in that child: read_dataset() checks each dataset and finds its chunks, but reads no
// data (the values are zeros).
bool metadata_only();

// Called first in main: HDF5 then does not shut itself down at exit. crater closes every
// file it opens (Handle), but HDF5 1.10.8 loses objects inside itself on some malformed
// files (found by fuzz_run_archive: tests/fuzz/corpus/run_archive/leak_hdf5_error_path.h5),
// and its shutdown then printed "HDF5: infinite loop closing library" and a line of codes
// after crater's one-line error.
void no_shutdown_at_exit();

// A thread inside HDF5 (which locks itself, Debian's build being thread-safe) while another
// forks a probe would leave the child waiting for HDF5's lock forever (a sweep's runs write
// their archives in threads). So crater's HDF5 work runs inside a ConcurrentUse (the archive
// sink and source, the checkpoint writer and reader): a fork_guard::Busy
// (sim/fork_guard.hpp), through which probe_in_child forks only when no other thread is in
// one or at a safe point. Not held across a probe; a no-op in the probe's child.
class ConcurrentUse {
 public:
  ConcurrentUse() = default;
  ConcurrentUse(const ConcurrentUse&) = delete;
  ConcurrentUse& operator=(const ConcurrentUse&) = delete;

 private:
  fork_guard::Busy busy_;
};
Handle create_group(hid_t loc, const std::string& name);
Handle open_group(hid_t loc, const std::string& name);  // invalid Handle if absent
bool has_link(hid_t loc, const std::string& name);

// Groups and datasets are created without timestamps, so that the same calls with the same
// data write the same bytes (a resumed run's run.h5 is that of a run never stopped).
// Datasets of `rows` x `columns` (columns 1: a 1-D dataset), chunked, shuffled and
// deflated. Empty data gives a dataset of 0 rows (chunked with unlimited rows).
struct DatasetOptions {
  int deflate_level = 1;        // 0: no compression
  bool checksum = false;        // Fletcher32 per chunk: detects corrupted chunks on read
  std::size_t chunk_bytes = 1 << 20;
};
void write_dataset(hid_t loc, const std::string& name, const double* data, std::size_t rows, std::size_t columns, const DatasetOptions& options);
void write_dataset(hid_t loc, const std::string& name, const std::int64_t* data, std::size_t rows, std::size_t columns, const DatasetOptions& options);
void write_dataset(hid_t loc, const std::string& name, const std::int32_t* data, std::size_t rows, std::size_t columns, const DatasetOptions& options);
void write_dataset(hid_t loc, const std::string& name, const std::uint8_t* data, std::size_t rows, std::size_t columns, const DatasetOptions& options);

// The dataset write_dataset() creates (filters as in `options`), for writers that fill
// its chunks themselves (ParallelChunkWriter): `chunk_rows` rows per chunk.
struct ChunkedDataset {
  Handle set;
  std::size_t chunk_rows = 1;
  bool shuffled = false;   // the shuffle filter precedes deflate
};
ChunkedDataset create_chunked_dataset(hid_t loc, const std::string& name, hid_t type, std::size_t element_bytes,
                                      std::size_t rows, std::size_t columns, const DatasetOptions& options);

// Reads a whole dataset into `out` (resized); returns {rows, columns}. Throws InputError
// "FILE: OBJECT/NAME: what" when it is absent, of another rank, or unreadable.
struct Shape { std::size_t rows = 0, columns = 0; };
Shape read_dataset(hid_t loc, const std::string& name, std::vector<double>& out, const std::string& where);
Shape read_dataset(hid_t loc, const std::string& name, std::vector<std::int64_t>& out, const std::string& where);
Shape read_dataset(hid_t loc, const std::string& name, std::vector<std::int32_t>& out, const std::string& where);
Shape read_dataset(hid_t loc, const std::string& name, std::vector<std::uint8_t>& out, const std::string& where);
// The rows r of a dataset with keep[r] set, in order (keep: at least a value per row), as
// read_dataset reads them, one chunk at a time: a reader of a part holds only that part.
Shape read_dataset_rows(hid_t loc, const std::string& name, std::vector<double>& out, const std::vector<std::uint8_t>& keep,
                        const std::string& where);
Shape read_dataset_rows(hid_t loc, const std::string& name, std::vector<std::int64_t>& out, const std::vector<std::uint8_t>& keep,
                        const std::string& where);
Shape read_dataset_rows(hid_t loc, const std::string& name, std::vector<std::int32_t>& out, const std::vector<std::uint8_t>& keep,
                        const std::string& where);
Shape read_dataset_rows(hid_t loc, const std::string& name, std::vector<std::uint8_t>& out, const std::vector<std::uint8_t>& keep,
                        const std::string& where);
// f(first row, rows, values: rows x columns) for each chunk of a dataset, in order (no call
// in a probe's child, metadata_only()).
Shape visit_dataset(hid_t loc, const std::string& name, const std::function<void(std::size_t, std::size_t, const double*)>& f,
                    const std::string& where);
Shape visit_dataset(hid_t loc, const std::string& name, const std::function<void(std::size_t, std::size_t, const std::int64_t*)>& f,
                    const std::string& where);

// Attributes: scalars, small arrays and text (fixed-length strings).
void write_attribute(hid_t loc, const std::string& name, double value);
void write_attribute(hid_t loc, const std::string& name, std::int64_t value);
void write_attribute(hid_t loc, const std::string& name, const std::vector<double>& values);
void write_attribute(hid_t loc, const std::string& name, const std::string& text);
bool has_attribute(hid_t loc, const std::string& name);
double read_double_attribute(hid_t loc, const std::string& name, const std::string& where);
std::int64_t read_int_attribute(hid_t loc, const std::string& name, const std::string& where);
std::vector<double> read_double_array_attribute(hid_t loc, const std::string& name, const std::string& where);
std::string read_text_attribute(hid_t loc, const std::string& name, const std::string& where);

}  // namespace crater::hdf5
