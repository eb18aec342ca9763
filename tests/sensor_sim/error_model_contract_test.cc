/// Contract over every sensor ErrorModel (STYLE.md §4): one parameterised suite over the models
/// make_error_model builds, on their own (beam_std over the whole beam domain) and through the
/// SensorSimulator that draws the noise with them. A model's legitimate difference is a declared
/// capability of its case, not a skip.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "common/core/random_stream.h"
#include "common/core/rotations.h"
#include "sensor_sim/error_model.h"
#include "sensor_sim/sensor_simulator.h"
#include "tests/sensor_sim/test_terrains.h"

namespace terrlab::sensor {
namespace {

struct Case {
  ErrorModelKind kind;
  /// The range std has terms that do not scale with range_std_pct (hare1995: the footprint spread of
  /// amplitude detection, the range sampling and the pulse length).
  bool range_floor = false;
};

void PrintTo(const Case& c, std::ostream* os) { *os << to_string(c.kind); }

std::vector<Case> cases() { return {{ErrorModelKind::kGeneric, false}, {ErrorModelKind::kHare1995, true}}; }

/// Every parameter of every model set to no noise at all.
ErrorConfig noiseless(ErrorModelKind kind) {
  ErrorConfig e;
  e.model = kind;
  e.range_std_pct = 0.0;
  e.angle_std_pct = 0.0;
  e.incidence_gain = 0.0;
  e.range_resolution_m = 0.0;
  e.pulse_length_s = 0.0;
  return e;
}

/// Beams over the whole domain the simulator may ask about: ranges from 0, steering to ±85°, sharp to
/// 10° wide, incidence up to (and beyond) grazing.
std::vector<BeamContext> beam_domain() {
  std::vector<BeamContext> v;
  for (double r : {0.0, 0.5, 12.0, 80.0, 450.0}) {
    for (double steer_deg : {-85.0, -60.0, -11.0, 0.0, 11.0, 13.0, 45.0, 85.0}) {
      for (double width_deg : {0.0, 0.5, 1.5, 10.0}) {
        for (double inc_deg : {-90.0, -40.0, 0.0, 8.0, 60.0, 84.0, 89.99, 90.0}) {
          v.push_back({r, deg_to_rad(steer_deg), deg_to_rad(width_deg), deg_to_rad(inc_deg)});
        }
      }
    }
  }
  return v;
}

bool same(const BeamStd& a, const BeamStd& b) {
  return a.range_m == b.range_m && a.azimuth_rad == b.azimuth_rad && a.zenith_rad == b.zenith_rad;
}

class ErrorModelContract : public ::testing::TestWithParam<Case> {
 protected:
  ErrorConfig config() const {
    ErrorConfig e;
    e.model = GetParam().kind;
    e.range_std_pct = 0.5;
    e.angle_std_pct = 8.0;
    return e;
  }
  /// A noisy multibeam over a flat seabed at 100 m (no outliers, no drop-outs).
  SensorConfig multibeam(const ErrorConfig& e, std::string name = "mbes") const {
    SensorConfig c;
    c.name = std::move(name);
    c.type = SensorType::kMultibeam;
    c.beam_count = 48;
    c.beam_width_rad = deg_to_rad(1.5);
    c.error = e;
    return c;
  }
  static std::shared_ptr<const TerrainTracer> flat() {
    static const auto t = std::make_shared<const TerrainTracer>(testing::flat_terrain(100.0));
    return t;
  }
  static VehiclePose level_at(double depth_m) {
    VehiclePose p;
    p.p_N_B_m = Eigen::Vector3d(0, 0, depth_m);
    p.R_N_B = R_N_B_from_euler(0.0, 0.0, 0.7);
    return p;
  }
};

TEST_P(ErrorModelContract, IsTheModelItsConfigurationNames) {
  const auto m = make_error_model(config());
  EXPECT_EQ(m->name(), to_string(GetParam().kind));
  SensorSimulator sim(multibeam(config()), flat(), 1);
  EXPECT_EQ(sim.error_model().name(), to_string(GetParam().kind));
}

TEST_P(ErrorModelContract, StdsAreFiniteAndNonNegativeOverTheWholeBeamDomain) {
  ErrorConfig e = config();
  e.incidence_gain = 2.0;
  const auto m = make_error_model(e);
  for (const BeamContext& b : beam_domain()) {
    const BeamStd s = m->beam_std(b);
    const std::string where = "r " + std::to_string(b.range_m) + " steer " + std::to_string(b.steering_rad) +
                              " width " + std::to_string(b.beam_width_rad) + " inc " + std::to_string(b.incidence_rad);
    ASSERT_TRUE(std::isfinite(s.range_m) && s.range_m >= 0) << where << ": " << s.range_m;
    ASSERT_TRUE(std::isfinite(s.azimuth_rad) && s.azimuth_rad >= 0) << where << ": " << s.azimuth_rad;
    ASSERT_TRUE(std::isfinite(s.zenith_rad) && s.zenith_rad >= 0) << where << ": " << s.zenith_rad;
  }
}

TEST_P(ErrorModelContract, StatelessThreadSafeAndSymmetricInTheSignOfTheAngles) {
  const auto m = make_error_model(config());
  const auto other = make_error_model(config());
  const auto domain = beam_domain();
  std::vector<BeamStd> serial;
  for (const BeamContext& b : domain) serial.push_back(m->beam_std(b));
  // In reverse order, from a second instance, and from two threads at once: the same numbers.
  for (std::size_t i = domain.size(); i-- > 0;) ASSERT_TRUE(same(m->beam_std(domain[i]), serial[i])) << i;
  for (std::size_t i = 0; i < domain.size(); ++i) ASSERT_TRUE(same(other->beam_std(domain[i]), serial[i])) << i;
  std::vector<BeamStd> a(domain.size()), b(domain.size());
  auto fill = [&](std::vector<BeamStd>& out) {
    for (int rep = 0; rep < 20; ++rep) {
      for (std::size_t i = 0; i < domain.size(); ++i) out[i] = m->beam_std(domain[i]);
    }
  };
  std::thread ta(fill, std::ref(a)), tb(fill, std::ref(b));
  ta.join();
  tb.join();
  for (std::size_t i = 0; i < domain.size(); ++i) ASSERT_TRUE(same(a[i], serial[i]) && same(b[i], serial[i])) << i;
  for (BeamContext c : domain) {
    const BeamStd s = m->beam_std(c);
    c.steering_rad = -c.steering_rad;
    c.incidence_rad = -c.incidence_rad;
    ASSERT_TRUE(same(m->beam_std(c), s)) << "port and starboard, up and down slope alike";
  }
}

TEST_P(ErrorModelContract, ZeroNoiseConfigurationGivesIdealBeams) {
  const auto m = make_error_model(noiseless(GetParam().kind));
  for (const BeamContext& b : beam_domain()) {
    const BeamStd s = m->beam_std(b);
    EXPECT_EQ(s.azimuth_rad, 0.0);
    EXPECT_EQ(s.zenith_rad, 0.0);
    if (!GetParam().range_floor || b.beam_width_rad == 0.0) {
      EXPECT_EQ(s.range_m, 0.0) << "range " << b.range_m << " width " << b.beam_width_rad;
    }
  }
  // Through the simulator, sharp beams: the ideal range and the nominal angles, exactly.
  SensorConfig c = multibeam(noiseless(GetParam().kind));
  c.beam_width_rad = 0.0;
  SensorSimulator sim(c, flat(), 3);
  const auto across = multibeam_across_angles_rad(c.beam_count, c.swath_rad, c.spacing);
  for (int j = 0; j < 3; ++j) {
    const SimPing p = sim.ping(SimTime(j), level_at(40.0));
    for (std::size_t i = 0; i < p.beams.size(); ++i) {
      ASSERT_TRUE(p.beams[i].valid);
      EXPECT_NEAR(p.beams[i].triple[0], 60.0 / std::cos(across[i]), 1e-9 * 60.0 / std::cos(across[i])) << i;
      EXPECT_EQ(p.beams[i].triple[0], p.beams[i].detected_range_m) << i;
      EXPECT_EQ(p.beams[i].triple[2], sim.beams_B()[i].zenith_rad) << i;
    }
  }
}

TEST_P(ErrorModelContract, PercentTermsScaleAsConfigured) {
  for (const BeamContext& b : beam_domain()) {
    ErrorConfig e = config();
    const BeamStd s = make_error_model(e)->beam_std(b);
    e.range_std_pct = 0.0;
    const BeamStd no_pct = make_error_model(e)->beam_std(b);
    e.range_std_pct = config().range_std_pct;
    e.angle_std_pct *= 2.0;
    const BeamStd twice = make_error_model(e)->beam_std(b);
    // sigma_r^2 = (pct/100 r)^2 + whatever does not scale with it (nothing for a model without a floor).
    const double pct_r = config().range_std_pct / 100.0 * b.range_m;
    EXPECT_NEAR(s.range_m * s.range_m - no_pct.range_m * no_pct.range_m, pct_r * pct_r, 1e-9 * (1 + s.range_m * s.range_m));
    if (!GetParam().range_floor) {
      EXPECT_EQ(no_pct.range_m, 0.0);
    }
    EXPECT_EQ(twice.range_m, s.range_m) << "the angle percentage leaves the range alone";
    EXPECT_NEAR(twice.azimuth_rad, 2.0 * s.azimuth_rad, 1e-15);
    EXPECT_NEAR(twice.zenith_rad, 2.0 * s.zenith_rad, 1e-15);
    if (b.steering_rad == 0.0) {  // at nadir both angles are the percentage of the nominal width
      EXPECT_NEAR(s.azimuth_rad, config().angle_std_pct / 100.0 * b.beam_width_rad, 1e-15);
      EXPECT_NEAR(s.zenith_rad, config().angle_std_pct / 100.0 * b.beam_width_rad, 1e-15);
    }
  }
}

TEST_P(ErrorModelContract, IncidenceGainMultipliesTheRangeStdOnly) {
  const double gain = 1.5;
  ErrorConfig e = config();
  const auto plain = make_error_model(e);
  e.incidence_gain = gain;
  const auto with_gain = make_error_model(e);
  for (const BeamContext& b : beam_domain()) {
    const BeamStd s0 = plain->beam_std(b);
    const BeamStd s = with_gain->beam_std(b);
    const double tan_i = std::tan(std::min(std::abs(b.incidence_rad), deg_to_rad(85.0)));  // capped at 85°
    EXPECT_NEAR(s.range_m, s0.range_m * std::sqrt(1.0 + gain * tan_i * tan_i), 1e-12 * (1 + s.range_m));
    EXPECT_EQ(s.azimuth_rad, s0.azimuth_rad);
    EXPECT_EQ(s.zenith_rad, s0.zenith_rad);
  }
}

TEST_P(ErrorModelContract, RangeStdDoesNotDecreaseWithRange) {
  ErrorConfig e = config();
  e.incidence_gain = 0.7;
  const auto m = make_error_model(e);
  for (const BeamContext& b : beam_domain()) {
    BeamContext farther = b;
    farther.range_m = b.range_m * 1.7 + 1.0;
    EXPECT_GE(m->beam_std(farther).range_m, m->beam_std(b).range_m) << b.range_m;
  }
}

TEST_P(ErrorModelContract, SimulatedErrorsHaveTheModelsStdsOverManyDraws) {
  const ErrorConfig e = config();
  const auto model = make_error_model(e);
  const SensorConfig c = multibeam(e);
  SensorSimulator sim(c, flat(), 21);
  SensorSimulator ideal(multibeam(noiseless(e.model)), flat(), 21);
  const VehiclePose pose = level_at(40.0);
  const SimPing truth = ideal.ping(SimTime(0), pose);
  // Sums of the normalised errors; zenith only away from nadir, where the angle cannot fold over.
  double sr = 0, srr = 0, sz = 0, szz = 0, sa = 0, saa = 0;
  int n = 0, nz = 0;
  for (int j = 0; j < 500; ++j) {
    const SimPing p = sim.ping(SimTime(j), pose);
    for (std::size_t i = 0; i < p.beams.size(); ++i) {
      const SimBeam& b = p.beams[i];
      ASSERT_TRUE(b.valid);
      const BeamAngles& nominal = sim.beams_B()[i];
      // The std the simulator used is the model's for the beam it detected.
      const BeamStd expect = model->beam_std({b.detected_range_m, nominal.zenith_rad, c.beam_width_rad, b.incidence_rad});
      ASSERT_TRUE(same(b.std, expect)) << "beam " << i;
      ASSERT_EQ(b.detected_range_m, truth.beams[i].detected_range_m) << "the noise does not move the detection";
      const double zr = (b.triple[0] - b.detected_range_m) / b.std.range_m;
      sr += zr;
      srr += zr * zr;
      ++n;
      if (nominal.zenith_rad > 10.0 * b.std.zenith_rad) {
        const double zz = (b.triple[2] - nominal.zenith_rad) / b.std.zenith_rad;
        const double za = wrap_pi(b.triple[1] - nominal.azimuth_rad) / b.std.azimuth_rad;
        sz += zz;
        szz += zz * zz;
        sa += za;
        saa += za * za;
        ++nz;
      }
    }
  }
  ASSERT_GT(nz, n / 2);
  // Unit normal draws: the sample mean within 4 sigma (1/sqrt(n)), the mean square within 4 sigma (sqrt(2/n)).
  auto check = [](double s, double ss, int count, const char* what) {
    const double mean = s / count;
    const double mean_square = ss / count;
    EXPECT_NEAR(mean, 0.0, 4.0 / std::sqrt(count)) << what;
    EXPECT_NEAR(mean_square, 1.0, 4.0 * std::sqrt(2.0 / count)) << what << " over " << count << " draws";
  };
  check(sr, srr, n, "range");
  check(sz, szz, nz, "zenith");
  check(sa, saa, nz, "azimuth");
}

TEST_P(ErrorModelContract, NoiseComesFromTheSensorsNamedStreamAndSeed) {
  const SensorConfig c = multibeam(config(), "mbes_a");
  auto pings = [&](const SensorConfig& sc, std::uint64_t seed) {
    SensorSimulator sim(sc, flat(), seed);
    std::vector<SimPing> v;
    for (int j = 0; j < 5; ++j) v.push_back(sim.ping(SimTime(j), level_at(40.0 + j)));
    return v;
  };
  auto ranges = [](const std::vector<SimPing>& v) {
    std::vector<double> r;
    for (const SimPing& p : v) {
      for (const SimBeam& b : p.beams) r.insert(r.end(), b.triple.begin(), b.triple.end());
    }
    return r;
  };
  const auto a = pings(c, 5);
  EXPECT_EQ(ranges(a), ranges(pings(c, 5))) << "same seed and name: identical pings";
  EXPECT_NE(ranges(a), ranges(pings(c, 6))) << "another seed";
  EXPECT_NE(ranges(a), ranges(pings(multibeam(config(), "mbes_b"), 5))) << "another sensor name: another stream";
  // The range noise is the stream "sensor/<name>/noise" itself: three normal draws a beam (range, azimuth,
  // zenith), in beam order.
  RandomStream noise(5, "sensor/mbes_a/noise");
  for (const SimPing& p : a) {
    for (const SimBeam& b : p.beams) {
      const double n_r = noise.normal();
      noise.normal();
      noise.normal();
      ASSERT_NEAR((b.triple[0] - b.detected_range_m) / b.std.range_m, n_r, 1e-9);
    }
  }
}

TEST_P(ErrorModelContract, BeamsWithoutDetectionHaveNoStdAndKeepTheStreamsInStep) {
  const SensorConfig c = multibeam(config());
  SensorSimulator off_edge(c, flat(), 8), inside(c, flat(), 8);
  VehiclePose edge = level_at(40.0);
  edge.p_N_B_m.y() = 480.0;  // the flat terrain ends at 500 m east: the starboard half sees nothing
  edge.R_N_B = Eigen::Matrix3d::Identity();
  const SimPing p = off_edge.ping(SimTime(0), edge);
  int invalid = 0;
  for (const SimBeam& b : p.beams) {
    if (b.valid) {
      EXPECT_TRUE(std::isfinite(b.triple[0]) && std::isfinite(b.std.range_m) && b.std.range_m > 0);
      continue;
    }
    ++invalid;
    EXPECT_TRUE(std::isnan(b.detected_range_m));
    EXPECT_TRUE(same(b.std, BeamStd{})) << "no detection: the model is not asked";
    EXPECT_TRUE(b.cov_m2.isZero(0.0));
  }
  EXPECT_GT(invalid, 5);
  EXPECT_LT(invalid, static_cast<int>(p.beams.size()));
  inside.ping(SimTime(0), level_at(40.0));
  // The same number of draws whatever the outcome: the next pings are the same.
  for (int j = 1; j < 4; ++j) {
    const SimPing a = off_edge.ping(SimTime(j), level_at(45.0));
    const SimPing b = inside.ping(SimTime(j), level_at(45.0));
    for (std::size_t i = 0; i < a.beams.size(); ++i) ASSERT_EQ(a.beams[i].triple, b.beams[i].triple) << j << " " << i;
  }
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(All, ErrorModelContract, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(to_string(i.param.kind)); });

}  // namespace terrlab::sensor
