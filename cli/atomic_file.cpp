#include "atomic_file.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace benderlab::cli {

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path partial = std::filesystem::path(path).concat(".partial");
  bool written = false;
  {
    std::ofstream out(partial, std::ios::binary);
    out << text;
    out.close(); // the last bytes reach the disk here: a full disk shows at close, not at <<
    written = !out.fail();
  }
  std::error_code ec;
  if (written) std::filesystem::rename(partial, path, ec);
  if (!written || ec) {
    std::filesystem::remove(partial, ec);
    throw std::runtime_error(path.string() + ": cannot write" + (ec ? ": " + ec.message() : " (disk full?)"));
  }
}

} // namespace benderlab::cli
