// HDF5 C API helpers: see hdf5_file.hpp for why each file option is set.
#include "io/hdf5_file.hpp"

#include <algorithm>
#include <stdexcept>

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

template <class T>
void write_dataset_of(hid_t loc, const std::string& name, const T* data, std::size_t rows, std::size_t columns,
                      const DatasetOptions& options) {
  const ChunkedDataset set = create_chunked_dataset(loc, name, native_type<T>(), sizeof(T), rows, columns, options);
  if (rows > 0 && H5Dwrite(set.set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail_write("writing dataset " + name);
}

template <class T>
Shape read_dataset_of(hid_t loc, const std::string& name, std::vector<T>& out, const std::string& where) {
  if (!has_link(loc, name)) fail_read(where, "no dataset '" + name + "'");
  Handle set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT));
  if (!set.valid()) fail_read(where, "cannot open dataset '" + name + "': " + innermost_error());
  Handle space(H5Dget_space(set.get()));
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2) fail_read(where, "dataset '" + name + "' has rank " + std::to_string(rank) + ", expected 1 or 2");
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  Shape shape{dims[0], rank == 2 ? dims[1] : 1};
  out.resize(shape.rows * shape.columns);
  if (!out.empty() && H5Dread(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail_read(where, "dataset '" + name + "' is unreadable (corrupt or truncated): " + innermost_error());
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
  Handle space(H5Aget_space(attr.get()));
  std::vector<double> values(static_cast<std::size_t>(std::max<hssize_t>(0, H5Sget_simple_extent_npoints(space.get()))));
  if (!values.empty() && H5Aread(attr.get(), H5T_NATIVE_DOUBLE, values.data()) < 0)
    fail_read(where, "attribute '" + name + "' is unreadable: " + innermost_error());
  return values;
}

std::string read_text_attribute(hid_t loc, const std::string& name, const std::string& where) {
  Handle attr = open_attribute(loc, name, where);
  Handle type(H5Aget_type(attr.get()));
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0)
    fail_read(where, "attribute '" + name + "' is not fixed-length text");
  std::string text(H5Tget_size(type.get()), '\0');
  Handle memtype(H5Tcopy(type.get()));
  if (H5Aread(attr.get(), memtype.get(), text.data()) < 0)
    fail_read(where, "attribute '" + name + "' is unreadable: " + innermost_error());
  text.resize(text.find('\0') == std::string::npos ? text.size() : text.find('\0'));
  return text;
}

}  // namespace crater::hdf5
