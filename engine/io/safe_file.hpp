// Write-to-temporary-then-rename: the file appears under its final name only
// once complete. The temporary lives in the same folder (rename is atomic only
// within one file system) and is hidden (dot prefix) so tools globbing for
// snapshots never pick it up. If the writer throws, the destructor removes it;
// if the process dies, only the hidden temporary is left behind.
#pragma once

#include <filesystem>
#include <string>

namespace sphs::io {

class SafeFile {
 public:
  explicit SafeFile(std::filesystem::path final_path);
  SafeFile(const SafeFile&) = delete;
  SafeFile& operator=(const SafeFile&) = delete;
  ~SafeFile();

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& final_path() const { return final_; }
  // fsync the temporary, then rename it to the final name. Throws RunError.
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

// `text` as the whole file `path`, through a SafeFile: a temporary that cannot be created
// is an InputError naming the folder; checked after closing, a full disk is a RunError,
// never a silently truncated file.
void write_text_file(const std::filesystem::path& path, const std::string& text);

// Creates `folder` (and parents) if needed; InputError naming it if impossible
// or not writable.
void ensure_writable_folder(const std::filesystem::path& folder);

}  // namespace sphs::io
