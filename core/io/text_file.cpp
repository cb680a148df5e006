#include "core/io/text_file.h"

#include <fstream>
#include <stdexcept>

namespace parallax {

void write_atomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();  // the last bytes reach the disk here: a full disk fails here, not before
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write (disk full?)");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace parallax
