#include "io/restart_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <system_error>
#include <vector>

#include "core/error.hpp"

namespace sphs::io {

namespace {

constexpr char magic[8] = {'S', 'P', 'H', 'S', 'R', 'S', 'T', '\n'};
constexpr std::uint32_t byte_order_mark = 0x01020304u;
constexpr std::size_t header_bytes = 40;

constexpr std::array<std::uint32_t, 256> crc_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}
constexpr std::array<std::uint32_t, 256> crc_lookup = crc_table();

struct Header {
  std::uint32_t version = restart_format_version;
  std::uint32_t byte_order = byte_order_mark;
  std::uint64_t payload = 0;
  std::uint32_t payload_crc = 0;
  std::uint32_t header_crc = 0;
};

// Field by field into exactly header_bytes bytes (no struct padding in the file).
std::array<unsigned char, header_bytes> encode(Header h) {
  std::array<unsigned char, header_bytes> b{};
  std::memcpy(b.data(), magic, 8);
  std::memcpy(b.data() + 8, &h.version, 4);
  std::memcpy(b.data() + 12, &h.byte_order, 4);
  std::memcpy(b.data() + 16, &h.payload, 8);
  std::memcpy(b.data() + 24, &h.payload_crc, 4);
  h.header_crc = crc32_update(0, b.data(), 32);
  std::memcpy(b.data() + 32, &h.header_crc, 4);
  return b;
}

std::string errno_text() {
  return std::strerror(errno);
}

}  // namespace

std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  crc = ~crc;
  for (std::size_t i = 0; i < n; ++i) crc = crc_lookup[(crc ^ p[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

std::filesystem::path restart_file_path(const std::filesystem::path& folder,
                                        const std::string& basename) {
  return folder / (basename + ".rst");
}

std::filesystem::path previous_restart_path(const std::filesystem::path& file) {
  std::filesystem::path p = file;
  p += ".prev";
  return p;
}

// ---- writing ----------------------------------------------------------------------------

RestartFileWriter::RestartFileWriter(std::filesystem::path file) : file_(std::move(file)) {
  std::string hidden(".");
  hidden += file_.filename().string();
  hidden += ".partial";
  temp_ = file_.parent_path() / hidden;
  out_ = std::fopen(temp_.c_str(), "wb");
  if (!out_) throw RunError("cannot write the checkpoint " + temp_.string() + ": " + errno_text());
  // A zero header for now; commit() writes the real one once length and CRC are known.
  const std::array<unsigned char, header_bytes> zero{};
  if (std::fwrite(zero.data(), 1, zero.size(), out_) != zero.size()) {
    std::fclose(out_);
    out_ = nullptr;
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
    throw RunError("cannot write the checkpoint " + temp_.string() + " (disk full?)");
  }
}

RestartFileWriter::~RestartFileWriter() {
  if (out_) std::fclose(out_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void RestartFileWriter::fail(const std::string& what) {
  const std::string why = errno ? " (" + errno_text() + ")" : std::string();
  throw RunError("writing the checkpoint " + file_.string() + ": " + what + why +
                 "; the earlier checkpoint is kept");
}

void RestartFileWriter::write_bytes(const void* data, std::size_t n) {
  if (n == 0) return;
  crc_ = crc32_update(crc_, data, n);
  bytes_ += n;
  errno = 0;
  if (std::fwrite(data, 1, n, out_) != n) fail("disk full or I/O error");
}

void RestartFileWriter::commit() {
  Header h;
  h.payload = bytes_;
  h.payload_crc = crc_;
  const auto head = encode(h);
  errno = 0;
  if (std::fseek(out_, 0, SEEK_SET) != 0 ||
      std::fwrite(head.data(), 1, head.size(), out_) != head.size() || std::fflush(out_) != 0)
    fail("disk full or I/O error");
  // On disk before it becomes visible: a crash after the rename must not leave
  // a file that only the page cache held.
  if (::fsync(::fileno(out_)) != 0) fail("cannot flush to disk");
  const int closed = std::fclose(out_);
  out_ = nullptr;
  if (closed != 0) fail("disk full or I/O error");

  std::error_code ec;
  if (std::filesystem::exists(file_, ec)) {
    // A hard link keeps <file> in place until the rename below replaces it, so
    // a complete checkpoint is always under the name a restart looks for; where
    // links are unsupported, the rename leaves a short window with only .prev.
    const std::filesystem::path prev = previous_restart_path(file_);
    std::filesystem::remove(prev, ec);
    if (::link(file_.c_str(), prev.c_str()) != 0) {
      std::filesystem::rename(file_, prev, ec);
      if (ec)
        throw RunError("cannot keep the previous checkpoint as " + prev.string() + ": " +
                       ec.message());
    }
  }
  std::filesystem::rename(temp_, file_, ec);
  if (ec)
    throw RunError("cannot rename " + temp_.string() + " to " + file_.string() + ": " +
                   ec.message());
  committed_ = true;
  // The renames themselves are durable once the folder is synced.
  std::filesystem::path folder = file_.parent_path();
  if (folder.empty()) folder = ".";
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

// ---- reading ----------------------------------------------------------------------------

RestartFileReader::RestartFileReader(const std::filesystem::path& file) : source_(file.string()) {
  in_.reset(std::fopen(file.c_str(), "rb"));
  if (!in_.get()) fail("cannot open the restart file (" + errno_text() + ")");
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) fail("cannot read the restart file (" + ec.message() + ")");

  std::array<unsigned char, header_bytes> b{};
  const std::size_t got = std::fread(b.data(), 1, b.size(), in_.get());
  if (std::memcmp(b.data(), magic, std::min<std::size_t>(got, 8)) != 0)
    fail("not an sphs restart file");
  if (got < header_bytes)
    fail("restart file truncated (" + std::to_string(size) + " bytes, not even the " +
         std::to_string(header_bytes) + "-byte header)");
  Header h;
  std::memcpy(&h.version, b.data() + 8, 4);
  std::memcpy(&h.byte_order, b.data() + 12, 4);
  std::memcpy(&h.payload, b.data() + 16, 8);
  std::memcpy(&h.payload_crc, b.data() + 24, 4);
  std::memcpy(&h.header_crc, b.data() + 32, 4);
  if (crc32_update(0, b.data(), 32) != h.header_crc)
    fail("restart file header corrupted (checksum mismatch)");
  if (h.byte_order != byte_order_mark)
    fail("restart file written on a machine of another byte order");
  if (h.version != restart_format_version)
    fail("restart file format version " + std::to_string(h.version) + ", but this sphs reads " +
         "version " + std::to_string(restart_format_version) +
         " only (continue the run with the sphs that wrote it)");
  const std::uint64_t expected = header_bytes + h.payload;
  if (size < expected)
    fail("restart file truncated (" + std::to_string(size) + " of " + std::to_string(expected) +
         " bytes)");
  if (size > expected)
    fail("restart file has " + std::to_string(size - expected) +
         " bytes beyond its end (corrupted)");

  // The whole payload is checked before a byte of it is used.
  std::vector<unsigned char> buffer(std::size_t{1} << 20);
  std::uint32_t crc = 0;
  for (std::uint64_t left = h.payload; left > 0;) {
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(left, buffer.size()));
    if (std::fread(buffer.data(), 1, want, in_.get()) != want)
      fail("cannot read the restart file (I/O error)");
    crc = crc32_update(crc, buffer.data(), want);
    left -= want;
  }
  if (crc != h.payload_crc) fail("restart file corrupted (checksum mismatch)");
  if (std::fseek(in_.get(), static_cast<long>(header_bytes), SEEK_SET) != 0)
    fail("cannot read the restart file (I/O error)");
  payload_ = h.payload;
}

void RestartFileReader::read_bytes(void* data, std::size_t n) {
  if (n > remaining()) fail("restart data is cut short (written by an incompatible sphs?)");
  if (n > 0 && std::fread(data, 1, n, in_.get()) != n)
    fail("cannot read the restart file (I/O error)");
  consumed_ += n;
}

void RestartFileReader::finish() const {
  if (remaining() != 0)
    fail("restart data continues after the last section (written by an incompatible sphs?)");
}

}  // namespace sphs::io
