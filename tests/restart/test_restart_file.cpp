// The restart file container (engine/io/restart_file.hpp): checksum, round
// trip, every kind of damage detected before a byte is parsed, and the
// previous checkpoint kept until the new one is complete.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/restart_file.hpp"

namespace sphs {
namespace {

namespace fs = std::filesystem;

class RestartFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sphs_restart_file_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    file_ = io::restart_file_path(dir_, "sphs");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A checkpoint holding `marker` and a vector of 1000 doubles.
  void write(double marker) {
    io::RestartFileWriter out(file_);
    out.tag("test");
    out.value(marker);
    std::vector<double> v(1000);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = marker + 0.5 * double(i);
    out.vector(v);
    out.commit();
  }
  double read(const fs::path& file) {
    io::RestartFileReader in(file);
    in.expect_tag("test");
    const double marker = in.value<double>();
    const std::vector<double> v = in.vector<double>(1000);
    EXPECT_EQ(v[999], marker + 499.5);
    in.finish();
    return marker;
  }
  std::vector<char> bytes() const {
    std::ifstream f(file_, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
  }
  void put(const std::vector<char>& b) const {
    std::ofstream f(file_, std::ios::binary | std::ios::trunc);
    f.write(b.data(), static_cast<std::streamsize>(b.size()));
  }
  // The InputError message of opening the file (empty if it opens).
  std::string open_error() const {
    try {
      io::RestartFileReader in(file_);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_, file_;
};

TEST(Crc32, MatchesTheStandardCheckValue) {
  // The CRC-32 (IEEE 802.3 / zlib) check value of "123456789".
  EXPECT_EQ(io::crc32_update(0, "123456789", 9), 0xCBF43926u);
  // Chaining over pieces equals one pass.
  EXPECT_EQ(io::crc32_update(io::crc32_update(0, "1234", 4), "56789", 5), 0xCBF43926u);
}

TEST_F(RestartFile, RoundTrip) {
  write(3.25);
  EXPECT_EQ(read(file_), 3.25);
  EXPECT_FALSE(fs::exists(io::previous_restart_path(file_)));
}

TEST_F(RestartFile, PreviousCheckpointKept) {
  write(1.0);
  write(2.0);
  write(3.0);
  EXPECT_EQ(read(file_), 3.0);
  EXPECT_EQ(read(io::previous_restart_path(file_)), 2.0);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 2);
}

TEST_F(RestartFile, UnfinishedWriteLeavesTheCheckpointsAlone) {
  write(1.0);
  write(2.0);
  {
    io::RestartFileWriter out(file_);  // e.g. the disk fills: destroyed without commit
    out.tag("test");
    out.value(9.0);
  }
  EXPECT_EQ(read(file_), 2.0);
  EXPECT_EQ(read(io::previous_restart_path(file_)), 1.0);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 2)
      << "the temporary was left behind";
}

// Every damage is an InputError naming the file, before anything is parsed.
TEST_F(RestartFile, CorruptedPayloadIsDetected) {
  write(1.0);
  std::vector<char> b = bytes();
  b[b.size() / 2] ^= 0x10;
  put(b);
  const std::string e = open_error();
  EXPECT_NE(e.find(file_.string() + ": restart file corrupted (checksum mismatch)"),
            std::string::npos)
      << e;
}

TEST_F(RestartFile, CorruptedHeaderIsDetected) {
  write(1.0);
  std::vector<char> b = bytes();
  b[17] ^= 0x01;  // the payload length
  put(b);
  EXPECT_NE(open_error().find("header corrupted"), std::string::npos) << open_error();
}

TEST_F(RestartFile, TruncationIsDetected) {
  write(1.0);
  std::vector<char> b = bytes();
  b.resize(b.size() - 1);
  put(b);
  EXPECT_NE(open_error().find("truncated"), std::string::npos) << open_error();
  b.resize(20);
  put(b);
  EXPECT_NE(open_error().find("truncated"), std::string::npos) << open_error();
  put({});
  EXPECT_NE(open_error().find("truncated"), std::string::npos) << open_error();
}

TEST_F(RestartFile, TrailingBytesAreDetected) {
  write(1.0);
  std::vector<char> b = bytes();
  b.push_back('x');
  put(b);
  EXPECT_NE(open_error().find("beyond its end"), std::string::npos) << open_error();
}

TEST_F(RestartFile, OtherFormatVersionIsRefused) {
  write(1.0);
  std::vector<char> b = bytes();
  const std::uint32_t version = io::restart_format_version + 1;
  std::memcpy(b.data() + 8, &version, 4);
  const std::uint32_t crc = io::crc32_update(0, b.data(), 32);  // a consistent header
  std::memcpy(b.data() + 32, &crc, 4);
  put(b);
  const std::string e = open_error();
  EXPECT_NE(e.find("format version " + std::to_string(version)), std::string::npos) << e;
}

TEST_F(RestartFile, ForeignFileIsRefused) {
  put({'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd', '\n'});
  EXPECT_NE(open_error().find("not an sphs restart file"), std::string::npos) << open_error();
}

TEST_F(RestartFile, ReaderOutOfStepFailsClearly) {
  write(1.0);
  io::RestartFileReader in(file_);
  try {
    in.expect_tag("other");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("section 'other' expected"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sphs
