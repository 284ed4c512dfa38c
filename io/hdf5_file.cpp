// HDF5 C API helpers: see hdf5_file.hpp for why each file option is set.
#include "io/hdf5_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "io/chunk_filters.hpp"

#include "sim/scene.hpp"

namespace crater::hdf5 {

herr_t Handle::close() {
  if (id_ < 0) return 0;
  herr_t status = 0;
  switch (H5Iget_type(id_)) {
    case H5I_FILE: status = H5Fclose(id_); break;
    case H5I_GROUP: status = H5Gclose(id_); break;
    case H5I_DATASET: status = H5Dclose(id_); break;
    case H5I_DATASPACE: status = H5Sclose(id_); break;
    case H5I_DATATYPE: status = H5Tclose(id_); break;
    case H5I_ATTR: status = H5Aclose(id_); break;
    case H5I_GENPROP_LST: status = H5Pclose(id_); break;
    default: break;
  }
  id_ = H5I_INVALID_HID;
  return status;
}

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &old_func_, &old_data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}
QuietErrors::~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, old_func_, old_data_); }

namespace {

herr_t take_innermost(unsigned n, const H5E_error2_t* e, void* out) {
  auto* text = static_cast<std::string*>(out);
  if (n == 0 && e->desc && *e->desc) *text = e->desc;
  return 0;
}

[[noreturn]] void fail_write(const std::string& what) {
  throw std::runtime_error("HDF5: " + what + ": " + innermost_error());
}

[[noreturn]] void fail_read(const std::string& where, const std::string& what) {
  throw InputError(where + ": " + what);
}

template <class T> hid_t native_type();
template <> hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t native_type<std::uint8_t>() { return H5T_NATIVE_UINT8; }

template <class T> H5T_class_t type_class();
template <> H5T_class_t type_class<double>() { return H5T_FLOAT; }
template <> H5T_class_t type_class<std::int64_t>() { return H5T_INTEGER; }
template <> H5T_class_t type_class<std::int32_t>() { return H5T_INTEGER; }
template <> H5T_class_t type_class<std::uint8_t>() { return H5T_INTEGER; }

// The size of the file holding loc, in bytes (0 if unknown).
hsize_t file_bytes(hid_t loc) {
  Handle file(H5Iget_file_id(loc));
  hsize_t size = 0;
  if (!file.valid() || H5Fget_filesize(file.get(), &size) < 0) return 0;
  return size;
}

// An attribute read as T has T's class and size (HDF5 would convert anything else, and
// a converted text is no number).
template <class T>
void check_attribute_type(hid_t attr, const std::string& name, const std::string& where) {
  Handle type(H5Aget_type(attr));
  if (!type.valid() || H5Tget_class(type.get()) != type_class<T>() || H5Tget_size(type.get()) != sizeof(T))
    fail_read(where, "attribute '" + name + "' has another type than crater writes (" + std::to_string(sizeof(T)) + "-byte " +
                         (type_class<T>() == H5T_FLOAT ? "float" : "integer") + ")");
}


template <class T>
void write_dataset_of(hid_t loc, const std::string& name, const T* data, std::size_t rows, std::size_t columns,
                      const DatasetOptions& options) {
  const ChunkedDataset set = create_chunked_dataset(loc, name, native_type<T>(), sizeof(T), rows, columns, options);
  if (rows > 0 && H5Dwrite(set.set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail_write("writing dataset " + name);
}

// How much data a file of `bytes` can hold: deflate packs at most 1032 bytes into one, so a
// dataset (or a text) larger than this is a corrupt size, which must not reach an
// allocation or HDF5's reading.
hsize_t largest_content(hsize_t bytes) { return 1100 * bytes + (1 << 20); }

// A dataset of a crater file is stored as crater writes it: chunked in whole rows
// (write_dataset, ParallelChunkWriter), of the type read, with no filter but fletcher32,
// shuffle and deflate, in that order. Its chunks are then read raw (H5Dread_chunk) and
// decoded here with every size checked (chunk_filters.hpp): HDF5 1.10's own read path
// copied a malformed chunk out of bounds (found by fuzz_run_archive; docs/reliability.md).
// Calls f(first row, rows, decoded values) for each chunk in order (not in a probe's child).
template <class T, class F>
void for_each_chunk(hid_t set, const std::string& name, int rank, const Shape& shape, const std::string& where, const F& f) {
  Handle type(H5Dget_type(set));
  if (!type.valid() || H5Tget_class(type.get()) != type_class<T>() || H5Tget_size(type.get()) != sizeof(T))
    fail_read(where, "dataset '" + name + "' has another type than crater writes (" + std::to_string(sizeof(T)) + "-byte " +
                         (type_class<T>() == H5T_FLOAT ? "floats" : "integers") + ")");
  Handle dcpl(H5Dget_create_plist(set));
  if (!dcpl.valid() || H5Pget_layout(dcpl.get()) != H5D_CHUNKED)
    fail_read(where, "dataset '" + name + "' is not stored in chunks, as crater writes it");
  hsize_t chunk[2] = {0, 1};
  if (shape.columns < 1 || H5Pget_chunk(dcpl.get(), 2, chunk) != rank || chunk[0] < 1 || (rank == 2 && chunk[1] != shape.columns))
    fail_read(where, "dataset '" + name + "' is not stored in chunks of whole rows, as crater writes it");
  ChunkFilters filters;
  int last = 0;  // position of the last filter in fletcher32, shuffle, deflate
  const int count = H5Pget_nfilters(dcpl.get());
  for (int k = 0; k < count; ++k) {
    unsigned flags = 0;
    std::size_t values = 0;
    const H5Z_filter_t f = H5Pget_filter2(dcpl.get(), static_cast<unsigned>(k), &flags, &values, nullptr, 0, nullptr, nullptr);
    const int at = f == H5Z_FILTER_FLETCHER32 ? 1 : f == H5Z_FILTER_SHUFFLE ? 2 : f == H5Z_FILTER_DEFLATE ? 3 : 0;
    if (at <= last) fail_read(where, "dataset '" + name + "' has filters crater does not write (id " + std::to_string(f) + ")");
    last = at;
    (at == 1 ? filters.fletcher32 : at == 2 ? filters.shuffle : filters.deflate) = true;
  }
  const hsize_t limit = largest_content(file_bytes(set));
  if (chunk[0] > limit / (shape.columns * sizeof(T)))
    fail_read(where, "dataset '" + name + "' claims chunks larger than the file can hold (corrupt)");
  const std::size_t row_bytes = shape.columns * sizeof(T), chunk_bytes = chunk[0] * row_bytes;
  std::vector<unsigned char> stored, plain;
  for (hsize_t first = 0; first < shape.rows; first += chunk[0]) {
    const hsize_t offset[2] = {first, 0};
    hsize_t bytes = 0;
    if (H5Dget_chunk_storage_size(set, offset, &bytes) < 0 || bytes == 0 || bytes > file_bytes(set))
      fail_read(where, "dataset '" + name + "': the chunk of row " + std::to_string(first) + " is missing (corrupt or truncated)");
    if (metadata_only()) continue;  // a probe: the chunk is there, its data is not read
    stored.resize(bytes);
    std::uint32_t mask = 0;
    if (H5Dread_chunk(set, H5P_DEFAULT, offset, &mask, stored.data()) < 0)
      fail_read(where, "dataset '" + name + "': the chunk of row " + std::to_string(first) + " is unreadable (corrupt or truncated): " +
                           innermost_error());
    filters.skipped = mask;
    if (!decode_chunk(stored, filters, chunk_bytes, sizeof(T), plain))
      fail_read(where, "dataset '" + name + "' is unreadable (corrupt or truncated): the chunk of row " + std::to_string(first) +
                           " does not decode to " + std::to_string(chunk_bytes) + " bytes" +
                           (filters.fletcher32 ? " with its Fletcher32 checksum" : ""));
    const std::size_t rows = static_cast<std::size_t>(std::min<hsize_t>(chunk[0], shape.rows - first));
    f(static_cast<std::size_t>(first), rows, plain.data());
  }
}

template <class T>
void read_chunks(hid_t set, const std::string& name, int rank, const Shape& shape, std::vector<T>& out, const std::string& where) {
  out.assign(shape.rows * shape.columns, T{});
  const std::size_t row_bytes = shape.columns * sizeof(T);
  for_each_chunk<T>(set, name, rank, shape, where, [&](std::size_t first, std::size_t rows, const unsigned char* values) {
    std::memcpy(out.data() + first * shape.columns, values, rows * row_bytes);
  });
}

// Opens a dataset of rank 1 or 2 and checks its size against the file's.
template <class T>
Handle open_dataset(hid_t loc, const std::string& name, const std::string& where, int& rank, Shape& shape) {
  if (!has_link(loc, name)) fail_read(where, "no dataset '" + name + "'");
  Handle set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT));
  if (!set.valid()) fail_read(where, "cannot open dataset '" + name + "': " + innermost_error());
  Handle space(H5Dget_space(set.get()));
  rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2) fail_read(where, "dataset '" + name + "' has rank " + std::to_string(rank) + ", expected 1 or 2");
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  shape = Shape{dims[0], rank == 2 ? dims[1] : 1};
  const hsize_t limit = largest_content(file_bytes(loc)) / sizeof(T);
  if (shape.rows > limit || shape.columns > limit || (shape.columns > 0 && shape.rows > limit / shape.columns))
    fail_read(where, "dataset '" + name + "' claims " + std::to_string(shape.rows) + " x " + std::to_string(shape.columns) +
                         " values, more than the file can hold (corrupt)");
  return set;
}

template <class T>
Shape read_dataset_of(hid_t loc, const std::string& name, std::vector<T>& out, const std::string& where) {
  int rank = 1;
  Shape shape;
  const Handle set = open_dataset<T>(loc, name, where, rank, shape);
  read_chunks<T>(set.get(), name, rank, shape, out, where);
  return shape;
}

template <class T>
Shape read_rows_of(hid_t loc, const std::string& name, std::vector<T>& out, const std::vector<std::uint8_t>& keep,
                   const std::string& where) {
  int rank = 1;
  Shape shape;
  const Handle set = open_dataset<T>(loc, name, where, rank, shape);
  if (keep.size() < shape.rows)
    fail_read(where, "dataset '" + name + "' has " + std::to_string(shape.rows) + " rows, more than the " +
                         std::to_string(keep.size()) + " expected");
  std::size_t kept = 0;
  for (std::size_t r = 0; r < shape.rows; ++r) kept += keep[r] != 0;
  out.assign(kept * shape.columns, T{});
  std::size_t at = 0;
  const std::size_t row_bytes = shape.columns * sizeof(T);
  for_each_chunk<T>(set.get(), name, rank, shape, where, [&](std::size_t first, std::size_t rows, const unsigned char* values) {
    for (std::size_t r = 0; r < rows; ++r)
      if (keep[first + r]) { std::memcpy(out.data() + at * shape.columns, values + r * row_bytes, row_bytes); ++at; }
  });
  return shape;
}

template <class T>
Shape visit_rows_of(hid_t loc, const std::string& name, const std::function<void(std::size_t, std::size_t, const T*)>& f,
                    const std::string& where) {
  int rank = 1;
  Shape shape;
  const Handle set = open_dataset<T>(loc, name, where, rank, shape);
  std::vector<T> aligned;  // (the decoded bytes, as values)
  for_each_chunk<T>(set.get(), name, rank, shape, where, [&](std::size_t first, std::size_t rows, const unsigned char* values) {
    aligned.resize(rows * shape.columns);
    std::memcpy(aligned.data(), values, aligned.size() * sizeof(T));
    f(first, rows, aligned.data());
  });
  return shape;
}

Handle open_attribute(hid_t loc, const std::string& name, const std::string& where) {
  if (!has_attribute(loc, name)) fail_read(where, "no attribute '" + name + "'");
  Handle attr(H5Aopen(loc, name.c_str(), H5P_DEFAULT));
  if (!attr.valid()) fail_read(where, "cannot open attribute '" + name + "': " + innermost_error());
  return attr;
}

template <class T>
void write_scalar_attribute(hid_t loc, const std::string& name, T value) {
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr(H5Acreate2(loc, name.c_str(), native_type<T>(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid() || H5Awrite(attr.get(), native_type<T>(), &value) < 0) fail_write("writing attribute " + name);
}

template <class T>
T read_scalar_attribute(hid_t loc, const std::string& name, const std::string& where) {
  Handle attr = open_attribute(loc, name, where);
  check_attribute_type<T>(attr.get(), name, where);
  Handle space(H5Aget_space(attr.get()));
  if (H5Sget_simple_extent_npoints(space.get()) != 1) fail_read(where, "attribute '" + name + "' is not a scalar");
  T value{};
  if (H5Aread(attr.get(), native_type<T>(), &value) < 0)
    fail_read(where, "attribute '" + name + "' is unreadable: " + innermost_error());
  return value;
}

}  // namespace

ChunkedDataset create_chunked_dataset(hid_t loc, const std::string& name, hid_t type, std::size_t element_bytes,
                                      std::size_t rows, std::size_t columns, const DatasetOptions& options) {
  const int rank = columns == 1 ? 1 : 2;
  hsize_t dims[2] = {rows, columns};
  hsize_t max_dims[2] = {H5S_UNLIMITED, columns};
  Handle space(H5Screate_simple(rank, dims, max_dims));
  // Chunks of about chunk_bytes, whole rows; never 0 rows (HDF5 needs a positive chunk).
  const std::size_t row_bytes = columns * element_bytes;
  ChunkedDataset out;
  out.chunk_rows = std::clamp<std::size_t>(rows, 1, std::max<std::size_t>(1, options.chunk_bytes / row_bytes));
  hsize_t chunk[2] = {out.chunk_rows, columns};
  Handle plist(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_obj_track_times(plist.get(), 0);  // no timestamps: the same data gives the same file
  H5Pset_chunk(plist.get(), rank, chunk);
  if (options.checksum) H5Pset_fletcher32(plist.get());
  if (options.deflate_level > 0) {
    out.shuffled = element_bytes > 1;
    if (out.shuffled) H5Pset_shuffle(plist.get());  // byte planes of doubles deflate far better
    H5Pset_deflate(plist.get(), static_cast<unsigned>(options.deflate_level));
  }
  out.set = Handle(H5Dcreate2(loc, name.c_str(), type, space.get(), H5P_DEFAULT, plist.get(), H5P_DEFAULT));
  if (!out.set.valid()) fail_write("creating dataset " + name);
  return out;
}

std::string innermost_error() {
  std::string text;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, take_innermost, &text);
  return text.empty() ? "unknown HDF5 error" : text;
}

namespace {

Handle crash_safe_access() {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_file_locking(fapl.get(), 0, 1);
  H5AC_cache_config_t cache{};
  cache.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  H5Pget_mdc_config(fapl.get(), &cache);
  // No evictions: dirty metadata is written only by H5Fflush/H5Fclose, so a kill between
  // two flushes leaves the previous flush's metadata as it was.
  cache.evictions_enabled = false;
  cache.incr_mode = H5C_incr__off;
  cache.flash_incr_mode = H5C_flash_incr__off;
  cache.decr_mode = H5C_decr__off;
  H5Pset_mdc_config(fapl.get(), &cache);
  return fapl;
}

}  // namespace

Handle create_crash_safe_file(const std::string& path) {
  Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
  // Allocate at the end of the file only, never in freed space: the last flushed state
  // stays intact on disk whatever the writer does next.
  H5Pset_file_space_strategy(fcpl.get(), H5F_FSPACE_STRATEGY_NONE, 0, 1);
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), crash_safe_access().get()));
  if (!file.valid()) throw std::runtime_error(path + ": cannot create HDF5 file: " + innermost_error());
  return file;
}

Handle reopen_crash_safe_file(const std::string& path) {
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDWR, crash_safe_access().get()));
  if (!file.valid()) throw std::runtime_error(path + ": cannot reopen HDF5 file: " + innermost_error());
  return file;
}

bool metadata_cache_full(hid_t file) {
  std::size_t max_size = 0, min_clean = 0, current = 0;
  int entries = 0;
  return H5Fget_mdc_size(file, &max_size, &min_clean, &current, &entries) >= 0 && current > max_size;
}

namespace {
bool g_metadata_only = false;  // set in a probe's child only
}  // namespace

bool metadata_only() { return g_metadata_only; }

void no_shutdown_at_exit() { H5dont_atexit(); }

void probe_in_child(const std::string& path, const std::function<void()>& read) {
  std::fflush(nullptr);  // nothing buffered is written twice
  fork_guard::Forking forking;  // no other thread in HDF5, each at a safe point
  const pid_t pid = fork();
  if (pid == 0) fork_guard::in_child();  // (the child _exits below, never through forking's end)
  else forking.end();
  if (pid < 0) return;  // no probe: the reading goes on unguarded, as it did before
  if (pid == 0) {
    // The child: quiet (a sanitizer's report of HDF5's own error goes nowhere), its exit
    // status the verdict; _exit, so that nothing the parent has open (an HDF5 file being
    // written) is flushed or closed from here.
    const int null_fd = ::open("/dev/null", O_WRONLY);
    if (null_fd >= 0) { dup2(null_fd, STDOUT_FILENO); dup2(null_fd, STDERR_FILENO); }
    g_metadata_only = true;
    int status = 0;
    try {
      QuietErrors quiet;
      read();
    } catch (...) {
      status = 3;  // a clean refusal: the reader gives it again, with its message
    }
    _exit(status);
  }
  // A hang counts as a crash: HDF5 walks the metadata of a few thousand objects per second
  // at the least, so 30 s plus 10 s per GB of file is ample for any file crater writes.
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  const double limit = 30.0 + (ec ? 0.0 : 10.0 * static_cast<double>(bytes) / 1e9);
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) return;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > limit) {
      kill(pid, SIGKILL);
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
      fail_read(path, "malformed HDF5 file: the HDF5 library did not finish reading its metadata in " +
                          std::to_string(static_cast<int>(limit)) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) != 0 && WEXITSTATUS(status) != 3))
    fail_read(path, "malformed HDF5 file: the HDF5 library failed on its metadata (" +
                        (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                             : "a memory error, exit status " + std::to_string(WEXITSTATUS(status))) +
                        "); not a file as crater writes it");
}

Handle open_read_only(const std::string& path) {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_file_locking(fapl.get(), 0, 1);
  if (H5Fis_hdf5(path.c_str()) <= 0)
    fail_read(path, "not a readable HDF5 file (" + innermost_error() + ")");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()));
  if (!file.valid()) fail_read(path, "cannot open as HDF5 (" + innermost_error() + ")");
  return file;
}

Handle create_group(hid_t loc, const std::string& name) {
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE));
  H5Pset_obj_track_times(gcpl.get(), 0);  // as for datasets
  Handle g(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT));
  if (!g.valid()) fail_write("creating group " + name);
  return g;
}

Handle open_group(hid_t loc, const std::string& name) {
  if (!has_link(loc, name)) return Handle();
  return Handle(H5Gopen2(loc, name.c_str(), H5P_DEFAULT));
}

bool has_link(hid_t loc, const std::string& name) { return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0; }
bool has_attribute(hid_t loc, const std::string& name) { return H5Aexists(loc, name.c_str()) > 0; }

void write_dataset(hid_t loc, const std::string& name, const double* data, std::size_t rows, std::size_t columns, const DatasetOptions& o) {
  write_dataset_of(loc, name, data, rows, columns, o);
}
void write_dataset(hid_t loc, const std::string& name, const std::int64_t* data, std::size_t rows, std::size_t columns, const DatasetOptions& o) {
  write_dataset_of(loc, name, data, rows, columns, o);
}
void write_dataset(hid_t loc, const std::string& name, const std::int32_t* data, std::size_t rows, std::size_t columns, const DatasetOptions& o) {
  write_dataset_of(loc, name, data, rows, columns, o);
}
void write_dataset(hid_t loc, const std::string& name, const std::uint8_t* data, std::size_t rows, std::size_t columns, const DatasetOptions& o) {
  write_dataset_of(loc, name, data, rows, columns, o);
}

Shape read_dataset(hid_t loc, const std::string& name, std::vector<double>& out, const std::string& where) {
  return read_dataset_of(loc, name, out, where);
}
Shape read_dataset(hid_t loc, const std::string& name, std::vector<std::int64_t>& out, const std::string& where) {
  return read_dataset_of(loc, name, out, where);
}
Shape read_dataset(hid_t loc, const std::string& name, std::vector<std::int32_t>& out, const std::string& where) {
  return read_dataset_of(loc, name, out, where);
}
Shape read_dataset(hid_t loc, const std::string& name, std::vector<std::uint8_t>& out, const std::string& where) {
  return read_dataset_of(loc, name, out, where);
}
Shape read_dataset_rows(hid_t loc, const std::string& name, std::vector<double>& out, const std::vector<std::uint8_t>& keep,
                        const std::string& where) {
  return read_rows_of(loc, name, out, keep, where);
}
Shape read_dataset_rows(hid_t loc, const std::string& name, std::vector<std::int64_t>& out, const std::vector<std::uint8_t>& keep,
                        const std::string& where) {
  return read_rows_of(loc, name, out, keep, where);
}
Shape read_dataset_rows(hid_t loc, const std::string& name, std::vector<std::int32_t>& out, const std::vector<std::uint8_t>& keep,
                        const std::string& where) {
  return read_rows_of(loc, name, out, keep, where);
}
Shape read_dataset_rows(hid_t loc, const std::string& name, std::vector<std::uint8_t>& out, const std::vector<std::uint8_t>& keep,
                        const std::string& where) {
  return read_rows_of(loc, name, out, keep, where);
}
Shape visit_dataset(hid_t loc, const std::string& name, const std::function<void(std::size_t, std::size_t, const double*)>& f,
                    const std::string& where) {
  return visit_rows_of<double>(loc, name, f, where);
}
Shape visit_dataset(hid_t loc, const std::string& name, const std::function<void(std::size_t, std::size_t, const std::int64_t*)>& f,
                    const std::string& where) {
  return visit_rows_of<std::int64_t>(loc, name, f, where);
}

void write_attribute(hid_t loc, const std::string& name, double value) { write_scalar_attribute(loc, name, value); }
void write_attribute(hid_t loc, const std::string& name, std::int64_t value) { write_scalar_attribute(loc, name, value); }

void write_attribute(hid_t loc, const std::string& name, const std::vector<double>& values) {
  hsize_t n = values.size();
  Handle space(n == 0 ? H5Screate(H5S_NULL) : H5Screate_simple(1, &n, nullptr));
  Handle attr(H5Acreate2(loc, name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attr.valid() || (n > 0 && H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, values.data()) < 0))
    fail_write("writing attribute " + name);
}

void write_attribute(hid_t loc, const std::string& name, const std::string& text) {
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), std::max<std::size_t>(1, text.size()));
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr(H5Acreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  const std::string padded = text.empty() ? std::string(1, '\0') : text;
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), padded.data()) < 0) fail_write("writing attribute " + name);
}

double read_double_attribute(hid_t loc, const std::string& name, const std::string& where) {
  return read_scalar_attribute<double>(loc, name, where);
}
std::int64_t read_int_attribute(hid_t loc, const std::string& name, const std::string& where) {
  return read_scalar_attribute<std::int64_t>(loc, name, where);
}

std::vector<double> read_double_array_attribute(hid_t loc, const std::string& name, const std::string& where) {
  Handle attr = open_attribute(loc, name, where);
  check_attribute_type<double>(attr.get(), name, where);
  Handle space(H5Aget_space(attr.get()));
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0 || static_cast<hsize_t>(n) > file_bytes(loc) / sizeof(double))
    fail_read(where, "attribute '" + name + "' claims more values than the file holds (corrupt)");
  std::vector<double> values(static_cast<std::size_t>(n));
  if (!values.empty() && H5Aread(attr.get(), H5T_NATIVE_DOUBLE, values.data()) < 0)
    fail_read(where, "attribute '" + name + "' is unreadable: " + innermost_error());
  return values;
}

std::string read_text_attribute(hid_t loc, const std::string& name, const std::string& where) {
  Handle attr = open_attribute(loc, name, where);
  Handle type(H5Aget_type(attr.get()));
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
    fail_read(where, "attribute '" + name + "' is not fixed-length text");
  Handle space(H5Aget_space(attr.get()));
  if (H5Sget_simple_extent_npoints(space.get()) != 1) fail_read(where, "attribute '" + name + "' is not one text");
  if (H5Tget_size(type.get()) > file_bytes(loc))
    fail_read(where, "attribute '" + name + "' claims more text than the file holds (corrupt)");
  std::string text(H5Tget_size(type.get()), '\0');
  Handle memtype(H5Tcopy(type.get()));
  if (H5Aread(attr.get(), memtype.get(), text.data()) < 0)
    fail_read(where, "attribute '" + name + "' is unreadable: " + innermost_error());
  text.resize(text.find('\0') == std::string::npos ? text.size() : text.find('\0'));
  return text;
}

}  // namespace crater::hdf5
