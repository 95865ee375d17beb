#include "common/util/atomic_file.h"

#include <fstream>
#include <string>
#include <system_error>

#include <unistd.h>

#include "common/util/error.h"
#include "common/util/interrupt_cleanup.h"

namespace duo {

std::filesystem::path temporary_path_for(const std::filesystem::path& path) {
  std::string name = path.filename().string();
  name.insert(name.begin(), '.');
  name += ".tmp";
  name += std::to_string(::getpid());
  return path.parent_path() / name;
}

void write_text_atomically(const std::filesystem::path& path, std::string_view text) {
  const auto tmp = temporary_path_for(path);
  const PendingOutput pending(tmp);
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(text.data(), std::streamsize(text.size()));
    out.close();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      throw RuntimeFailure(path.string() + ": cannot write");
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw RuntimeFailure(path.string() + ": cannot rename into place: " + ec.message());
  }
}

}  // namespace duo
