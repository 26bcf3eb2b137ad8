// [bore] distortion in a ring case file: [[bore.distortion]] terms and bore.radius_csv, read
// and converted to SI; every bad field names FILE:LINE, the field and the allowed range.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "io/ring_case_file.hpp"
#include "test_paths.hpp"

using namespace ringtwist;
namespace fs = std::filesystem;

namespace {
// One directory per test: ctest runs the tests of this file in parallel processes.
fs::path test_dir() {
  return fs::temp_directory_path() /
         ("ringtwist_bore_case_test_" +
          std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
}

// The shipped top ring, its bore section replaced by `bore` (lines 11 on).
std::string case_text(const std::string& bore) {
  return "[ring]\nradial_width_mm = 3.7\nheight_mm = 1.5\nend_gap_mm = 0.2\n"  // 1-4
         "[material]\nyoungs_modulus_GPa = 160\npoisson_ratio = 0.28\ndensity_kg_m3 = 7200\n"  // 5-8
         "[tension]\ntangential_force_N = 13.0\n"  // 9-10
         "[bore]\ndiameter_mm = 90.2\n" +  // 11-12
         bore +
         "\n[groove]\nheight_mm = 1.53\nroot_diameter_mm = 82.2\n"
         "[areas]\naxial_force_N = [-10, 10]\ntwisting_moment_Nm = [-0.1, 0.1]\n";
}

fs::path write(const std::string& name, const std::string& text) {
  fs::create_directories(test_dir());
  const fs::path p = test_dir() / name;
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::string& bore, const std::string& csv = "") {
  if (!csv.empty()) write("bore.csv", csv);
  const fs::path p = write("case.toml", case_text(bore));
  try {
    io::read_ring_case(p.string());
  } catch (const io::CaseFileError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const std::string& bore, const std::string& where, const std::string& what,
                  const std::string& csv = "") {
  const std::string e = error_of(bore, csv);
  const std::string file = (test_dir() / "case.toml").string();
  EXPECT_NE(e.find(file + ":" + where), std::string::npos) << e;
  EXPECT_NE(e.find(what), std::string::npos) << e;
}
}  // namespace

TEST(RingCaseBore, ReadsTermsAndTable) {
  write("bore.csv",
        "# measured at 20 C\nangle_deg,radius_deviation_um\n0,3\n90,-1.5\n180,3\n270,-1.5\n360,3\n");
  const fs::path p = write("case.toml", case_text("radius_csv = \"bore.csv\"\n"
                                                  "[[bore.distortion]]\norder = 2\n"
                                                  "amplitude_um = 12.5\nphase_deg = 180\n"
                                                  "[[bore.distortion]]\norder = 4\n"
                                                  "amplitude_um = 3\n"));
  const mesh::RingCase c = io::read_ring_case(p.string());
  const mesh::BoreDistortion& d = c.bore_distortion;
  ASSERT_EQ(d.harmonics.size(), 2u);
  EXPECT_EQ(d.harmonics[0].order, 2);
  EXPECT_DOUBLE_EQ(d.harmonics[0].amplitude_m, 12.5e-6);
  EXPECT_DOUBLE_EQ(d.harmonics[0].phase_rad, std::numbers::pi);
  EXPECT_EQ(d.harmonics[1].phase_rad, 0.0);
  ASSERT_EQ(d.measured_angle_rad.size(), 5u);
  EXPECT_DOUBLE_EQ(d.measured_angle_rad[1], 0.5 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(d.measured_deviation_m[1], -1.5e-6);
  EXPECT_NEAR(mesh::bore_deviation_m(d, 0.0), -12.5e-6 + 3e-6 + 3e-6, 1e-18);
}

// Each field, line 13 on: `[[bore.distortion]]` is line 13, order 14, amplitude 15, phase 16.
TEST(RingCaseBore, BadTermsNameLineFieldAndRange) {
  const std::string t = "[[bore.distortion]]\n";
  expect_error(t + "order = 2.5\namplitude_um = 1\n", "14: bore.distortion[0].order",
               "integer in [0, 24]");
  expect_error(t + "order = 25\namplitude_um = 1\n", "14: bore.distortion[0].order",
               "integer in [0, 24]");
  expect_error(t + "amplitude_um = 1\n", "13: bore.distortion[0].order", "missing required field");
  expect_error(t + "order = 2\namplitude_um = -3\n", "15: bore.distortion[0].amplitude_um",
               "must be in [0, 500] um");
  expect_error(t + "order = 2\namplitude_um = 501\n", "15: bore.distortion[0].amplitude_um",
               "must be in [0, 500] um");
  expect_error(t + "order = 2\namplitude_um = nan\n", "15: bore.distortion[0].amplitude_um",
               "must be finite");
  expect_error(t + "order = 2\namplitude_um = 1\nphase_deg = inf\n",
               "16: bore.distortion[0].phase_deg", "must be finite");
  expect_error(t + "order = 2\namplitude_um = 1\nphase_deg = 400\n",
               "16: bore.distortion[0].phase_deg", "[-360, 360]");
  expect_error(t + "order = 2\namplitude_um = 1\nphse_deg = 4\n", "16: bore.distortion[0].phse_deg",
               "unknown field");
  // Sum beyond the ring's 300 um of room behind it (a check of the whole case: its line is
  // the array's).
  expect_error(t + "order = 2\namplitude_um = 200\n" + t + "order = 3\namplitude_um = 150\n",
               "13: bore.distortion", "radial room behind it");
  expect_error("distortion = 3\n", "13: bore.distortion", "array of tables");
}

TEST(RingCaseBore, BadTablesNameTheirLine) {
  const std::string b = "radius_csv = \"bore.csv\"\n";  // line 13
  const std::string h = "angle_deg,radius_deviation_um\n";
  auto e = [&](const std::string& csv, const std::string& csv_line, const std::string& what) {
    write("bore.csv", csv);
    const std::string m = error_of(b);
    EXPECT_NE(m.find("case.toml:13: bore.radius_csv"), std::string::npos) << m;
    EXPECT_NE(m.find("bore.csv" + csv_line), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  };
  e("angle,dev\n0,1\n", ":1", "header must be");
  e(h + "0,1\n180,nan\n360,1\n", ":3", "not two finite numbers");
  e(h + "0,1\n180\n360,1\n", ":3", "not two finite numbers");
  e(h + "0,1\n180,2\n170,2\n360,1\n", ":4", "increase strictly");
  e(h + "0,1\n180,2\n400,1\n", ":4", "[0, 360]");
  e(h + "10,1\n180,2\n360,1\n", ":2", "first row must be at angle_deg 0");
  e(h + "0,1\n180,2\n350,1\n", ":4", "last row must be at angle_deg 360");
  e(h + "0,1\n180,2\n360,2\n", ":4", "must repeat the 0 deg row");
  e(h + "0,1\n180,600\n360,1\n", ":3", "within +- 500 um");
  e(h + "0,1\n360,1\n", "", "at least 3 rows");
  e("", "", "no header");
  const std::string m = error_of("radius_csv = \"missing.csv\"\n");
  EXPECT_NE(m.find("case.toml:13: bore.radius_csv"), std::string::npos) << m;
  EXPECT_NE(m.find("no such file"), std::string::npos) << m;
  const std::string dev = error_of("radius_csv = \"/dev/zero\"\n");  // read without end
  EXPECT_NE(dev.find("not a regular file"), std::string::npos) << dev;
  const std::string dir = error_of("radius_csv = \".\"\n");
  EXPECT_NE(dir.find("not a regular file"), std::string::npos) << dir;
}

// The shipped example: the top ring with its measured table (37 rows, 0 to 360 deg) and an
// ovality term; the table is not even in theta, so the ring is modelled whole. The table's
// values are those of the three terms its header names, to its 3 decimals.
TEST(RingCaseBore, ShippedExampleReads) {
  const mesh::RingCase c =
      io::read_ring_case(std::string(ringtwist::test::kCasesDir) + "/top_ring_distorted_bore.toml");
  const mesh::BoreDistortion& d = c.bore_distortion;
  ASSERT_EQ(d.measured_angle_rad.size(), 37u);
  ASSERT_EQ(d.harmonics.size(), 1u);
  EXPECT_TRUE(mesh::models_whole_ring(c));
  constexpr double kDeg = std::numbers::pi / 180;
  for (std::size_t i = 0; i < d.measured_angle_rad.size(); ++i) {
    const double t = d.measured_angle_rad[i];
    const double want = 6e-6 * std::cos(2 * t) + 2e-6 * std::cos(3 * t - 40 * kDeg) +
                        1.5e-6 * std::cos(4 * t - 10 * kDeg);
    EXPECT_NEAR(d.measured_deviation_m[i], want, 0.5e-9 + 1e-15) << i;
  }
}
