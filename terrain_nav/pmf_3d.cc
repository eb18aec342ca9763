#include "terrain_nav/pmf_3d.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "terrain_nav/drift_convolution.h"

namespace terrlab::nav {

void Pmf3d::do_reset(const Prior& prior) {
  PointMassGrid g;
  g.layout(prior.mean_NE_m, config_.half_width_m, config_.cells);
  g.set_gaussian(prior.mean_NE_m, prior.cov_NE_m2);
  cells_ = g.cells;
  nz_ = config_.depth_cells;
  dz_ = 2.0 * config_.depth_half_width_m / (nz_ - 1);
  const std::size_t nc = cells_.size();
  mass_.assign(nc * static_cast<std::size_t>(nz_), 0.0);
  double s = 0;
  for (int k = 0; k < nz_; ++k) {
    const double b = bias_at(k);
    const double pk = std::exp(-0.5 * b * b / (prior.depth_std_m * prior.depth_std_m));
    for (std::size_t c = 0; c < nc; ++c) s += mass_[static_cast<std::size_t>(k) * nc + c] = pk * g.mass[c];
  }
  for (double& v : mass_) v /= s;
}

void Pmf3d::do_predict(const Eigen::Matrix3d& Q) {
  const double dn = cells_.dnorth_m, de = cells_.deast_m;
  const Eigen::Matrix2d Qc{{Q(0, 0) / (dn * dn), Q(0, 1) / (dn * de)}, {Q(1, 0) / (dn * de), Q(1, 1) / (de * de)}};
  const std::size_t nc = cells_.size();
  std::vector<double> layer(nc);
  for (int k = 0; k < nz_; ++k) {
    std::copy_n(mass_.begin() + static_cast<std::ptrdiff_t>(k * nc), nc, layer.begin());
    convolve_drift(layer, cells_.n_north, cells_.n_east, Qc, config_.convolution);
    std::copy(layer.begin(), layer.end(), mass_.begin() + static_cast<std::ptrdiff_t>(k * nc));
  }
  // Depth axis: each cell's column of layers.
  convolve_axis(mass_, nz_, static_cast<int>(nc), static_cast<int>(nc), 1, std::sqrt(std::max(Q(2, 2), 0.0)) / dz_);
  double s = 0;
  for (double v : mass_) s += v;
  for (double& v : mass_) v /= s;
}

UpdateReport Pmf3d::do_update(const Meas& meas, const terrain::Map& map) {
  UpdateReport rep;
  const terrain::NorthEast centre = map.frame().to_local({meas.lat_rad, meas.lon_rad});
  BeamSoA beams = make_beams(meas, config_.extra_std_m);
  beams.fold_common();  // the depth bias is a state here: the common level is not integrated out twice
  add_cell_extent_variance(map, centre, cells_, beams);
  const std::size_t nc = cells_.size();
  std::vector<double> ll(nc * static_cast<std::size_t>(nz_));
  std::vector<double> layer_ll, chi2(nc, 0.0);
  bool any = false;
  const bool stats = config_.pdf == MeasurementPdf::kGaussian && config_.profile != ProfileMode::kRelativeMedian;
  if (stats) {
    CellStats st;
    lik_.stats(map, centre, cells_, beams, config_.map_lookup, config_.lattice_max_spacing_m, st);
    any = st.any_valid();
    for (int k = 0; k < nz_; ++k) {
      gaussian_loglik(st, config_.profile, config_.profile == ProfileMode::kAbsolute ? bias_at(k) : 0.0, layer_ll);
      std::copy(layer_ll.begin(), layer_ll.end(), ll.begin() + static_cast<std::ptrdiff_t>(k * nc));
    }
    for (std::size_t c = 0; c < nc; ++c) {
      if (st.n[c] > 0) {
        chi2[c] = std::max(0.0, static_cast<double>(st.s2[c]) - static_cast<double>(st.s1[c]) * st.s1[c] / st.s0[c]) / st.n[c];
      }
    }
  } else {
    CellResiduals r;
    lik_.residuals(map, centre, cells_, beams, config_.map_lookup, config_.lattice_max_spacing_m, r);
    any = std::any_of(r.e.begin(), r.e.end(), [](float v) { return v == v; });
    std::vector<double>* c2 = &chi2;
    for (int k = 0; k < nz_; ++k) {
      const double b = config_.profile == ProfileMode::kAbsolute ? bias_at(k) : 0.0;
      residual_loglik(r, config_.profile, config_.pdf, config_.student_nu, b, layer_ll, nullptr, k == nz_ / 2 ? c2 : nullptr);
      std::copy(layer_ll.begin(), layer_ll.end(), ll.begin() + static_cast<std::ptrdiff_t>(k * nc));
    }
  }
  if (!any) return rep;
  double mx = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < mass_.size(); ++i) {
    if (mass_[i] > 0) mx = std::max(mx, ll[i] + std::log(mass_[i]));
  }
  double s = 0;
  for (std::size_t i = 0; i < mass_.size(); ++i) {
    mass_[i] = mass_[i] > 0 ? std::exp(ll[i] + std::log(mass_[i]) - mx) : 0.0;
    s += mass_[i];
  }
  for (double& v : mass_) v /= s;
  // Follow the mass horizontally by whole cells.
  PointMassGrid m = marginal();
  const std::size_t best = m.argmax();
  rep.chi2_per_beam = chi2[best];
  const Eigen::Vector2d mean = m.mean();
  const double hn = 0.5 * (cells_.n_north - 1) * cells_.dnorth_m, he = 0.5 * (cells_.n_east - 1) * cells_.deast_m;
  const Eigen::Vector2d off = mean - Eigen::Vector2d(cells_.north0_m + hn, cells_.east0_m + he);
  if (std::abs(off.x()) > 0.25 * hn || std::abs(off.y()) > 0.25 * he) {
    const int di = static_cast<int>(std::lround(off.x() / cells_.dnorth_m)), dj = static_cast<int>(std::lround(off.y() / cells_.deast_m));
    std::vector<double> out(mass_.size(), 0.0);
    const int n = cells_.n_north, w = cells_.n_east;
    for (int k = 0; k < nz_; ++k) {
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < w; ++j) {
          const int si = i + di, sj = j + dj;
          if (si < 0 || sj < 0 || si >= n || sj >= w) continue;
          out[static_cast<std::size_t>(k) * nc + static_cast<std::size_t>(i * w + j)] =
              mass_[static_cast<std::size_t>(k) * nc + static_cast<std::size_t>(si * w + sj)];
        }
      }
    }
    mass_.swap(out);
    cells_.north0_m += di * cells_.dnorth_m;
    cells_.east0_m += dj * cells_.deast_m;
    double t = 0;
    for (double v : mass_) t += v;
    for (double& v : mass_) v /= t;
  }
  rep.applied = true;
  rep.beams_used = beams_used_ = beams.size();
  return rep;
}

PointMassGrid Pmf3d::marginal() const {
  PointMassGrid g;
  g.cells = cells_;
  const std::size_t nc = cells_.size();
  g.mass.assign(nc, 0.0);
  for (int k = 0; k < nz_; ++k) {
    for (std::size_t c = 0; c < nc; ++c) g.mass[c] += mass_[static_cast<std::size_t>(k) * nc + c];
  }
  return g;
}

Estimate Pmf3d::do_estimate() const {
  Estimate e;
  const PointMassGrid g = marginal();
  grid_estimate(g, config_.estimate, e.delta_NE_m, e.cov_NE_m2);
  const std::size_t nc = cells_.size();
  double mb = 0, vb = 0;
  Eigen::Vector2d cross = Eigen::Vector2d::Zero();
  std::vector<double> pz(static_cast<std::size_t>(nz_), 0.0);
  for (int k = 0; k < nz_; ++k) {
    for (std::size_t c = 0; c < nc; ++c) pz[static_cast<std::size_t>(k)] += mass_[static_cast<std::size_t>(k) * nc + c];
  }
  if (config_.estimate == PointEstimate::kMl) {
    mb = bias_at(static_cast<int>(std::max_element(pz.begin(), pz.end()) - pz.begin()));
  } else {
    for (int k = 0; k < nz_; ++k) mb += pz[static_cast<std::size_t>(k)] * bias_at(k);
  }
  for (int k = 0; k < nz_; ++k) {
    const double d = bias_at(k) - mb;
    vb += pz[static_cast<std::size_t>(k)] * d * d;
    for (std::size_t c = 0; c < nc; ++c) cross += mass_[static_cast<std::size_t>(k) * nc + c] * d * (g.position(c) - e.delta_NE_m);
  }
  e.depth_bias_m = mb;
  e.depth_bias_std_m = std::sqrt(vb + dz_ * dz_ / 12.0);
  e.depth_is_state = true;
  e.cov_NE_bias = cross;
  e.beams_used = beams_used_;
  return e;
}

Snapshot Pmf3d::snapshot() const { return marginal().snapshot(); }

}  // namespace terrlab::nav
