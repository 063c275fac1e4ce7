// In-memory checkpoints for the engine tests (the restart file's framing is tested in
// tests/restart).
#pragma once

#include <cstring>
#include <string>
#include <vector>

#include "core/state_archive.hpp"

namespace sphs::test {

class MemoryWriter final : public StateWriter {
 public:
  std::vector<char> bytes;
  void write_bytes(const void* data, std::size_t n) override {
    const char* c = static_cast<const char*>(data);
    bytes.insert(bytes.end(), c, c + n);
  }
};

class MemoryReader final : public StateReader {
 public:
  explicit MemoryReader(const std::vector<char>& bytes) : bytes_(bytes) {}
  void read_bytes(void* data, std::size_t n) override {
    if (n == 0) return;  // (an empty vector: data may be null)
    if (n > remaining()) fail("cut short");
    std::memcpy(data, bytes_.data() + at_, n);
    at_ += n;
  }
  std::uint64_t remaining() const override { return bytes_.size() - at_; }
  const std::string& source() const override { return name_; }

 private:
  const std::vector<char>& bytes_;
  std::size_t at_ = 0;
  std::string name_ = "memory";
};

}  // namespace sphs::test
