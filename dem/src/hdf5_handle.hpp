#pragma once
// A small RAII layer over the HDF5 C API: identifiers that release themselves, and failures turned
// into std::runtime_error carrying HDF5's own reason (e.g. "No such file or directory").
#include <hdf5.h>

#include <string>

namespace benderlab::dem::hdf5 {

// One HDF5 identifier (file, group, dataset, dataspace, datatype, attribute) and its release function.
class Handle {
public:
  using Closer = herr_t (*)(hid_t);

  Handle() = default;
  // Takes ownership of `id`; throws (via fail) when `id` is negative, i.e. the call that made it failed.
  Handle(hid_t id, Closer closer, const std::string& what);
  ~Handle();
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t get() const { return id_; }
  // Releases now and throws when HDF5 reports an error: a file's last writes happen when it closes,
  // so a writer must see this failure instead of losing it in a destructor.
  void close(const std::string& what);

private:
  void release() noexcept;

  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Throws std::runtime_error("<what>: <innermost HDF5 message>"). Call it right after the failed HDF5
// call: the next call clears HDF5's error stack.
[[noreturn]] void fail(const std::string& what);
// fail(what) when an HDF5 call returned a negative status.
void check(herr_t status, const std::string& what);

// Keeps HDF5 from printing its error stack to stderr while alive; failures reach the caller once,
// as exceptions. Restores the previous handler on destruction.
class QuietErrors {
public:
  QuietErrors();
  ~QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

private:
  H5E_auto2_t previous_ = nullptr;
  void* previous_data_ = nullptr;
};

} // namespace benderlab::dem::hdf5
