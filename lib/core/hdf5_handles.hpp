// Owning wrappers around HDF5 C API identifiers (files, groups, datasets,
// attributes, dataspaces, datatypes, property lists): each closes its identifier
// exactly once, so that no early return or exception leaks an open object.
#pragma once

#include <hdf5.h>

#include <utility>

namespace anisogran::hdf5 {

class Handle {
 public:
  using Closer = herr_t (*)(hid_t);

  Handle() = default;
  // Takes ownership of id (negative ids, HDF5's failure value, own nothing).
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Handle() { close(); }
  Handle(Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      close();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

  // Closes now; returns the closer's status (negative on failure, e.g. a file
  // whose final flush failed) so that writers can report it.
  herr_t close() {
    herr_t status = 0;
    if (id_ >= 0) status = closer_(id_);
    id_ = H5I_INVALID_HID;
    return status;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

inline Handle file_handle(hid_t id) { return {id, H5Fclose}; }
inline Handle group_handle(hid_t id) { return {id, H5Gclose}; }
inline Handle dataset_handle(hid_t id) { return {id, H5Dclose}; }
inline Handle attribute_handle(hid_t id) { return {id, H5Aclose}; }
inline Handle dataspace_handle(hid_t id) { return {id, H5Sclose}; }
inline Handle datatype_handle(hid_t id) { return {id, H5Tclose}; }
inline Handle property_list_handle(hid_t id) { return {id, H5Pclose}; }

}  // namespace anisogran::hdf5
