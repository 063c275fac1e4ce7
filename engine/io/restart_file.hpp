// Restart files (checkpoints): a fixed header, then the payload the engine and
// the run loop write through StateWriter (core/state_archive.hpp).
//
// Layout (little or big endian as the machine; the header records which):
//   offset  0  char[8]  magic "SPHSRST\n"
//           8  u32      format version (restart_format_version)
//          12  u32      byte-order mark 0x01020304
//          16  u64      payload length in bytes
//          24  u32      CRC-32 of the payload
//          28  u32      0 (reserved)
//          32  u32      CRC-32 of bytes 0..31 (the header itself)
//          36  u32      0 (reserved)
//          40  payload
// CRC-32 is the IEEE 802.3 polynomial (zlib's crc32, Python's zlib.crc32).
//
// A reader checks the whole file before anything is parsed, so a truncated,
// corrupted, foreign or other-version file is one clear InputError and never
// a half-restored run. A writer writes a hidden temporary, fsyncs it, and only
// then moves the current checkpoint to <file>.prev and the new one into place:
// at every moment a complete checkpoint exists under <file> (and, after the
// second one, the one before it under <file>.prev).
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "core/state_archive.hpp"

namespace sphs::io {

inline constexpr std::uint32_t restart_format_version = 2;

// CRC-32 update: crc32_update(0, data, n) is the CRC of n bytes; chains over pieces.
std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t n);

// <folder>/<basename>.rst
std::filesystem::path restart_file_path(const std::filesystem::path& folder,
                                        const std::string& basename);
// <file>.prev: the checkpoint before the current one.
std::filesystem::path previous_restart_path(const std::filesystem::path& file);

class RestartFileWriter final : public StateWriter {
 public:
  // Creates the hidden temporary <folder>/.<name>.partial. RunError if impossible.
  explicit RestartFileWriter(std::filesystem::path file);
  RestartFileWriter(const RestartFileWriter&) = delete;
  RestartFileWriter& operator=(const RestartFileWriter&) = delete;
  // Without commit(): the temporary is removed, the earlier checkpoints stay as they were.
  ~RestartFileWriter() override;

  void write_bytes(const void* data, std::size_t n) override;
  // Completes the header, flushes and fsyncs the temporary, keeps the current
  // checkpoint as <file>.prev, renames the temporary to <file>. RunError on
  // failure (disk full, ...), which leaves the earlier checkpoints untouched.
  void commit();

  const std::filesystem::path& file() const { return file_; }
  std::uint64_t bytes() const { return bytes_; }

 private:
  [[noreturn]] void fail(const std::string& what);

  std::filesystem::path file_, temp_;
  std::FILE* out_ = nullptr;
  std::uint64_t bytes_ = 0;
  std::uint32_t crc_ = 0;
  bool committed_ = false;
};

class RestartFileReader final : public StateReader {
 public:
  // Opens `file` and verifies it (magic, header checksum, byte order, format
  // version, length, payload checksum). InputError naming the file otherwise.
  explicit RestartFileReader(const std::filesystem::path& file);
  RestartFileReader(const RestartFileReader&) = delete;
  RestartFileReader& operator=(const RestartFileReader&) = delete;

  void read_bytes(void* data, std::size_t n) override;
  std::uint64_t remaining() const override { return payload_ - consumed_; }
  const std::string& source() const override { return source_; }
  // InputError unless the whole payload has been read (a reader out of step with the writer).
  void finish() const;

 private:
  std::string source_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> in_{nullptr, &std::fclose};
  std::uint64_t payload_ = 0, consumed_ = 0;
};

}  // namespace sphs::io
