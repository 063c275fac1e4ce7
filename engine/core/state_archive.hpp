// Byte streams for checkpoints (restarts). The engine, the space and the run
// loop write their state through a StateWriter and read it back through a
// StateReader in the same order; what surrounds the bytes (format version,
// checksum, temporary name, the previous checkpoint) is the business of
// engine/io/restart_file. Values are stored in the machine's byte order, which
// the restart file records, so a checkpoint moves only between machines of
// the same kind (as SWIFT's).
//
// Every section opens with a tag: a reader that gets out of step with the
// writer (a bug, or a file written by other code under the same format
// version) fails at the next tag with a clear message instead of silently
// loading garbage.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/error.hpp"

namespace sphs {

class StateWriter {
 public:
  virtual ~StateWriter() = default;
  virtual void write_bytes(const void* data, std::size_t n) = 0;

  template <class T>
  void value(const T& v) {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>,
                  "write structs field by field (padding bytes would make files differ)");
    write_bytes(&v, sizeof v);
  }
  template <class T>
  void array(const T* data, std::size_t n) {
    static_assert(std::is_arithmetic_v<T>);
    value<std::uint64_t>(n);
    write_bytes(data, n * sizeof(T));
  }
  template <class T>
  void vector(const std::vector<T>& v) {
    array(v.data(), v.size());
  }
  void string(std::string_view s) { array(s.data(), s.size()); }
  void tag(std::string_view name) { string(name); }
};

class StateReader {
 public:
  virtual ~StateReader() = default;
  // Reads exactly n bytes; throws InputError if the payload ends first.
  virtual void read_bytes(void* data, std::size_t n) = 0;
  virtual std::uint64_t remaining() const = 0;    // payload bytes not read yet
  virtual const std::string& source() const = 0;  // the file, for messages

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(source() + ": " + problem);
  }

  template <class T>
  T value() {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
    T v{};
    read_bytes(&v, sizeof v);
    return v;
  }
  // An array written by StateWriter::array; its length must be `expected` unless
  // that is `any`.
  static constexpr std::uint64_t any = ~std::uint64_t{0};
  template <class T>
  std::vector<T> vector(std::uint64_t expected = any) {
    static_assert(std::is_arithmetic_v<T>);
    const std::uint64_t n = length<T>(expected);
    std::vector<T> v(static_cast<std::size_t>(n));
    read_bytes(v.data(), v.size() * sizeof(T));
    return v;
  }
  // The same straight into n values at `data`.
  template <class T>
  void into(T* data, std::uint64_t n) {
    static_assert(std::is_arithmetic_v<T>);
    read_bytes(data, static_cast<std::size_t>(length<T>(n)) * sizeof(T));
  }
  std::string string() {
    const std::vector<char> v = vector<char>();
    return std::string(v.begin(), v.end());
  }
  void expect_tag(std::string_view name) {
    const std::string got = string();
    if (got != name)
      fail("restart data out of order: section '" + std::string(name) + "' expected, found '" +
           got.substr(0, 40) + "' (file written by an incompatible sphs?)");
  }

 private:
  template <class T>
  std::uint64_t length(std::uint64_t expected) {
    const std::uint64_t n = value<std::uint64_t>();
    if (expected != any && n != expected)
      fail("restart data holds " + std::to_string(n) + " values where " + std::to_string(expected) +
           " were expected (corrupted or mismatched file)");
    // Checked before allocating: a bad length must not become a huge allocation.
    if (n > remaining() / sizeof(T)) fail("restart data is cut short (truncated file?)");
    return n;
  }
};

}  // namespace sphs
