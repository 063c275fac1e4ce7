#include "io/safe_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "core/error.hpp"

namespace sphs::io {

SafeFile::SafeFile(std::filesystem::path final_path) : final_(std::move(final_path)) {
  // Appending (not "." + name) sidesteps GCC 12's false -Wrestrict on operator+.
  std::string hidden(".");
  hidden += final_.filename().string();
  hidden += ".partial";
  temp_ = final_.parent_path() / hidden;
}

SafeFile::~SafeFile() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void SafeFile::commit() {
  // Data must be on disk before the rename makes it visible (crash after rename).
  const int fd = ::open(temp_.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw RunError("cannot flush " + temp_.string() + ": " + why);
  }
  ::close(fd);
  std::error_code ec;
  std::filesystem::rename(temp_, final_, ec);
  if (ec)
    throw RunError("cannot rename " + temp_.string() + " to " + final_.string() + ": " +
                   ec.message());
  committed_ = true;
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  SafeFile file(path);
  {
    std::ofstream out(file.temp_path(), std::ios::binary | std::ios::trunc);
    if (!out) {
      const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
      throw InputError("output folder " + folder.string() + ": cannot create " +
                       file.temp_path().string());
    }
    out << text;
    out.close();
    if (!out) throw RunError("writing " + path.string() + " failed (disk full or I/O error?)");
  }
  file.commit();
}

void ensure_writable_folder(const std::filesystem::path& folder) {
  const std::filesystem::path dir = folder.empty() ? std::filesystem::path(".") : folder;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError("output folder " + dir.string() + ": cannot create it (" +
                     (ec ? ec.message() : std::string("not a directory")) + ")");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError("output folder " + dir.string() + ": not writable (" + std::strerror(errno) +
                     ")");
}

}  // namespace sphs::io
