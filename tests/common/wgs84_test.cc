#include "common/core/wgs84.h"

#include <cmath>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/NormalGravity.hpp>
#include <gtest/gtest.h>

#include "common/core/rotations.h"

namespace terrlab::geo {
namespace {

TEST(Wgs84Test, RadiiOfCurvatureReferenceValues) {
  // DESIGN.md §9: at 45°, meridian 6367381.816 m and prime vertical 6388838.290 m.
  EXPECT_NEAR(meridian_radius(deg_to_rad(45.0)), 6367381.816, 1e-3);
  EXPECT_NEAR(prime_vertical_radius(deg_to_rad(45.0)), 6388838.290, 1e-3);
  // Equator: M = a(1 − e²), N = a. Poles: M = N = a / sqrt(1 − e²).
  EXPECT_NEAR(meridian_radius(0.0), kSemiMajorAxis * (1 - kEccentricitySq), 1e-6);
  EXPECT_NEAR(prime_vertical_radius(0.0), kSemiMajorAxis, 1e-6);
  const double polar = kSemiMajorAxis / std::sqrt(1 - kEccentricitySq);
  EXPECT_NEAR(meridian_radius(deg_to_rad(90.0)), polar, 1e-6);
  EXPECT_NEAR(prime_vertical_radius(deg_to_rad(-90.0)), polar, 1e-6);
  EXPECT_NEAR(kSemiMinorAxis, 6356752.314245, 1e-6);
}

TEST(Wgs84Test, OffsetAndDisplacementRoundTrip) {
  // Near Horten (lon 10.4°) a double longitude resolves 0.7 nm, so the round trip holds to 1e-9 m.
  for (double lat_deg : {-70.0, -45.0, 0.0, 36.8, 59.4, 80.0}) {
    const GeoPoint origin{deg_to_rad(lat_deg), deg_to_rad(10.4)};
    for (double north : {-1500.0, -3.7, 0.0, 250.0}) {
      for (double east : {-800.0, 0.0, 12.5, 1200.0}) {
        for (double depth : {0.0, 250.0, 4000.0}) {
          const GeoPoint p = offset(origin, north, east, -depth);
          const NorthEast d = displacement(origin, p, -depth);
          EXPECT_NEAR(d.north_m, north, 1e-9);
          EXPECT_NEAR(d.east_m, east, 1e-9);
        }
      }
    }
  }
}

TEST(Wgs84Test, RoundTripIsLimitedOnlyByTheLatLonResolution) {
  // At lon -121.9° (2.1 rad) one ulp of longitude is 4.4e-16 rad, 2.8 nm on the ground.
  const GeoPoint origin{deg_to_rad(36.8), deg_to_rad(-121.9)};
  for (double north : {-1500.0, 3.7, 250.0}) {
    for (double east : {-800.0, 12.5, 1200.0}) {
      const NorthEast d = displacement(origin, offset(origin, north, east, -50.0), -50.0);
      EXPECT_NEAR(d.north_m, north, 3e-9);
      EXPECT_NEAR(d.east_m, east, 3e-9);
    }
  }
  // The other way round: lat/lon -> displacement -> lat/lon comes back to the ulp.
  const GeoPoint to{origin.lat_rad + 1e-4, origin.lon_rad - 2e-4};
  const GeoPoint back = offset(origin, displacement(origin, to).north_m, displacement(origin, to).east_m);
  EXPECT_NEAR(back.lat_rad, to.lat_rad, 1e-15);
  EXPECT_NEAR(back.lon_rad, to.lon_rad, 1e-15);
}

TEST(Wgs84Test, ConventionUsesRadiiAtTheOrigin) {
  const GeoPoint origin{deg_to_rad(45.0), deg_to_rad(10.0)};
  const double depth = 100.0;
  const GeoPoint p = offset(origin, 1000.0, 2000.0, -depth);
  const double m = 6367381.816 - depth, n = 6388838.290 - depth;
  EXPECT_NEAR((p.lat_rad - origin.lat_rad) * m, 1000.0, 1e-6);
  EXPECT_NEAR((p.lon_rad - origin.lon_rad) * n * std::cos(origin.lat_rad), 2000.0, 1e-6);
}

TEST(Wgs84Test, DisplacementWrapsTheAntimeridian) {
  const GeoPoint west{0.0, deg_to_rad(179.9999)}, east{0.0, deg_to_rad(-179.9999)};
  const NorthEast d = displacement(west, east);
  EXPECT_NEAR(d.east_m, deg_to_rad(0.0002) * kSemiMajorAxis, 1e-6);
  const GeoPoint p = offset(west, 0.0, d.east_m);
  EXPECT_NEAR(p.lon_rad, east.lon_rad, 1e-15);
}

TEST(Wgs84Test, AgreesWithGeodesicOver100m) {
  const GeographicLib::Geodesic& g = GeographicLib::Geodesic::WGS84();
  for (double lat_deg : {-45.0, 0.0, 30.0, 45.0}) {
    for (double azi = 0; azi < 360; azi += 22.5) {
      double lat2 = 0, lon2 = 0;
      g.Direct(lat_deg, 5.0, azi, 100.0, lat2, lon2);
      const NorthEast d = displacement({deg_to_rad(lat_deg), deg_to_rad(5.0)},
                                       {deg_to_rad(lat2), deg_to_rad(lon2)});
      EXPECT_NEAR(d.north_m, 100.0 * std::cos(deg_to_rad(azi)), 1e-3) << lat_deg << " " << azi;
      EXPECT_NEAR(d.east_m, 100.0 * std::sin(deg_to_rad(azi)), 1e-3) << lat_deg << " " << azi;
      // The other way: offset() lands within a millimetre of the geodesic's end point.
      const GeoPoint p = offset({deg_to_rad(lat_deg), deg_to_rad(5.0)},
                              100.0 * std::cos(deg_to_rad(azi)), 100.0 * std::sin(deg_to_rad(azi)));
      double s12 = 0;
      g.Inverse(lat2, lon2, rad_to_deg(p.lat_rad), rad_to_deg(p.lon_rad), s12);
      EXPECT_LT(s12, 1e-3) << lat_deg << " " << azi;
    }
  }
  // Higher up, the chart's error grows with tan(lat) (convergence of the meridians): it stays
  // within d² tan(lat) / R.
  for (double lat_deg : {60.0, 75.0, -80.0}) {
    const double tol = 100.0 * 100.0 * std::tan(std::abs(deg_to_rad(lat_deg))) / 6.37e6;
    for (double azi = 0; azi < 360; azi += 30) {
      double lat2 = 0, lon2 = 0;
      g.Direct(lat_deg, 5.0, azi, 100.0, lat2, lon2);
      const NorthEast d = displacement({deg_to_rad(lat_deg), deg_to_rad(5.0)},
                                       {deg_to_rad(lat2), deg_to_rad(lon2)});
      EXPECT_NEAR(d.north_m, 100.0 * std::cos(deg_to_rad(azi)), tol) << lat_deg << " " << azi;
      EXPECT_NEAR(d.east_m, 100.0 * std::sin(deg_to_rad(azi)), tol) << lat_deg << " " << azi;
    }
  }
}

TEST(Wgs84Test, NormalGravity) {
  EXPECT_NEAR(normal_gravity(0.0), 9.7803253359, 1e-10);
  EXPECT_NEAR(normal_gravity(deg_to_rad(90.0)), 9.8321849378, 1e-10);
  EXPECT_NEAR(normal_gravity(deg_to_rad(-90.0)), 9.8321849378, 1e-10);
  const GeographicLib::NormalGravity& ng = GeographicLib::NormalGravity::WGS84();
  for (double lat_deg = -90; lat_deg <= 90; lat_deg += 7.5) {
    EXPECT_NEAR(normal_gravity(deg_to_rad(lat_deg)), ng.SurfaceGravity(lat_deg), 1e-9) << lat_deg;
    // The second-order height series is within 3e-8 (h / 1 km)² m/s² of the exact normal field.
    for (double h : {-11000.0, -6000.0, -500.0, 1000.0}) {
      double gy = 0, gz = 0;
      ng.Gravity(lat_deg, h, gy, gz);
      EXPECT_NEAR(normal_gravity(deg_to_rad(lat_deg), h), std::hypot(gy, gz),
                  1.5e-7 * std::abs(h / 1000) + 3e-8 * (h / 1000) * (h / 1000))
          << lat_deg << " " << h;
    }
  }
  // Deeper is stronger (free-air gradient ≈ 3.086e-6 s⁻²).
  EXPECT_NEAR(normal_gravity(0.7, -100.0) - normal_gravity(0.7), 3.086e-4, 2e-6);
}

TEST(Wgs84Test, EarthRate) {
  EXPECT_EQ(kEarthRate, 7.292115e-5);
  const Eigen::Vector3d w = earth_rate_N(deg_to_rad(90.0));
  EXPECT_NEAR(w.x(), 0.0, 1e-20);
  EXPECT_NEAR(w.z(), -kEarthRate, 1e-20);  // up at the north pole is −z in N
  EXPECT_NEAR(earth_rate_N(0.0).x(), kEarthRate, 1e-20);
}

}  // namespace
}  // namespace terrlab::geo
