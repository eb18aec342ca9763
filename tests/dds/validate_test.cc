/// Samples from the wire: every kind of bad value is refused with a reason naming the field.
#include "common/dds/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace terrlab::dds {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

msg::BathyPing good_ping() {
  msg::BathyPing p;
  p.sensor("mbes");
  p.geometry(msg::BeamGeometry::RANGE_B);
  p.beams().resize(3);
  for (auto& b : p.beams()) {
    b.triple({20.0, 0.1, 0.3});
    b.valid(true);
  }
  return p;
}

TEST(Validate, GoodSamplesPass) {
  EXPECT_FALSE(validate(good_ping()));
  msg::VehicleTruth t;
  t.lat_rad(0.64);
  EXPECT_FALSE(validate(t));
  msg::NavSolution n;
  EXPECT_FALSE(validate(n));
  msg::ClockStep c;
  c.step_ns(100);
  EXPECT_FALSE(validate(c));
}

TEST(Validate, NaNAndInfinityAreNamed) {
  msg::VehicleTruth t;
  t.depth_m(kNaN);
  EXPECT_EQ(validate(t).value_or(""), "depth_m is nan");
  t.depth_m(1.0);
  t.v_B_mps().y(kInf);
  EXPECT_EQ(validate(t).value_or(""), "v_B_mps is inf");
  msg::NavSolution n;
  n.cov_NE_m2({1.0, 0.0, 0.0, -kInf});
  EXPECT_EQ(validate(n).value_or(""), "cov_NE_m2 is -inf");
  auto p = good_ping();
  p.beams()[2].triple({kNaN, 0, 0});
  EXPECT_EQ(validate(p).value_or(""), "beams[2].triple is nan");
  p.beams()[2].valid(false);  // an invalid beam's numbers are not used
  EXPECT_FALSE(validate(p));
}

TEST(Validate, OutOfRangeEnumsAndBounds) {
  auto p = good_ping();
  p.geometry(static_cast<msg::BeamGeometry>(9));
  EXPECT_EQ(validate(p).value_or(""), "geometry has out-of-range value 9");
  p = good_ping();
  p.beams().resize(kMaxBeams + 1);
  EXPECT_EQ(validate(p).value_or(""), "beam count 4097 over the bound 4096");
  msg::PositionFix f;
  f.estimator("pmf");
  f.status(static_cast<msg::FixStatus>(-1));
  EXPECT_EQ(validate(f).value_or(""), "status has out-of-range value 4294967295");  // enums are uint32 on the wire
  msg::ClockStep c;
  c.step_ns(100);
  c.command(static_cast<msg::ClockCommand>(5));
  EXPECT_EQ(validate(c).value_or(""), "command has out-of-range value 5");
}

TEST(Validate, PhysicalRanges) {
  msg::VehicleTruth t;
  t.lat_rad(2.0);
  EXPECT_EQ(validate(t).value_or(""), "lat_rad outside [-pi/2, pi/2]");
  msg::NavSolution n;
  n.north_std_m(-1);
  EXPECT_EQ(validate(n).value_or(""), "a standard deviation is negative");
  auto p = good_ping();
  p.beams()[0].triple({-1.0, 0, 0});
  EXPECT_EQ(validate(p).value_or(""), "beams[0] has a negative range");
  msg::Header h;
  h.stamp_ns(-5);
  msg::ClockAck a;
  a.header(h);
  a.participant("x");
  EXPECT_EQ(validate(a).value_or(""), "header.stamp_ns is negative");
  msg::FilterSnapshot s;
  s.rows(2);
  s.cols(2);
  s.density({1.0F, 2.0F, 3.0F});
  EXPECT_EQ(validate(s).value_or(""), "density size does not equal rows x cols");
}

}  // namespace
}  // namespace terrlab::dds
