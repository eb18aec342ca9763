#include "terrain_nav/beam_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "common/terrain/bilinear_map.h"
#include "common/terrain/native_grid.h"

namespace terrlab::nav {

namespace {

/// 3-point Gauss-Hermite rule for a standard normal: nodes 0, +-sqrt(3), weights 2/3, 1/6.
constexpr std::array<double, 3> kNode = {-1.7320508075688772, 0.0, 1.7320508075688772};
constexpr std::array<double, 3> kWeight = {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0};
constexpr int kPoints = 9;

/// The mean square bilinear interpolation error (beam_model.h) from E[f_nn^2], E[f_ee^2], E[f_nn f_ee].
double representation_from_moments(double nn, double ee, double ne, double dn, double de) {
  const double dn2 = dn * dn, de2 = de * de;
  return (nn * dn2 * dn2 / 30.0 + ee * de2 * de2 / 30.0 + 2.0 * ne * dn2 * de2 / 36.0) / 4.0;
}

/// One key for a node or cell (row i, column j) of a lattice.
std::int64_t node_key(std::int64_t i, std::int64_t j) {
  return (i << 32) ^ static_cast<std::int64_t>(static_cast<std::uint32_t>(static_cast<std::int32_t>(j)));
}

}  // namespace

bool counts_shared_nodes(const EstimatorConfig& config) {
  return config.measurement_model == MeasurementModel::kSensor && config.algorithm != Algorithm::kTercom;
}

std::optional<DtmLattice> bilinear_dtm_lattice(const terrain::Map& map) {
  if (const auto* m = dynamic_cast<const terrain::BilinearMap*>(&map)) {
    const terrain::GridGeometry& g = m->grid().geometry();
    return DtmLattice{g.dnorth_m, g.deast_m, true, g.north0_m, g.east0_m};
  }
  if (const auto* m = dynamic_cast<const terrain::NativeGridMap<terrain::BilinearMap>*>(&map)) {
    // The file's cells (projected metres; the scale factor of a UTM or polar grid is within 0.1 %).
    const terrain::GridGeometry& g = m->native_grid().geometry();
    return DtmLattice{g.dnorth_m, g.deast_m, false, 0.0, 0.0};
  }
  return std::nullopt;
}

const std::vector<ConeRay>& BeamModel::cone(double width_rad, int rays) {
  const auto key = std::make_pair(width_rad, rays);
  auto it = cones_.find(key);
  if (it == cones_.end()) it = cones_.emplace(key, sample_cone(width_rad, rays)).first;
  return it->second;
}

double BeamModel::cone_bias_m(const MeasBeam& beam, const Eigen::Vector2d& g) {
  if (beam.detection == ConeDetection::kAxis || beam.rays_per_beam <= 1 || !(beam.beam_width_rad > 0) ||
      !(beam.range_m > 0) || !g.allFinite()) {
    return 0.0;
  }
  const Eigen::Vector3d u(-g.x(), -g.y(), 1.0);
  const Eigen::Vector3d n = u.normalized();
  const Eigen::Vector3d a = beam.R_N_beam.col(2);
  const double na = n.dot(a);
  if (!(na > 1e-6)) return 0.0;  // the axis does not meet the tangent plane (grazing): no model
  double kappa = 1.0;
  const std::vector<ConeRay>& rays = cone(beam.beam_width_rad, beam.rays_per_beam);
  if (beam.detection == ConeDetection::kClosest) {
    double best = na;
    for (const ConeRay& r : rays) best = std::max(best, n.dot(beam.R_N_beam * r.direction));
    kappa = na / best;
  } else {
    double sw = 0.0, s = 0.0;
    for (const ConeRay& r : rays) {
      const double nd = n.dot(beam.R_N_beam * r.direction);
      if (!(nd > 1e-6)) continue;  // a ray that never meets the plane returns nothing
      sw += r.weight;
      s += r.weight * na / nd;
    }
    if (sw > 0) kappa = s / sw;
  }
  return u.dot(a) * beam.range_m * (1.0 - 1.0 / kappa);
}

double BeamModel::representation_var_m2(double f_nn, double f_ee, double dn, double de) {
  return representation_from_moments(f_nn * f_nn, f_ee * f_ee, f_nn * f_ee, dn, de);
}

namespace {

using NodeWeights = BeamModel::NodeWeights;

NodeWeights node_weights(const DtmLattice& L, double north_m, double east_m) {
  const double fi = (north_m - L.north0_m) / L.dnorth_m, fj = (east_m - L.east0_m) / L.deast_m;
  const double i0 = std::floor(fi), j0 = std::floor(fj), s = fi - i0, t = fj - j0;
  NodeWeights n;
  const double ws[4] = {(1 - s) * (1 - t), (1 - s) * t, s * (1 - t), s * t};
  for (int k = 0; k < 4; ++k) {
    n.row[static_cast<std::size_t>(k)] = static_cast<long>(i0) + (k >= 2 ? 1 : 0);
    n.col[static_cast<std::size_t>(k)] = static_cast<long>(j0) + (k % 2);
    n.w[static_cast<std::size_t>(k)] = ws[k];
  }
  return n;
}

/// The key of the cell a footprint is in (its first node).
std::int64_t cell_key(const NodeWeights& n) { return node_key(n.row[0], n.col[0]); }

/// sum_k w_k(a) w_k(b) over the nodes a and b share.
double shared_weight(const NodeWeights& a, const NodeWeights& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) {
      if (a.row[i] == b.row[j] && a.col[i] == b.col[j]) s += a.w[i] * b.w[j];
    }
  }
  return s;
}

}  // namespace

void BeamModel::navigation_jump(const Eigen::Vector2d& d) {
  if (!d.allFinite()) return;
  for (Footprint& f : used_) {
    f.north_m += d.x();
    f.east_m += d.y();
  }
  used_moved_ = !used_.empty();
}

void BeamModel::account_for_shared_nodes(Meas& meas, const terrain::Map& map, const Estimate& est, double memory_s) {
  const std::optional<DtmLattice> L = bilinear_dtm_lattice(map);
  if (!L || !L->local || meas.beams.empty()) return;
  const auto memory_ns = static_cast<std::int64_t>(memory_s * 1e9);
  std::erase_if(used_, [&](const Footprint& f) { return meas.stamp_ns - f.stamp_ns > memory_ns; });
  const terrain::NorthEast c = map.frame().to_local({meas.lat_rad, meas.lon_rad});
  const Eigen::Vector2d delta = est.delta_NE_m.allFinite() ? est.delta_NE_m : Eigen::Vector2d::Zero();
  const std::size_t nb = meas.beams.size();
  std::vector<NodeWeights> now(nb);
  rep_pts_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    rep_pts_[b] = {c.north_m + delta.x() + meas.beams[b].d_N_m.x(), c.east_m + delta.y() + meas.beams[b].d_N_m.y()};
    now[b] = node_weights(*L, rep_pts_[b].north_m, rep_pts_[b].east_m);
  }
  map.query_batch(rep_pts_, terrain::MapFields::kStd, rep_samples_);
  if (used_moved_) {
    for (Footprint& f : used_) {
      f.nodes = node_weights(*L, f.north_m, f.east_m);
      f.cell = cell_key(f.nodes);
    }
    used_moved_ = false;
  }
  // Earlier footprints by DTM cell: only those within two cells can share a node.
  past_by_cell_.clear();
  for (std::size_t j = 0; j < used_.size(); ++j) past_by_cell_[used_[j].cell].push_back(j);
  const double reach2 = 4.0 * (L->dnorth_m * L->dnorth_m + L->deast_m * L->deast_m);  // nodes can be shared
  for (std::size_t b = 0; b < nb; ++b) {
    if (rep_samples_.status[b] != terrain::MapStatus::kOk) continue;
    double own = 0.0;
    for (double w : now[b].w) own += w * w;
    if (!(own > 0)) continue;
    // Node variance from the Map's std at the footprint (sigma^2 sum w^2 there).
    const double sigma2 = rep_samples_.std_m[b] * rep_samples_.std_m[b] / own;
    double shared = 0.0;
    auto near = [&](double n, double e) {
      const double dn = n - rep_pts_[b].north_m, de = e - rep_pts_[b].east_m;
      return dn * dn + de * de < reach2;
    };
    for (std::size_t o = 0; o < nb; ++o) {
      if (o != b && near(rep_pts_[o].north_m, rep_pts_[o].east_m)) shared += shared_weight(now[b], now[o]);
    }
    for (int di = -2; di <= 2; ++di) {
      for (int dj = -2; dj <= 2; ++dj) {
        const auto it = past_by_cell_.find(node_key(now[b].row[0] + di, now[b].col[0] + dj));
        if (it == past_by_cell_.end()) continue;
        for (std::size_t j : it->second) {
          if (near(used_[j].north_m, used_[j].east_m)) shared += shared_weight(now[b], used_[j].nodes);
        }
      }
    }
    meas.beams[b].var_depth_m2 += sigma2 * shared;
  }
  for (std::size_t b = 0; b < nb; ++b) {
    used_.push_back({rep_pts_[b].north_m, rep_pts_[b].east_m, meas.beams[b].stamp_ns, now[b], cell_key(now[b])});
  }
}

double BeamModel::representation_near(const terrain::Map& map, const DtmLattice& L, const terrain::NorthEast& p) {
  const double dn = L.dnorth_m, de = L.deast_m;
  terrain::NorthEast base = p;
  std::int64_t key = 0;
  if (L.local) {
    // A local grid's answer depends on the nearest node only: kept per node (the DTM does not change).
    const double i = std::round((p.north_m - L.north0_m) / dn), j = std::round((p.east_m - L.east0_m) / de);
    base.north_m = L.north0_m + i * dn;
    base.east_m = L.east0_m + j * de;
    key = node_key(static_cast<std::int64_t>(i), static_cast<std::int64_t>(j));
    if (const auto it = representation_cache_.find(key); it != representation_cache_.end()) return it->second;
  }
  const double v = representation_at(map, L, base);
  if (L.local) representation_cache_.emplace(key, v);
  return v;
}

double BeamModel::representation_at(const terrain::Map& map, const DtmLattice& L, const terrain::NorthEast& base) {
  const double dn = L.dnorth_m, de = L.deast_m;
  // The 5 x 5 nodes about `base` and the ring around them: one 7 x 7 lattice.
  constexpr int kHalf = 2, kSide = 2 * kHalf + 3;
  map.query_offsets(base, terrain::OffsetGrid{-(kHalf + 1) * dn, -(kHalf + 1) * de, dn, de, kSide, kSide},
                    terrain::MapFields::kDepth | terrain::MapFields::kStd, rep_samples_);
  auto at = [&](int i, int j) { return static_cast<std::size_t>(i * kSide + j); };
  // Mean second differences at lag d over the nodes: squared per axis, and their product.
  std::array<double, 2> v1{};
  double cross = 0.0, noise = 0.0;
  int used = 0;
  for (int i = 1; i < kSide - 1; ++i) {
    for (int j = 1; j < kSide - 1; ++j) {
      const std::size_t k[5] = {at(i, j), at(i + 1, j), at(i - 1, j), at(i, j + 1), at(i, j - 1)};
      bool ok = true;
      for (std::size_t q : k) ok = ok && rep_samples_.status[q] == terrain::MapStatus::kOk;
      if (!ok) continue;
      const double* h = rep_samples_.depth_m.data();
      const double dnn = h[k[1]] + h[k[2]] - 2.0 * h[k[0]], dee = h[k[3]] + h[k[4]] - 2.0 * h[k[0]];
      v1[0] += dnn * dnn;
      v1[1] += dee * dee;
      cross += dnn * dee;
      noise += rep_samples_.std_m[k[0]] * rep_samples_.std_m[k[0]];
      ++used;
    }
  }
  if (used == 0) return 0.0;
  // Independent node errors of variance sigma^2 add 6 sigma^2 to a squared second difference and
  // 4 sigma^2 to the product of the two axes' (the shared centre node); their sampling error over
  // `used` nodes (sqrt(2 / used) of it) is taken off too, so that noise alone does not read as relief.
  const double sigma2 = noise / used, margin = 1.0 + std::sqrt(2.0 / used);
  const double nn = std::max(0.0, v1[0] / used - 6.0 * sigma2 * margin);
  const double ee = std::max(0.0, v1[1] / used - 6.0 * sigma2 * margin);
  const double lim = std::sqrt(nn * ee);
  const double ne = std::clamp(cross / used - 4.0 * sigma2, -lim, lim);
  // In units of the second differences D = f'' d^2: (D_nn^2 / 30 + D_ee^2 / 30 + 2 D_nn D_ee / 36) / 4.
  return representation_from_moments(nn / (dn * dn * dn * dn), ee / (de * de * de * de), ne / (dn * dn * de * de), dn, de);
}

void BeamModel::apply(Meas& meas, const terrain::Map& map, const Estimate& est, std::vector<BeamModelTerms>* terms) {
  const std::size_t nb = meas.beams.size();
  if (terms) terms->assign(nb, BeamModelTerms{});
  meas.common_var_m2 = 0.0;
  if (nb == 0) return;
  // The belief's Gauss-Hermite points (offsets from the navigation solution, map frame).
  Eigen::Matrix2d P = est.cov_NE_m2;
  P = 0.5 * (P + P.transpose());
  Eigen::Vector2d ax0 = Eigen::Vector2d::Zero(), ax1 = Eigen::Vector2d::Zero();
  if (P.allFinite()) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(P);
    for (int k = 0; k < 2; ++k) {
      const double s = std::min(std::sqrt(std::max(0.0, es.eigenvalues()(k))), spread_cap_m_);
      (k == 0 ? ax0 : ax1) = s * es.eigenvectors().col(k);
    }
  }
  const Eigen::Vector2d delta = est.delta_NE_m.allFinite() ? est.delta_NE_m : Eigen::Vector2d::Zero();
  std::array<Eigen::Vector2d, kPoints> off;
  std::array<double, kPoints> w{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      off[static_cast<std::size_t>(3 * i + j)] = delta + kNode[static_cast<std::size_t>(i)] * ax0 + kNode[static_cast<std::size_t>(j)] * ax1;
      w[static_cast<std::size_t>(3 * i + j)] = kWeight[static_cast<std::size_t>(i)] * kWeight[static_cast<std::size_t>(j)];
    }
  }
  const std::optional<DtmLattice> lattice = bilinear_dtm_lattice(map);
  const terrain::NorthEast c = map.frame().to_local({meas.lat_rad, meas.lon_rad});
  pts_.resize(nb * kPoints);
  for (std::size_t b = 0; b < nb; ++b) {
    for (std::size_t q = 0; q < kPoints; ++q) {
      pts_[b * kPoints + q] = {c.north_m + off[q].x() + meas.beams[b].d_N_m.x(), c.east_m + off[q].y() + meas.beams[b].d_N_m.y()};
    }
  }
  map.query_batch(pts_, terrain::MapFields::kAll, samples_);
  const bool ping_level = meas.pings == 1 && nb >= 2;
  Eigen::RowVector3d L_sum = Eigen::RowVector3d::Zero();
  double LSL_sum = 0.0, min_common_diag = std::numeric_limits<double>::infinity();
  Eigen::Vector3d S = meas.beams.front().att_var_rad2;
  double depth_var = meas.beams.front().vehicle_depth_var_m2;
  for (std::size_t b = 0; b < nb; ++b) {
    MeasBeam& beam = meas.beams[b];
    double sw = 0, bias = 0, bias2 = 0, foot = 0, rep = 0;
    Eigen::Vector2d gbar = Eigen::Vector2d::Zero();
    for (std::size_t q = 0; q < kPoints; ++q) {
      const std::size_t k = b * kPoints + q;
      if (samples_.status[k] != terrain::MapStatus::kOk) continue;
      const Eigen::Vector2d g(samples_.ddepth_dnorth[k], samples_.ddepth_deast[k]);
      if (!g.allFinite()) continue;
      const Eigen::Vector3d u(-g.x(), -g.y(), 1.0);
      const double bq = cone_bias_m(beam, g);
      sw += w[q];
      bias += w[q] * bq;
      bias2 += w[q] * bq * bq;
      foot += w[q] * u.dot(beam.cov_N_m2 * u);
      gbar += w[q] * g;
    }
    if (!(sw > 0)) continue;  // off the map at every belief point: the estimators skip it anyway
    bias /= sw;
    const double bias_var = std::max(0.0, bias2 / sw - bias * bias);
    foot /= sw;
    if (lattice) rep = representation_near(map, *lattice, {c.north_m + delta.x() + beam.d_N_m.x(), c.east_m + delta.y() + beam.d_N_m.y()});
    gbar /= sw;
    beam.d_N_m.z() -= bias;
    beam.var_depth_m2 = foot + rep + bias_var + beam.vehicle_depth_var_m2;
    if (terms) (*terms)[b] = {bias, bias_var, foot, rep};
    const Eigen::Vector3d u(-gbar.x(), -gbar.y(), 1.0);
    const Eigen::RowVector3d L = u.transpose() * beam.J_att_N;
    L_sum += L;
    const double LSL = L.cwiseProduct(L).dot(S.transpose());
    LSL_sum += LSL;
    min_common_diag = std::min(min_common_diag, LSL + depth_var);
  }
  if (!ping_level || !std::isfinite(min_common_diag)) return;
  // Mean common covariance over pairs i != j: (sum L) S (sum L)^T - sum L S L^T, plus the depth's.
  const double n = static_cast<double>(nb);
  const double pairs = L_sum.cwiseProduct(L_sum).dot(S.transpose()) - LSL_sum;
  const double common = std::clamp(pairs / (n * (n - 1.0)) + depth_var, 0.0, min_common_diag);
  if (!(common > 0)) return;
  for (MeasBeam& beam : meas.beams) beam.var_depth_m2 = std::max(1e-6, beam.var_depth_m2 - common);
  meas.common_var_m2 = common;
}

}  // namespace terrlab::nav
