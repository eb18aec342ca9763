#pragma once
/// The measurement model that knows the beam (issue 15 parts 2-4): for each beam of a Meas, the depth
/// the sensor is expected to report over the local DTM and the variance of what the DTM cannot predict,
/// evaluated where the estimator believes the vehicle is.
///
/// 1. Cone detection. A beam's range is the closest return of its cone (or the energy-weighted centre
///    of gravity of the returns), reported along the axis. Over a plane of unit normal n (the DTM's
///    local tangent plane), a ray d meets the plane at range D / (n.d); the reported range rho is then
///    kappa times the axis's range r_a, kappa = (n.a) / max_k (n.d_k) (closest) or
///    sum_k w_k (n.a) / (n.d_k) (centre of gravity), over the cone's rays d_k as the sensor samples
///    them (common/core/beam_cone.h, from SensorInfo's width, rays and detection). The footprint
///    s + rho a then lies off the plane by (u.a)(rho - r_a) in depth, u = (-g_n, -g_e, 1) for the DTM
///    gradient g: the expected residual (measured - DTM) is b = (u.a) rho (1 - 1/kappa), negative for
///    a closest return (shallow), and is removed from the measured depth. On flat seabed a 25 deg DVL
///    beam of 4 deg width reads 0.3 m shallow at 22 m; on a slope the bias differs beam by beam, which
///    a position offset otherwise absorbs.
/// 2. Footprint covariance through the slope: residual = dz - g.dh for footprint errors (dh, dz), so
///    var = u^T C u = C_zz - 2 g^T C_hz + g^T C_hh g (C: sensor eq. (9) and attitude errors, in N).
/// 3. DTM representation error: a bilinear DTM of cells dn x de misses the terrain's curvature. For a
///    surface of second derivatives f_nn, f_ee over the cell, the bilinear interpolant's error at (s, t)
///    in the cell is -(f_nn s (dn - s) + f_ee t (de - t)) / 2 (the f_ne term is interpolated exactly);
///    over a footprint uniform in the cell E[s (dn - s)] = dn^2 / 6 and E[s^2 (dn - s)^2] = dn^4 / 30
///    (the linear interpolation error of de Boor, A Practical Guide to Splines, ch. II, per axis), so
///      E[e^2] = (f_nn^2 dn^4 / 30 + f_ee^2 de^4 / 30 + 2 f_nn f_ee dn^2 de^2 / 36) / 4.
///    The moments of f_nn, f_ee come from the DTM's second differences over the 5 x 5 nodes nearest the
///    footprint, less what the node noise sigma adds (6 sigma^2 / d^4 to a square, 4 sigma^2 / (dn^2 de^2)
///    to the product) and its sampling error. Relief finer than the DTM's cells that its curvature does
///    not show is not seen (on the 5 m fractal truth of the tests: 0.0047 m^2 modelled, 0.0057 m^2 real).
/// 4. Errors common to the ping: the vehicle depth error and the attitude errors move every beam of a
///    ping together. Beam i's residual loads them through L_i = u_i^T J_i (J: d d_N / d attitude); the
///    beams' common covariance L_i S L_j^T + sigma_depth^2 is summarised by its mean over pairs i != j,
///    a level common to every beam (Meas::common_var_m2, which the likelihoods integrate out exactly:
///    pmf_likelihood.h), and each beam keeps the rest of its own variance. Pings of a batch do not
///    share their level (each ping's errors are its own): batches keep every beam independent.
///
/// 5. Beams that share DTM nodes share their errors: two footprints within a cell or two of each other
///    read some of the same nodes, so their DTM errors correlate (covariance sigma^2 sum_k w_k(a) w_k(b)
///    over the shared nodes' bilinear weights). account_for_shared_nodes() adds to each beam kept for
///    an update the sum of those covariances with the update's other beams and with the footprints the
///    estimator used in the last `memory_s`: the variance that makes n equally correlated beams carry
///    the information they have, n / (v + (n - 1) c), instead of n / v. Decimation then trades beams for
///    this inflation instead of being the only guard.
///
/// Where: the terms are averaged over the 3 x 3 Gauss-Hermite points of the estimate's Gaussian (at
/// +-sqrt(3) sigma along its axes, sigma capped at `spread_cap_m`), and the spread of the cone bias over
/// those points is added to the variance (the bias is one number per beam, the belief is not a point).
#include <cstddef>
#include <array>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <optional>
#include <utility>
#include <vector>

#include "common/core/beam_cone.h"
#include "common/terrain/map.h"
#include "terrain_nav/estimator.h"
#include "terrain_nav/estimator_config.h"
#include "terrain_nav/meas.h"

namespace terrlab::nav {

/// The lattice of a bilinear DTM, for the representation term: cell size and, for a grid in the local
/// frame, its origin (second differences are then taken at the nearest node, where the node noise's
/// share of them is exactly 6 sigma^2 / d^4). none: another interpolation (bicubic errors are of fourth
/// order; nearest has no gradient) or plug-in (layered mosaics): no representation term.
struct DtmLattice {
  double dnorth_m = 0, deast_m = 0;
  bool local = false;  ///< north0/east0 are the local frame's node origin
  double north0_m = 0, east0_m = 0;
};
std::optional<DtmLattice> bilinear_dtm_lattice(const terrain::Map& map);

/// Per beam what the model found (tests, diagnostics).
struct BeamModelTerms {
  double cone_bias_m = 0.0;          ///< expected measured - DTM (removed from the measurement)
  double cone_bias_var_m2 = 0.0;     ///< its spread over the belief
  double footprint_var_m2 = 0.0;     ///< u^T C u
  double representation_var_m2 = 0.0;
};

/// Whether an estimator counts the DTM nodes its beams share (part 5): not TERCOM. In a dense multibeam
/// batch the row-sum inflation flattened its matching surface until a second minimum took a third of the
/// mass (contract test: 1 sigma 33 m at a 2 m error), so its batches keep their beams independent (open).
bool counts_shared_nodes(const EstimatorConfig& config);

class BeamModel {
 public:
  explicit BeamModel(double spread_cap_m = 30.0) : spread_cap_m_(spread_cap_m) {}
  BeamModel(const BeamModel&) = delete;
  BeamModel& operator=(const BeamModel&) = delete;

  /// Corrects each beam's depth for its cone, sets var_depth_m2 to the beam's own variance (without
  /// the Map's std_m, which the estimators add per lookup) and meas.common_var_m2. `estimate`: the
  /// navigation error the vehicle is believed to have (delta and covariance); `terms` (optional) gets
  /// one entry a beam.
  void apply(Meas& meas, const terrain::Map& map, const Estimate& estimate, std::vector<BeamModelTerms>* terms = nullptr);

  /// Part 5 above, after decimation: `meas` holds the beams the estimator will use (placed at
  /// `estimate`); they are remembered for `memory_s`. Local bilinear grids only (elsewhere: nothing).
  void account_for_shared_nodes(Meas& meas, const terrain::Map& map, const Estimate& estimate, double memory_s);
  /// The navigation solution jumped: remembered footprints were placed by it.
  void navigation_jump(const Eigen::Vector2d& jump_NE_m);

  /// The cone bias b = (u.a) rho (1 - 1/kappa) of one beam over a plane of DTM gradient g (north, east).
  double cone_bias_m(const MeasBeam& beam, const Eigen::Vector2d& g);

  /// The representation variance of a bilinear DTM of cells dn x de over a surface of constant second
  /// derivatives f_nn, f_ee (the formula above).
  static double representation_var_m2(double f_nn, double f_ee, double dn_m, double de_m);

  /// Bilinear node weights of a footprint on a local lattice: its four nodes and their weights.
  struct NodeWeights {
    std::array<long, 4> row{}, col{};
    std::array<double, 4> w{};
  };

 private:
  const std::vector<ConeRay>& cone(double width_rad, int rays);
  double representation_near(const terrain::Map& map, const DtmLattice& lattice, const terrain::NorthEast& p);
  double representation_at(const terrain::Map& map, const DtmLattice& lattice, const terrain::NorthEast& node);
  double spread_cap_m_;
  std::map<std::pair<double, int>, std::vector<ConeRay>> cones_;
  std::vector<terrain::NorthEast> pts_;
  terrain::MapSamples samples_;
  struct Footprint {
    double north_m, east_m;
    std::int64_t stamp_ns;
    NodeWeights nodes;   ///< on the lattice of the update that used it
    std::int64_t cell;   ///< node_key of its cell
  };
  std::vector<Footprint> used_;  ///< footprints of earlier updates (account_for_shared_nodes)
  bool used_moved_ = false;      ///< a navigation jump moved them: their nodes are stale
  std::unordered_map<std::int64_t, std::vector<std::size_t>> past_by_cell_;
  std::unordered_map<std::int64_t, double> representation_cache_;  ///< per nearest node of a local grid
  std::vector<terrain::NorthEast> rep_pts_;  ///< footprints of account_for_shared_nodes
  terrain::MapSamples rep_samples_;
};

}  // namespace terrlab::nav
