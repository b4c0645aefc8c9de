#include "core/hdf5_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/provenance.hpp"
#include "core/types.hpp"

namespace anisogran::hdf5 {

namespace fs = std::filesystem;

namespace {

constexpr const char* kParentGroup = "/provenance/parent_sha256";
constexpr const char* kRunGroup = "/run";

// Our messages replace HDF5's, which would otherwise print a stack trace on
// stderr for every failed call (including the ones we expect, e.g. probing).
void silence_automatic_error_printing() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

herr_t keep_description(unsigned, const H5E_error2_t* error, void* data) {
  if (error->desc != nullptr && *error->desc != '\0')
    *static_cast<std::string*>(data) = error->desc;
  return 0;
}

// The innermost message of HDF5's error stack (where the problem was found),
// as " (HDF5: ...)", or "" when the stack is empty. Call right after the
// failed HDF5 call: the next call clears the stack.
std::string detail() {
  std::string innermost;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, keep_description, &innermost);
  return innermost.empty() ? "" : " (HDF5: " + innermost + ")";
}

std::string dataset_label(const std::string& dataset) { return "dataset " + dataset; }
std::string attribute_label(const std::string& object, const std::string& name) {
  return "attribute '" + name + "' of " + object;
}

std::string describe_type(hid_t type) {
  const std::string bits = std::to_string(8 * H5Tget_size(type));
  switch (H5Tget_class(type)) {
    case H5T_INTEGER:
      return (H5Tget_sign(type) == H5T_SGN_NONE ? "uint" : "int") + bits;
    case H5T_FLOAT:
      return "float" + bits;
    case H5T_STRING:
      return "a string";
    case H5T_COMPOUND:
      return "a compound type";
    case H5T_ENUM:
      return "an enum";
    case H5T_ARRAY:
      return "an array type";
    default:
      return "a non-numeric type";
  }
}

bool is_float64(hid_t type) { return H5Tget_class(type) == H5T_FLOAT && H5Tget_size(type) == 8; }
bool is_int64(hid_t type) {
  return H5Tget_class(type) == H5T_INTEGER && H5Tget_size(type) == 8 &&
         H5Tget_sign(type) == H5T_SGN_2;
}

// Variable-length UTF-8 strings: what h5py writes for Python str.
Handle string_type() {
  Handle type = datatype_handle(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

// Reads every string of a dataspace, whether stored with variable or fixed
// length (files written by other programs may use either). read performs
// H5Aread or H5Dread with the given memory type; false if it failed.
bool read_strings(hid_t file_type, hid_t space, const std::function<herr_t(hid_t, void*)>& read,
                  std::vector<std::string>& strings) {
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  if (count < 0) return false;
  strings.assign(static_cast<std::size_t>(count), std::string());
  if (count == 0) return true;
  Handle memory_type = datatype_handle(H5Tcopy(file_type));
  if (H5Tis_variable_str(file_type) > 0) {
    std::vector<char*> buffer(strings.size(), nullptr);
    if (read(memory_type.get(), buffer.data()) < 0) return false;
    for (std::size_t i = 0; i < buffer.size(); ++i)
      if (buffer[i] != nullptr) strings[i] = buffer[i];
    H5Dvlen_reclaim(memory_type.get(), space, H5P_DEFAULT, buffer.data());
    return true;
  }
  const std::size_t size = H5Tget_size(file_type);
  std::vector<char> buffer(size * strings.size(), '\0');
  if (read(memory_type.get(), buffer.data()) < 0) return false;
  const bool space_padded = H5Tget_strpad(file_type) == H5T_STR_SPACEPAD;
  for (std::size_t i = 0; i < strings.size(); ++i) {
    std::string text(buffer.data() + i * size, size);
    text.resize(text.find('\0') == std::string::npos ? size : text.find('\0'));
    if (space_padded) text.erase(text.find_last_not_of(' ') + 1);
    strings[i] = text;
  }
  return true;
}

std::vector<hsize_t> shape_of(hid_t space) {
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> shape(static_cast<std::size_t>(rank < 0 ? 0 : rank));
  if (rank > 0) H5Sget_simple_extent_dims(space, shape.data(), nullptr);
  return shape;
}

herr_t collect_attribute_name(hid_t, const char* name, const H5A_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}

bool is_sha256_hex(const std::string& text) {
  return text.size() == 64 && text.find_first_not_of("0123456789abcdef") == std::string::npos;
}

// Deflate, the filter HDF5 files carry, compresses at best about 1032:1 (runs of one byte).
constexpr double kMaximumCompressionRatio = 1100;

// The values a dataset declares must fit in its file before they are allocated: stored as is
// (as anisogran writes them), their bytes are in the file; compressed, at most
// kMaximumCompressionRatio times the file's size. A damaged or forged extent (N = 1e12 in a
// 47 kB file) is refused naming the dataset, instead of an allocation of terabytes
// (std::bad_alloc) or a long read of fill values.
void check_declared_size(const FileReader& reader, hid_t dataset, const std::string& name,
                         const std::vector<hsize_t>& shape, std::size_t value_size) {
  double bytes = static_cast<double>(value_size);  // in double: a forged shape may overflow
  for (const hsize_t extent : shape) bytes *= static_cast<double>(extent);
  const Handle creation = property_list_handle(H5Dget_create_plist(dataset));
  const bool filtered = creation.valid() && H5Pget_nfilters(creation.get()) > 0;
  const double room =
      static_cast<double>(reader.file_size()) * (filtered ? kMaximumCompressionRatio : 1.0);
  if (bytes > room) {
    std::ostringstream problem;
    problem << "declares shape " << describe_shape(shape) << " (" << bytes
            << " bytes), more than the file's " << reader.file_size() << " bytes can hold"
            << (filtered ? " compressed" : "") << " (damaged or forged?)";
    reader.fail(dataset_label(name), problem.str());
  }
}

}  // namespace

// ---------------------------------------------------------------- reading

std::string describe_shape(const std::vector<hsize_t>& shape) {
  if (shape.empty()) return "a scalar";
  std::string text = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i > 0) text += ",";
    text += std::to_string(shape[i]);
  }
  return text + "]";
}

FileReader::FileReader(const std::string& path, const std::string& expected_format,
                       int expected_version, int oldest_version)
    : path_(path) {
  silence_automatic_error_printing();
  std::error_code error;
  if (!fs::exists(path, error)) throw Error(path + ": no such file");
  if (fs::is_directory(path, error)) throw Error(path + ": is a folder, expected an HDF5 file");
  file_size_ = fs::file_size(path, error);
  if (error || file_size_ == 0) throw Error(path + ": file is empty, expected an HDF5 file");
  if (!std::ifstream(path, std::ios::binary))
    throw Error(path + ": cannot be read (permission denied?)");
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw Error(path + ": not an HDF5 file (no HDF5 signature; expected a " + expected_format +
                " file)");
  file_ = file_handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!file_.valid())
    throw Error(path + ": cannot open the HDF5 file: truncated or damaged" + detail());

  const std::string format = string_attribute("/", "format");
  if (format != expected_format)
    fail(attribute_label("/", "format"),
         "expected \"" + expected_format + "\", found \"" + format + "\"");
  const std::int64_t version = integer_attribute("/", "format_version");
  if (version > expected_version)
    fail(attribute_label("/", "format_version"),
         std::to_string(version) + " is newer than this build reads (" +
             std::to_string(expected_version) + "); update anisogran");
  const int oldest = oldest_version > 0 ? oldest_version : expected_version;
  if (version < oldest)
    fail(attribute_label("/", "format_version"),
         "expected " +
             (oldest == expected_version
                  ? std::to_string(expected_version)
                  : std::to_string(oldest) + " to " + std::to_string(expected_version)) +
             ", found " + std::to_string(version));
  version_ = version;
}

void FileReader::fail(const std::string& object, const std::string& problem) const {
  throw Error(path_ + ": " + object + ": " + problem);
}

bool FileReader::exists(const std::string& object) const {
  if (object == "/") return true;
  for (std::size_t end = object.find('/', 1);; end = object.find('/', end + 1)) {
    const std::string prefix = object.substr(0, end);
    if (H5Lexists(file_.get(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (end == std::string::npos) return true;
  }
}

Handle FileReader::open_dataset(const std::string& dataset) const {
  if (!exists(dataset)) fail(dataset_label(dataset), "missing");
  Handle handle = dataset_handle(H5Dopen2(file_.get(), dataset.c_str(), H5P_DEFAULT));
  if (!handle.valid()) fail(dataset_label(dataset), "is not a readable dataset" + detail());
  return handle;
}

Handle FileReader::open_attribute(const std::string& object, const std::string& name) const {
  if (!exists(object)) fail("group " + object, "missing");
  const htri_t present = H5Aexists_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT);
  if (present < 0) fail(attribute_label(object, name), "cannot be looked up" + detail());
  if (present == 0) fail(attribute_label(object, name), "missing");
  Handle attribute = attribute_handle(
      H5Aopen_by_name(file_.get(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attribute.valid()) fail(attribute_label(object, name), "cannot be opened" + detail());
  return attribute;
}

std::vector<std::string> FileReader::attribute_names(const std::string& object) const {
  if (!exists(object)) fail("group " + object, "missing");
  Handle handle{H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), H5Oclose};
  if (!handle.valid()) fail(object, "cannot be opened" + detail());
  std::vector<std::string> names;
  if (H5Aiterate2(handle.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_attribute_name,
                  &names) < 0)
    fail(object, "cannot list its attributes" + detail());
  return names;
}

std::vector<std::string> FileReader::string_array_attribute(const std::string& object,
                                                            const std::string& name) const {
  Handle attribute = open_attribute(object, name);
  Handle type = datatype_handle(H5Aget_type(attribute.get()));
  if (H5Tget_class(type.get()) != H5T_STRING)
    fail(attribute_label(object, name), "expected strings, found " + describe_type(type.get()));
  Handle space = dataspace_handle(H5Aget_space(attribute.get()));
  std::vector<std::string> strings;
  const auto read = [&](hid_t memory_type, void* buffer) {
    return H5Aread(attribute.get(), memory_type, buffer);
  };
  if (!read_strings(type.get(), space.get(), read, strings))
    fail(attribute_label(object, name), "cannot be read" + detail());
  return strings;
}

std::string FileReader::string_attribute(const std::string& object, const std::string& name) const {
  const std::vector<std::string> strings = string_array_attribute(object, name);
  if (strings.size() != 1)
    fail(attribute_label(object, name),
         "expected one string, found " + std::to_string(strings.size()));
  return strings.front();
}

std::int64_t FileReader::integer_attribute(const std::string& object,
                                           const std::string& name) const {
  Handle attribute = open_attribute(object, name);
  Handle type = datatype_handle(H5Aget_type(attribute.get()));
  if (H5Tget_class(type.get()) != H5T_INTEGER)
    fail(attribute_label(object, name), "expected an integer, found " + describe_type(type.get()));
  Handle space = dataspace_handle(H5Aget_space(attribute.get()));
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    fail(attribute_label(object, name), "expected a single integer");
  std::int64_t value = 0;
  if (H5Aread(attribute.get(), H5T_NATIVE_INT64, &value) < 0)
    fail(attribute_label(object, name), "cannot be read as int64" + detail());
  return value;
}

double FileReader::float_attribute(const std::string& object, const std::string& name) const {
  Handle attribute = open_attribute(object, name);
  Handle type = datatype_handle(H5Aget_type(attribute.get()));
  if (H5Tget_class(type.get()) != H5T_FLOAT)
    fail(attribute_label(object, name),
         "expected a floating-point number, found " + describe_type(type.get()));
  Handle space = dataspace_handle(H5Aget_space(attribute.get()));
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    fail(attribute_label(object, name), "expected a single number");
  double value = 0.0;
  if (H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value) < 0)
    fail(attribute_label(object, name), "cannot be read" + detail());
  return value;
}

std::string FileReader::string_dataset(const std::string& dataset) const {
  Handle handle = open_dataset(dataset);
  Handle type = datatype_handle(H5Dget_type(handle.get()));
  if (H5Tget_class(type.get()) != H5T_STRING)
    fail(dataset_label(dataset), "expected a string, found " + describe_type(type.get()));
  Handle space = dataspace_handle(H5Dget_space(handle.get()));
  check_declared_size(*this, handle.get(), dataset, shape_of(space.get()), H5Tget_size(type.get()));
  std::vector<std::string> strings;
  const auto read = [&](hid_t memory_type, void* buffer) {
    return H5Dread(handle.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
  };
  if (!read_strings(type.get(), space.get(), read, strings))
    fail(dataset_label(dataset), "cannot be read (file truncated or damaged?)" + detail());
  if (strings.size() != 1)
    fail(dataset_label(dataset), "expected one string, found " + std::to_string(strings.size()));
  return strings.front();
}

namespace {

template <typename T>
Array<T> read_numeric(const FileReader& reader, hid_t dataset, const std::string& name,
                      bool (*accepts)(hid_t), const char* expected, hid_t memory_type) {
  Handle type = datatype_handle(H5Dget_type(dataset));
  if (!accepts(type.get()))
    reader.fail(dataset_label(name),
                std::string("expected ") + expected + ", found " + describe_type(type.get()));
  Handle space = dataspace_handle(H5Dget_space(dataset));
  if (H5Sget_simple_extent_type(space.get()) == H5S_NULL)
    reader.fail(dataset_label(name), "has no values (null dataspace)");
  Array<T> array;
  array.shape = shape_of(space.get());
  check_declared_size(reader, dataset, name, array.shape, sizeof(T));
  const hsize_t count =
      std::accumulate(array.shape.begin(), array.shape.end(), hsize_t{1}, std::multiplies<>());
  array.values.resize(count);
  if (count > 0 &&
      H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, array.values.data()) < 0)
    reader.fail(dataset_label(name), "cannot be read (file truncated or damaged?)" + detail());
  return array;
}

}  // namespace

Array<double> FileReader::float64_dataset(const std::string& dataset) const {
  Handle handle = open_dataset(dataset);
  return read_numeric<double>(*this, handle.get(), dataset, is_float64, "float64",
                              H5T_NATIVE_DOUBLE);
}

Array<std::int64_t> FileReader::int64_dataset(const std::string& dataset) const {
  Handle handle = open_dataset(dataset);
  return read_numeric<std::int64_t>(*this, handle.get(), dataset, is_int64, "int64",
                                    H5T_NATIVE_INT64);
}

Provenance FileReader::provenance() const {
  Provenance provenance;
  provenance.tool = string_attribute("/", "tool");
  provenance.tool_version = string_attribute("/", "tool_version");
  provenance.command_line = string_attribute("/", "command_line");
  provenance.created = string_attribute("/", "created");
  if (exists(kRunGroup))
    for (const auto& name : attribute_names(kRunGroup))
      provenance.run_record[name] = float_attribute(kRunGroup, name);
  for (const auto& input : attribute_names(kParentGroup)) {
    const std::string hash = string_attribute(kParentGroup, input);
    if (!is_sha256_hex(hash))
      fail(attribute_label(kParentGroup, input),
           "expected 64 lower-case hex digits (SHA-256), found \"" + hash + "\"");
    provenance.parent_sha256[input] = hash;
  }
  return provenance;
}

// ---------------------------------------------------------------- writing

FileWriter::FileWriter(const std::string& file_path, const std::string& reported_path)
    : file_path_(file_path), reported_path_(reported_path) {
  silence_automatic_error_printing();
  // In memory: grows in steps of 1 MiB, never written by HDF5 (close() writes the image).
  Handle access = property_list_handle(H5Pcreate(H5P_FILE_ACCESS));
  if (!access.valid() || H5Pset_fapl_core(access.get(), 1 << 20, 0) < 0)
    throw Error(reported_path + ": cannot set up the file in memory" + detail());
  file_ = file_handle(H5Fcreate(file_path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, access.get()));
  if (!file_.valid()) throw Error(reported_path + ": cannot create the file" + detail());
}

void FileWriter::fail(const std::string& object, const std::string& problem) const {
  throw Error(reported_path_ + ": " + object + ": " + problem);
}

Handle FileWriter::open_object(const std::string& object) const {
  Handle handle{H5Oopen(file_.get(), object.c_str(), H5P_DEFAULT), H5Oclose};
  if (!handle.valid()) fail(object, "cannot be opened" + detail());
  return handle;
}

namespace {

// Link creation that makes missing parent groups ("/particles" for "/particles/id").
Handle intermediate_groups() {
  Handle list = property_list_handle(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(list.get(), 1);
  return list;
}

}  // namespace

void FileWriter::group(const std::string& name) {
  Handle links = intermediate_groups();
  Handle handle =
      group_handle(H5Gcreate2(file_.get(), name.c_str(), links.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!handle.valid()) fail("group " + name, "cannot be created" + detail());
}

void FileWriter::string_array_attribute(const std::string& object, const std::string& name,
                                        const std::vector<std::string>& values) {
  Handle target = open_object(object);
  Handle type = string_type();
  const hsize_t count = values.size();
  Handle space = dataspace_handle(H5Screate_simple(1, &count, nullptr));
  Handle attribute = attribute_handle(
      H5Acreate2(target.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  std::vector<const char*> pointers;
  for (const auto& value : values) pointers.push_back(value.c_str());
  if (!attribute.valid() ||
      (!pointers.empty() && H5Awrite(attribute.get(), type.get(), pointers.data()) < 0))
    fail(attribute_label(object, name), "cannot be written" + detail());
}

void FileWriter::string_attribute(const std::string& object, const std::string& name,
                                  const std::string& value) {
  Handle target = open_object(object);
  Handle type = string_type();
  Handle space = dataspace_handle(H5Screate(H5S_SCALAR));
  Handle attribute = attribute_handle(
      H5Acreate2(target.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
  const char* pointer = value.c_str();
  if (!attribute.valid() || H5Awrite(attribute.get(), type.get(), &pointer) < 0)
    fail(attribute_label(object, name), "cannot be written" + detail());
}

namespace {

void write_scalar_attribute(const FileWriter& writer, hid_t target, const std::string& object,
                            const std::string& name, hid_t file_type, hid_t memory_type,
                            const void* value) {
  Handle space = dataspace_handle(H5Screate(H5S_SCALAR));
  Handle attribute = attribute_handle(
      H5Acreate2(target, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!attribute.valid() || H5Awrite(attribute.get(), memory_type, value) < 0)
    writer.fail(attribute_label(object, name), "cannot be written" + detail());
}

}  // namespace

void FileWriter::integer_attribute(const std::string& object, const std::string& name,
                                   std::int64_t value) {
  Handle target = open_object(object);
  write_scalar_attribute(*this, target.get(), object, name, H5T_STD_I64LE, H5T_NATIVE_INT64,
                         &value);
}

void FileWriter::float_attribute(const std::string& object, const std::string& name, double value) {
  Handle target = open_object(object);
  write_scalar_attribute(*this, target.get(), object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                         &value);
}

void FileWriter::string_dataset(const std::string& dataset, const std::string& value) {
  Handle links = intermediate_groups();
  Handle type = string_type();
  Handle space = dataspace_handle(H5Screate(H5S_SCALAR));
  Handle handle = dataset_handle(H5Dcreate2(file_.get(), dataset.c_str(), type.get(), space.get(),
                                            links.get(), H5P_DEFAULT, H5P_DEFAULT));
  const char* pointer = value.c_str();
  if (!handle.valid() ||
      H5Dwrite(handle.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &pointer) < 0)
    fail(dataset_label(dataset), "cannot be written" + detail());
}

namespace {

void write_numeric(const FileWriter& writer, hid_t file, const std::string& dataset,
                   const void* values, std::size_t count, const std::vector<hsize_t>& shape,
                   hid_t file_type, hid_t memory_type) {
  const hsize_t expected =
      std::accumulate(shape.begin(), shape.end(), hsize_t{1}, std::multiplies<>());
  if (expected != count)
    writer.fail(dataset_label(dataset),
                std::to_string(count) + " values do not fill shape " + describe_shape(shape));
  Handle links = intermediate_groups();
  Handle space =
      dataspace_handle(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr));
  Handle handle = dataset_handle(H5Dcreate2(file, dataset.c_str(), file_type, space.get(),
                                            links.get(), H5P_DEFAULT, H5P_DEFAULT));
  if (!handle.valid()) writer.fail(dataset_label(dataset), "cannot be created" + detail());
  // HDF5 refuses a null buffer even for zero values, and there is nothing to write.
  if (count > 0 && H5Dwrite(handle.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) < 0)
    writer.fail(dataset_label(dataset), "cannot be written" + detail());
}

}  // namespace

void FileWriter::float64_dataset(const std::string& dataset, const std::vector<double>& values,
                                 const std::vector<hsize_t>& shape) {
  write_numeric(*this, file_.get(), dataset, values.data(), values.size(), shape, H5T_IEEE_F64LE,
                H5T_NATIVE_DOUBLE);
}

void FileWriter::int64_dataset(const std::string& dataset,
                               const std::vector<std::int64_t>& values) {
  write_numeric(*this, file_.get(), dataset, values.data(), values.size(), {values.size()},
                H5T_STD_I64LE, H5T_NATIVE_INT64);
}

void FileWriter::close() {
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0)
    throw Error(reported_path_ + ": cannot complete the file" + detail());
  const ssize_t size = H5Fget_file_image(file_.get(), nullptr, 0);
  if (size < 0) throw Error(reported_path_ + ": cannot complete the file" + detail());
  std::vector<char> image(static_cast<std::size_t>(size));
  if (H5Fget_file_image(file_.get(), image.data(), image.size()) != size)
    throw Error(reported_path_ + ": cannot complete the file" + detail());
  if (file_.close() < 0) throw Error(reported_path_ + ": cannot complete the file" + detail());

  const int descriptor = ::open(file_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (descriptor < 0)
    throw Error(reported_path_ + ": cannot create the file: " + std::strerror(errno));
  std::size_t written = 0;
  while (written < image.size()) {
    const ssize_t n = ::write(descriptor, image.data() + written, image.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int saved = n < 0 ? errno : ENOSPC;
      ::close(descriptor);
      throw Error(reported_path_ + ": cannot write: " + std::strerror(saved));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(descriptor) != 0)
    throw Error(reported_path_ + ": cannot write: " + std::strerror(errno));
}

void write_file(const std::string& path, const std::string& format, int format_version,
                const Provenance& provenance, const std::function<void(FileWriter&)>& fill) {
  std::vector<std::string> inputs;
  for (const auto& [input, hash] : provenance.parent_sha256) inputs.push_back(input);
  refuse_to_overwrite_inputs(path, inputs);
  if (provenance.tool.empty() || provenance.created.empty())
    throw Error(path + ": provenance has no tool or creation time (fill it with make_provenance)");
  std::map<std::string, double> run_record = provenance.run_record;
  run_record["wall_time_s"] = seconds_since_start();
  for (const auto& [name, value] : run_record)
    if (!std::isfinite(value))
      throw Error(path + ": refusing to write: run record " + name + " is " +
                  std::to_string(value) + " (expected a finite number)");
  write_file_atomically(path, [&](const std::string& temporary) {
    FileWriter writer(temporary, path);
    writer.string_attribute("/", "format", format);
    writer.integer_attribute("/", "format_version", format_version);
    writer.string_attribute("/", "tool", provenance.tool);
    writer.string_attribute("/", "tool_version", provenance.tool_version);
    writer.string_attribute("/", "command_line", provenance.command_line);
    writer.string_attribute("/", "created", provenance.created);
    writer.group(kParentGroup);
    for (const auto& [input, hash] : provenance.parent_sha256)
      writer.string_attribute(kParentGroup, input, hash);
    writer.group(kRunGroup);
    for (const auto& [name, value] : run_record) writer.float_attribute(kRunGroup, name, value);
    fill(writer);
    writer.close();
  });
}

}  // namespace anisogran::hdf5
