#include "terrain_nav/tercom.h"

#include "terrain_nav/dtm_gradient_noise.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace terrlab::nav {

void Tercom::do_reset(const Prior& prior) {
  fix_ = prior.mean_NE_m;
  cov_ = prior.cov_NE_m2;
  surface_.layout(Eigen::Vector2d::Zero(), config_.half_width_m, config_.cells);
  surface_.set_uniform();
}

void Tercom::do_predict(const Eigen::Matrix3d& Q) { cov_ += Q.topLeftCorner<2, 2>(); }

double Tercom::window_half_width_m() const {
  if (!nav_cov_.allFinite()) return config_.half_width_m;
  // sigma_max: the navigation error's largest standard deviation (a validation gate of gate_k of it).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(0.5 * (nav_cov_ + nav_cov_.transpose()), Eigen::EigenvaluesOnly);
  const double sigma_max = std::sqrt(std::max(0.0, es.eigenvalues().maxCoeff()));
  return std::min(config_.half_width_m, std::max(config_.tercom_min_half_width_m, config_.tercom_gate_k * sigma_max));
}

UpdateReport Tercom::do_update(const Meas& meas, const terrain::Map& map) {
  UpdateReport rep;
  const terrain::NorthEast centre = map.frame().to_local({meas.lat_rad, meas.lon_rad});
  // The window is centred on the navigation solution (delta = 0) and gated by its covariance: a false
  // fix of the last batch does not move this batch's search.
  const double hw = window_half_width_m();
  surface_.layout(Eigen::Vector2d::Zero(), hw, config_.cells);
  BeamSoA beams = make_beams(meas, config_.extra_std_m);
  beams.fold_common();  // residual PDFs cannot integrate a common level out
  add_cell_extent_variance(map, centre, surface_.cells, beams);
  CellResiduals r;
  lik_.residuals(map, centre, surface_.cells, beams, config_.map_lookup, config_.lattice_max_spacing_m, r);
  const std::size_t nc = r.cells, nb = r.beams;
  correlation_.assign(nc, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> level(nc, 0.0);
  std::vector<std::size_t> count(nc, 0);
  std::size_t max_count = 0;
  std::vector<double> e;
  for (std::size_t k = 0; k < nc; ++k) {
    e.clear();
    double sw = 0, swe = 0;
    for (std::size_t b = 0; b < nb; ++b) {
      const float v = r.e[k * nb + b];
      if (v == v) {
        e.push_back(v);
        sw += 1.0 / r.var[k * nb + b];
        swe += v / r.var[k * nb + b];
      }
    }
    count[k] = e.size();
    max_count = std::max(max_count, e.size());
    if (e.empty()) continue;
    double lv = 0.0;
    if (config_.profile == ProfileMode::kRelativeMean) {
      lv = swe / sw;
    } else if (config_.profile == ProfileMode::kRelativeMedian) {
      auto mid = e.begin() + static_cast<std::ptrdiff_t>(e.size() / 2);
      std::nth_element(e.begin(), mid, e.end());
      lv = *mid;
    }
    level[k] = config_.profile == ProfileMode::kAbsolute ? swe / sw : lv;
    double acc = 0;
    for (double x : e) acc += config_.tercom_metric == TercomMetric::kMad ? std::abs(x - lv) : (x - lv) * (x - lv);
    correlation_[k] = acc / static_cast<double>(e.size());
  }
  if (max_count == 0) return rep;
  // The fix: minimum over the cells that saw (nearly) every beam.
  std::size_t best = 0;
  double best_v = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < nc; ++k) {
    if (count[k] * 10 < max_count * 9 || !(correlation_[k] < best_v)) continue;
    best_v = correlation_[k];
    best = k;
  }
  fix_ = surface_.position(best);
  bias_m_ = level[best];
  // Matching-strength surface as a PDF (uniform prior over the window, uncorrelated beams with the PMF's
  // per-beam likelihood and variance, ML).
  std::vector<double> ll;
  residual_loglik(r, config_.profile, config_.pdf, config_.student_nu, 0.0, ll);
  surface_.set_uniform();
  surface_.multiply(ll);
  double sw = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    const float v = r.var[best * nb + b];
    if (v == v) sw += 1.0 / v;
  }
  bias_std_m_ = sw > 0 ? std::sqrt(1.0 / sw) : 0.0;
  Eigen::Matrix2d cov_pdf = surface_.covariance(fix_);
  cov_pdf(0, 0) += surface_.cells.dnorth_m * surface_.cells.dnorth_m / 12.0;
  cov_pdf(1, 1) += surface_.cells.deast_m * surface_.cells.deast_m / 12.0;
  if (config_.tercom_covariance == TercomCovariance::kPdf) {
    cov_ = cov_pdf;
  } else {
    std::vector<terrain::NorthEast> pts(beams.size());
    for (std::size_t b = 0; b < beams.size(); ++b) {
      pts[b] = {centre.north_m + fix_.x() + beams.north_m[b], centre.east_m + fix_.y() + beams.east_m[b]};
    }
    terrain::MapSamples s;
    map.query_batch(pts, terrain::MapFields::kAll, s);
    Eigen::Vector2d gbar = Eigen::Vector2d::Zero();
    double wsum = 0;
    std::vector<double> w(beams.size(), 0.0);
    for (std::size_t b = 0; b < beams.size(); ++b) {
      if (s.status[b] != terrain::MapStatus::kOk) continue;
      w[b] = 1.0 / (beams.var_m2[b] + s.std_m[b] * s.std_m[b]);
      gbar += w[b] * Eigen::Vector2d(s.ddepth_dnorth[b], s.ddepth_deast[b]);
      wsum += w[b];
    }
    if (config_.profile == ProfileMode::kAbsolute || wsum == 0) gbar.setZero(); else gbar /= wsum;
    // Fisher information sum w (g g^T - C): C the covariance of the DTM error's gradient, which
    // a DTM gradient carries on top of the terrain's (the node errors are already in var_b, so
    // their gradients are no information; measured: without C the sigma came out 0.48-0.64x the
    // PMF's). The expected Hessian of the PMF's log-likelihood has the same -C from the residuals
    // times the DTM error's curvature.
    Eigen::Matrix2d info = Eigen::Matrix2d::Zero();
    for (std::size_t b = 0; b < beams.size(); ++b) {
      if (w[b] == 0) continue;
      const Eigen::Vector2d g = Eigen::Vector2d(s.ddepth_dnorth[b], s.ddepth_deast[b]) - gbar;
      info += w[b] * g * g.transpose();
      if (const std::optional<Eigen::Matrix2d> C = dtm_gradient_noise_cov(map, pts[b])) info -= w[b] * *C;
    }
    // The debiased sum can lose definiteness where the terrain is flatter than the DTM's noise.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(info);
    info = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * eig.eigenvectors().transpose();
    // Information no better than the window allows (uniform prior over the search area).
    info += Eigen::Matrix2d::Identity() * 3.0 / (hw * hw);
    cov_ = info.inverse();
    // The large-batch assumption fails when the surface has other minima or a long valley (flat or
    // self-similar terrain): then the surface spreads far wider than the ML theory says. Where the
    // surface's covariance exceeds 9x (3x in sigma) the theoretical one in some direction, report
    // the surface's.
    const Eigen::Matrix2d excess = cov_pdf - 9.0 * cov_;
    if (excess.eigenvalues().real().maxCoeff() > 0.0) cov_ = cov_pdf;
  }
  rep.applied = true;
  rep.beams_used = beams_used_ = nb;
  double chi2 = 0;
  std::size_t n = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    const float v = r.e[best * nb + b];
    if (v == v) {
      const double d = v - (config_.profile == ProfileMode::kAbsolute ? 0.0 : level[best]);
      chi2 += d * d / r.var[best * nb + b];
      ++n;
    }
  }
  rep.chi2_per_beam = n ? chi2 / static_cast<double>(n) : 0.0;
  return rep;
}

Estimate Tercom::do_estimate() const {
  Estimate e;
  e.delta_NE_m = fix_;
  e.cov_NE_m2 = cov_;
  e.depth_bias_m = bias_m_;
  e.depth_bias_std_m = bias_std_m_;
  e.beams_used = beams_used_;
  return e;
}

}  // namespace terrlab::nav
