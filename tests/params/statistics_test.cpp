// compute_statistics and the statistics.txt writer (engine/log).
#include "log/statistics.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "log/step_log.hpp"
#include "yaml_files.hpp"

namespace sphs::test {
namespace {

ParticleData two_particles() {
  ParticleData gas(2);
  // m = 1 at (1,0,0) moving +y; m = 2 at (0,0,0) moving -x.
  gas.at(Field::mass, 0) = 1, gas.at(Field::mass, 1) = 2;
  gas.at(Field::position, 0, 0) = 1;
  gas.at(Field::velocity, 0, 1) = 3;
  gas.at(Field::velocity, 1, 0) = -1;
  return gas;
}

TEST(Statistics, EnergiesMomentaMass) {
  const ParticleData gas = two_particles();
  const double u[2] = {0.5, 2.0};
  const double phi[2] = {-1.0, -0.25};
  const GlobalStatistics s = compute_statistics(gas, {0, 0, 0}, u, phi);
  EXPECT_DOUBLE_EQ(s.kinetic_energy, 0.5 * 1 * 9 + 0.5 * 2 * 1);
  EXPECT_DOUBLE_EQ(s.internal_energy, 1 * 0.5 + 2 * 2.0);
  EXPECT_DOUBLE_EQ(s.potential_energy, -1.25);
  EXPECT_DOUBLE_EQ(s.total_energy, 5.5 + 4.5 - 1.25);
  EXPECT_DOUBLE_EQ(s.momentum[0], -2);
  EXPECT_DOUBLE_EQ(s.momentum[1], 3);
  EXPECT_DOUBLE_EQ(s.angular_momentum[2], 3);  // 1 * (x v_y - y v_x) = 3
  EXPECT_DOUBLE_EQ(s.mass, 3);
  // About another centre: L_z = sum m (r x v)_z with r = x - (0, 1, 0).
  const GlobalStatistics t = compute_statistics(gas, {0, 1, 0}, u);
  EXPECT_DOUBLE_EQ(t.angular_momentum[2], 1 * (1 * 3 - (-1) * 0) + 2 * (0 - (-1) * (-1)));
  EXPECT_DOUBLE_EQ(t.potential_energy, 0);
}

TEST(Statistics, FileHasHeaderAndOneFlushedLinePerWrite) {
  TempFolder folder;
  const auto file = folder.path() / "sub" / "statistics.txt";
  UnitSystem units;
  const ParticleData gas = two_particles();
  const double u[2] = {0.5, 2.0};
  {
    StatisticsFile stats(file, units);
    stats.write(0.0, compute_statistics(gas, {0, 0, 0}, u));
    // Flushed: readable before the writer is closed.
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("time"), std::string::npos);
    EXPECT_NE(text.str().find("E_kin"), std::string::npos);
    EXPECT_NE(text.str().find("L_z"), std::string::npos);
    EXPECT_NE(text.str().find("[M L^2 T^-2]"), std::string::npos);
    stats.write(0.5, compute_statistics(gas, {0, 0, 0}, u));
  }
  {
    StatisticsFile again(file, units, /*append=*/true);
    again.write(1.0, {});
  }
  std::ifstream in(file);
  std::string line;
  int header = 0, data = 0;
  double last_time = -1;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) {
      ++header;
      continue;
    }
    std::istringstream fields(line);
    std::vector<double> v;
    for (double x; fields >> x;) v.push_back(x);
    ASSERT_EQ(v.size(), 12u) << line;
    last_time = v[0];
    if (data == 0) {
      EXPECT_DOUBLE_EQ(v[1], 5.5);
      EXPECT_DOUBLE_EQ(v[11], 3.0);
    }
    ++data;
  }
  EXPECT_EQ(header, 4);  // appending did not repeat the header
  EXPECT_EQ(data, 3);
  EXPECT_EQ(last_time, 1.0);
}

// Cooling: the radiated energies of the particles are summed into E_rad, a column after
// the mass and before the comoving a and z.
TEST(Statistics, RadiatedEnergyColumn) {
  ParticleData gas = two_particles();
  gas.activate(FieldSet{Field::radiated_energy});
  gas.at(Field::radiated_energy, 0) = 0.25, gas.at(Field::radiated_energy, 1) = 1.5;
  const double u[2] = {0.5, 2.0};
  const GlobalStatistics s = compute_statistics(gas, {0, 0, 0}, u);
  EXPECT_DOUBLE_EQ(s.radiated_energy, 1.75);
  EXPECT_DOUBLE_EQ(s.total_energy, 5.5 + 4.5);  // E_tot stays kinetic + internal + potential
  TempFolder folder;
  const auto file = folder.path() / "statistics.txt";
  {
    StatisticsFile stats(file, UnitSystem{}, false, /*comoving=*/true, /*radiated=*/true);
    stats.write(0.0, s, 0.5);
  }
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u);
  std::istringstream names(lines[2].substr(1)), row(lines[4]);
  std::vector<std::string> n, w;
  for (std::string x; names >> x;) n.push_back(x);
  for (std::size_t a = lines[3].find('['); a != std::string::npos; a = lines[3].find('[', a + 1))
    w.push_back(lines[3].substr(a, lines[3].find(']', a) - a + 1));  // "[M L^2 T^-2]"
  std::vector<double> v;
  for (double x; row >> x;) v.push_back(x);
  ASSERT_EQ(n.size(), 15u);
  EXPECT_EQ(n[11], "mass");
  EXPECT_EQ(n[12], "E_rad");
  EXPECT_EQ(n[13], "a");
  EXPECT_EQ(w.size(), 15u);
  EXPECT_EQ(w[12], "[M L^2 T^-2]");
  ASSERT_EQ(v.size(), 15u);
  EXPECT_DOUBLE_EQ(v[12], 1.75);
  EXPECT_DOUBLE_EQ(v[13], 0.5);
  EXPECT_DOUBLE_EQ(v[14], 1.0);  // z = 1/a - 1
}

TEST(StepLog, LinesAndProgressBar) {
  StepInfo s{12, 0.125, 1.0 / 1024, 3, 7, 4096, 0.0125};
  const std::string line = StepLog::line_text(s);
  EXPECT_NE(line.find("12"), std::string::npos);
  EXPECT_NE(line.find("1.2500000e-01"), std::string::npos) << line;
  EXPECT_NE(line.find("4096"), std::string::npos);
  EXPECT_NE(line.find("12.500"), std::string::npos) << line;  // ms
  EXPECT_EQ(StepLog::header_text().size(), line.size());      // columns line up
  const std::string bar = StepLog::progress_text(0.5, 0.05, 3725, 10);
  EXPECT_NE(bar.find("[#####-----]"), std::string::npos) << bar;
  EXPECT_NE(bar.find("50.0%"), std::string::npos) << bar;
  EXPECT_NE(bar.find("ETA 1:02:05"), std::string::npos) << bar;
}

}  // namespace
}  // namespace sphs::test

namespace sphs::test {
namespace {

TEST(StepLog, ProgressBarOnlyWhenAsked) {
  const StepInfo s{1, 0.5, 0.1, 0, 0, 8, 0.001};
  ::testing::internal::CaptureStdout();
  {
    StepLog plain(0.0, 1.0, /*progress=*/false);
    plain.header();
    plain.line(s);
    plain.finish();
  }
  const std::string plain_out = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(plain_out.find(StepLog::line_text(s)), std::string::npos) << plain_out;
  EXPECT_NE(plain_out.find("active"), std::string::npos) << plain_out;
  EXPECT_EQ(plain_out.find('\r'), std::string::npos) << "no bar drawn: " << plain_out;

  ::testing::internal::CaptureStdout();
  {
    StepLog terminal(0.0, 1.0, /*progress=*/true);
    terminal.line(s);
    terminal.finish();
  }
  const std::string bar_out = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(bar_out.find("50.0%"), std::string::npos) << bar_out;
  EXPECT_NE(bar_out.find("\r\033[K"), std::string::npos) << "bar erased by finish()";
  // Under ctest stdout is a pipe: the default constructor must not draw.
  ::testing::internal::CaptureStdout();
  {
    StepLog automatic(0.0, 1.0);
    automatic.line(s);
  }
  EXPECT_EQ(::testing::internal::GetCapturedStdout().find("ETA"), std::string::npos);
}

}  // namespace
}  // namespace sphs::test
