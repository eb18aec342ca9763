/// The external navigation CSV: the documented format and its errors with line numbers.
#include <gtest/gtest.h>

#include "common/core/rotations.h"
#include "ins_bridge/external_nav.h"

namespace terrlab::ins {
namespace {

const char* kHeader =
    "time_s,lat_deg,lon_deg,depth_m,roll_deg,pitch_deg,heading_deg,north_std_m,east_std_m,depth_std_m,"
    "roll_std_deg,pitch_std_deg,heading_std_deg,cov_ne_m2,vn_mps,ve_mps,vd_mps\n";

TEST(ExternalNav, ReadsTheDocumentedFormat) {
  const std::string text = std::string("# HUGIN export\n") + kHeader +
                           "0.0,59.5,10.25,50.0,1.0,-2.0,90.0,2.0,3.0,0.1,0.05,0.05,0.2,0.5,0.0,1.5,0.1\n"
                           "\n"
                           "0.1,59.5000001,10.2500027,50.01,1.0,-2.0,90.5,2.0,3.0,0.1,0.05,0.05,0.2,0.5,0.0,1.5,0.1\n";
  const auto rows = parse_external_nav_csv(text, "nav.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].t, std::chrono::milliseconds(100));
  EXPECT_DOUBLE_EQ(rows[0].lat_rad, deg_to_rad(59.5));
  EXPECT_DOUBLE_EQ(rows[0].heading_rad, deg_to_rad(90.0));
  EXPECT_DOUBLE_EQ(rows[0].cov_NE_m2(0, 0), 4.0);
  EXPECT_DOUBLE_EQ(rows[0].cov_NE_m2(1, 1), 9.0);
  EXPECT_DOUBLE_EQ(rows[0].cov_NE_m2(0, 1), 0.5);
  EXPECT_DOUBLE_EQ(rows[0].v_N_mps.y(), 1.5);
  EXPECT_DOUBLE_EQ(rows[0].heading_std_rad, deg_to_rad(0.2));
}

TEST(ExternalNav, ColumnsInAnyOrderOptionalOnesDefault) {
  const std::string text =
      "lat_deg,time_s,lon_deg,depth_m,roll_deg,pitch_deg,heading_deg,north_std_m,east_std_m,depth_std_m,"
      "roll_std_deg,pitch_std_deg,heading_std_deg,comment\n"
      "10,5,20,30,0,0,0,1,1,1,1,1,1,x\n";
  const auto rows = parse_external_nav_csv(text, "n.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].t, std::chrono::seconds(5));
  EXPECT_DOUBLE_EQ(rows[0].depth_m, 30.0);
  EXPECT_EQ(rows[0].v_N_mps, Eigen::Vector3d::Zero());
}

void expect_error(const std::string& text, const std::string& message) {
  try {
    parse_external_nav_csv(text, "nav.csv");
    FAIL() << "no error, expected " << message;
  } catch (const ExternalNavError& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(ExternalNav, MissingColumnNamesItAndTheHeaderLine) {
  expect_error("# comment\ntime_s,lat_deg,lon_deg,depth_m,roll_deg,pitch_deg,north_std_m,east_std_m,depth_std_m,"
               "roll_std_deg,pitch_std_deg,heading_std_deg\n",
               "nav.csv:2: missing column 'heading_deg' in the header");
}

TEST(ExternalNav, NonMonotonicTimeNamesBothLines) {
  expect_error(std::string(kHeader) +
                   "0.0,59.5,10.25,50,0,0,90,2,3,0.1,0.05,0.05,0.2,0,0,0,0\n"
                   "0.2,59.5,10.25,50,0,0,90,2,3,0.1,0.05,0.05,0.2,0,0,0,0\n"
                   "0.1,59.5,10.25,50,0,0,90,2,3,0.1,0.05,0.05,0.2,0,0,0,0\n",
               "nav.csv:4: time_s 0.1 is not after 0.2 (line 3): time must increase");
}

TEST(ExternalNav, NanNamesTheColumnAndLine) {
  expect_error(std::string(kHeader) + "0.0,59.5,10.25,50,0,0,90,2,3,0.1,0.05,0.05,0.2,0,0,0,0\n" +
                   "0.1,59.5,nan,50,0,0,90,2,3,0.1,0.05,0.05,0.2,0,0,0,0\n",
               "nav.csv:3: column 'lon_deg' is NaN");
}

// Regression (tests/fuzz/external_nav_fuzzer): a time_s of 1.3e96 s made from_seconds throw
// std::invalid_argument out of the reader, not the documented ExternalNavError.
TEST(ExternalNav, TimeOutsideTheSimulationClockIsAnExternalNavError) {
  const std::string text = std::string(kHeader) + "1.3e96,59.5,10.5,120,0,0,0,5,5,0.2,0.05,0.05,0.5,0,0,0,0\n";
  try {
    (void)parse_external_nav_csv(text, "nav.csv");
    FAIL() << "expected ExternalNavError";
  } catch (const ExternalNavError& e) {
    EXPECT_NE(std::string(e.what()).find("nav.csv:2: time_s 1.3e96 is outside the simulation clock"), std::string::npos)
        << e.what();
  }
}

TEST(ExternalNav, OtherBadRows) {
  expect_error(std::string(kHeader) + "0.0,59.5,10.25\n", "nav.csv:2: row has 3 fields, the header 17");
  expect_error(std::string(kHeader) + "0.0,59.5,ten,50,0,0,90,2,3,0.1,0.05,0.05,0.2,0,0,0,0\n",
               "nav.csv:2: column 'lon_deg': 'ten' is not a number");
  expect_error(std::string(kHeader) + "0.0,95,10,50,0,0,90,2,3,0.1,0.05,0.05,0.2,0,0,0,0\n",
               "nav.csv:2: lat_deg must be in [-90, 90]");
  expect_error(std::string(kHeader) + "0.0,59,10,50,0,0,90,-2,3,0.1,0.05,0.05,0.2,0,0,0,0\n",
               "nav.csv:2: column 'north_std_m' must be >= 0");
  expect_error("", "nav.csv:1: no header line");
  EXPECT_THROW(read_external_nav_csv("/nonexistent/nav.csv"), ExternalNavError);
}

}  // namespace
}  // namespace terrlab::ins
