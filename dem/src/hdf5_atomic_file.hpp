#pragma once
// An HDF5 file that appears whole or not at all: written under a temporary name beside the target
// and renamed once closed without error; on any failure the temporary file is removed and the
// exception passes on (the target is left as it was).
#include <hdf5.h>

#include <filesystem>
#include <functional>

namespace benderlab::dem::hdf5 {

void write_file_atomically(const std::filesystem::path& file, const std::function<void(hid_t file)>& write);

} // namespace benderlab::dem::hdf5
