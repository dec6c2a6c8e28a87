#include "hdf5_atomic_file.hpp"

#include "hdf5_dataset.hpp"
#include "hdf5_handle.hpp"

#include <unistd.h>

#include <stdexcept>
#include <string>
#include <system_error>

namespace benderlab::dem::hdf5 {

void write_file_atomically(const std::filesystem::path& file, const std::function<void(hid_t)>& write) {
  const std::filesystem::path temporary = file.string() + ".tmp-" + std::to_string(::getpid());
  const QuietErrors quiet;
  try {
    {
      Handle out = create_file(temporary);
      write(out.get());
      out.close("cannot complete the HDF5 file");
    }
    std::error_code error;
    std::filesystem::rename(temporary, file, error);
    if (error) throw std::runtime_error("cannot rename '" + temporary.string() + "' to it: " + error.message());
  } catch (...) {
    // The HDF5 file was closed when its handle went out of scope, so the name can go.
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
}

} // namespace benderlab::dem::hdf5
