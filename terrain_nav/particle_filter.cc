#include "terrain_nav/particle_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

namespace terrlab::nav {

std::vector<std::size_t> systematic_resample(const std::vector<double>& w, double u0) {
  const std::size_t n = w.size();
  std::vector<std::size_t> idx(n);
  double c = w[0];
  std::size_t i = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const double u = u0 + static_cast<double>(j) / static_cast<double>(n);
    while (u > c && i + 1 < n) c += w[++i];
    idx[j] = i;
  }
  return idx;
}

ParticleFilter::ParticleFilter(EstimatorConfig config)
    : Estimator(std::move(config)),
      three_d_(config_.algorithm == Algorithm::kPf3d),
      prior_rng_(config_.seed, "nav/" + config_.name + "/prior"),
      process_rng_(config_.seed, "nav/" + config_.name + "/process"),
      resample_rng_(config_.seed, "nav/" + config_.name + "/resample") {}

void ParticleFilter::do_reset(const Prior& prior) {
  const std::size_t n = static_cast<std::size_t>(config_.particles);
  n_.resize(n);
  e_.resize(n);
  b_.assign(n, 0.0);
  w_.assign(n, 1.0 / static_cast<double>(n));
  level_.assign(n, 0.0);
  level_var_.assign(n, 0.0);
  const bool rb = three_d_ && config_.pdf == MeasurementPdf::kGaussian;
  bias_var_.assign(n, rb ? prior.depth_std_m * prior.depth_std_m : 0.0);
  const Eigen::Matrix2d L = prior.cov_NE_m2.llt().matrixL();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d z(prior_rng_.normal(), prior_rng_.normal());
    const Eigen::Vector2d x = prior.mean_NE_m + L * z;
    n_[i] = x.x();
    e_[i] = x.y();
    if (three_d_ && !rb) b_[i] = prior_rng_.normal(0.0, prior.depth_std_m);
  }
  pending_Q_.setZero();
}

double ParticleFilter::effective_sample_size() const {
  double s = 0;
  for (double w : w_) s += w * w;
  return s > 0 ? 1.0 / s : 0.0;
}

void ParticleFilter::resample() {
  const std::vector<std::size_t> idx = systematic_resample(w_, resample_rng_.uniform01() / static_cast<double>(w_.size()));
  auto pick = [&](std::vector<double>& v) {
    std::vector<double> o(v.size());
    for (std::size_t j = 0; j < idx.size(); ++j) o[j] = v[idx[j]];
    v.swap(o);
  };
  pick(n_);
  pick(e_);
  pick(b_);
  pick(level_);
  pick(level_var_);
  pick(bias_var_);
  std::fill(w_.begin(), w_.end(), 1.0 / static_cast<double>(w_.size()));
  ++counters_.resamples;
  // Roughening (Gordon, Salmond & Smith 1993): jitter of K * E * N^(-1/d) per axis, E the spread
  // of the survivors, against sample impoverishment after resampling.
  const double d = three_d_ ? 3.0 : 2.0;
  const double f = config_.roughening_k * std::pow(static_cast<double>(w_.size()), -1.0 / d);
  auto spread = [](const std::vector<double>& v) {
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return *hi - *lo;
  };
  const double sn = f * spread(n_), se = f * spread(e_);
  const bool sampled_bias = three_d_ && config_.pdf != MeasurementPdf::kGaussian;
  const double sb = sampled_bias ? f * spread(b_) : 0.0;
  for (std::size_t i = 0; i < w_.size(); ++i) {
    n_[i] += resample_rng_.normal(0.0, sn);
    e_[i] += resample_rng_.normal(0.0, se);
    if (sampled_bias) b_[i] += resample_rng_.normal(0.0, sb);
  }
}

UpdateReport ParticleFilter::do_update(const Meas& meas, const terrain::Map& map) {
  UpdateReport rep;
  const std::size_t np = w_.size(), nb = meas.beams.size();
  // Diffusion: drift since the last update plus the floor.
  const double floor2 = config_.noise_floor_m * config_.noise_floor_m;
  Eigen::Matrix2d Qh = pending_Q_.topLeftCorner<2, 2>() + floor2 * Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d L = Qh.llt().matrixL();
  const bool rb = three_d_ && config_.pdf == MeasurementPdf::kGaussian;
  const double qz = std::max(pending_Q_(2, 2), 0.0) + (three_d_ ? 0.01 * floor2 : 0.0);
  for (std::size_t i = 0; i < np; ++i) {
    const Eigen::Vector2d v = L * Eigen::Vector2d(process_rng_.normal(), process_rng_.normal());
    n_[i] += v.x();
    e_[i] += v.y();
    if (rb) {
      bias_var_[i] += qz;
    } else if (three_d_) {
      b_[i] += process_rng_.normal(0.0, std::sqrt(qz));
    }
  }
  pending_Q_.setZero();

  const terrain::NorthEast centre = map.frame().to_local({meas.lat_rad, meas.lon_rad});
  pts_.resize(np * nb);
  std::vector<double> z(nb), vb(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    z[b] = meas.bottom_depth_m(b);
    vb[b] = std::max(1e-6, meas.beams[b].var_depth_m2 + config_.extra_std_m * config_.extra_std_m);
  }
  for (std::size_t i = 0; i < np; ++i) {
    for (std::size_t b = 0; b < nb; ++b) {
      pts_[i * nb + b] = {centre.north_m + n_[i] + meas.beams[b].d_N_m.x(), centre.east_m + e_[i] + meas.beams[b].d_N_m.y()};
    }
  }
  map.query_batch(pts_, terrain::MapFields::kDepth | terrain::MapFields::kStd, samples_);
  double vbar = 0;
  std::size_t nv = 0;
  for (std::size_t k = 0; k < pts_.size() && nv < 1000; ++k) {
    if (samples_.status[k] == terrain::MapStatus::kOk) {
      vbar += samples_.std_m[k] * samples_.std_m[k];
      ++nv;
    }
  }
  if (nv == 0) return rep;  // no particle has any beam on the map
  vbar /= static_cast<double>(nv);
  std::vector<double> ll(np), ee(nb), vv(nb), tmp, logv(nb), wbar(nb);
  lv_.resize(nb);
  iv_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    logv[b] = std::log(vb[b] + vbar);
    wbar[b] = 1.0 / (vb[b] + vbar);
  }
  std::vector<double> chi2(np, 0.0);
  const double nu = config_.student_nu;
  const bool fused = !three_d_ && config_.pdf == MeasurementPdf::kGaussian && config_.profile != ProfileMode::kRelativeMedian;
  for (std::size_t i = 0; fused && i < np; ++i) {
    // Gaussian 2D, absolute or relative mean: sufficient sums in one pass (the hot path).
    double missing = 0, sw = 0, swe = 0, swee = 0, sl = 0;
    std::size_t n = 0;
    const std::size_t k0 = i * nb;
    for (std::size_t b = 0; b < nb; ++b) {
      if (samples_.status[k0 + b] != terrain::MapStatus::kOk) {
        missing += 1.0 + logv[b];
        continue;
      }
      const double e = z[b] - samples_.depth_m[k0 + b];
      const double vm = samples_.std_m[k0 + b] * samples_.std_m[k0 + b];
      const double iv = 1.0 / (vb[b] + vm);
      sw += iv;
      swe += e * iv;
      swee += e * e * iv;
      const double x = (vm - vbar) * wbar[b];  // log(var) to second order about the mean map variance
      sl += logv[b] + x - 0.5 * x * x;
      ++n;
    }
    double c2 = swee;
    if (n > 0) {
      level_[i] = swe / sw;
      level_var_[i] = 1.0 / sw;
      if (config_.profile == ProfileMode::kRelativeMean) c2 = std::max(0.0, swee - swe * swe / sw);
    }
    chi2[i] = n ? c2 / static_cast<double>(n) : 0.0;
    ll[i] = -0.5 * (c2 + sl + missing);
  }
  for (std::size_t i = 0; !fused && i < np; ++i) {
    std::size_t n = 0;
    double missing = 0, sw = 0, swe = 0;
    for (std::size_t b = 0; b < nb; ++b) {
      const std::size_t k = i * nb + b;
      if (samples_.status[k] != terrain::MapStatus::kOk) {
        missing += 1.0 + logv[b];
        continue;
      }
      ee[n] = z[b] - samples_.depth_m[k];
      const double vm = samples_.std_m[k] * samples_.std_m[k];
      vv[n] = vb[b] + vm;
      iv_[n] = 1.0 / vv[n];
      // log(var) to second order about the mean map variance (one log a beam, not a beam-particle).
      const double x = (vm - vbar) * wbar[b];
      lv_[n] = logv[b] + x - 0.5 * x * x;
      sw += iv_[n];
      swe += ee[n] * iv_[n];
      ++n;
    }
    double lv = three_d_ && config_.profile == ProfileMode::kAbsolute ? b_[i] : 0.0;
    if (n > 0) {
      level_[i] = swe / sw;
      level_var_[i] = 1.0 / sw;
      if (config_.profile == ProfileMode::kRelativeMean) lv = swe / sw;
      if (config_.profile == ProfileMode::kRelativeMedian) {
        tmp.assign(ee.begin(), ee.begin() + static_cast<std::ptrdiff_t>(n));
        auto mid = tmp.begin() + static_cast<std::ptrdiff_t>(n / 2);
        std::nth_element(tmp.begin(), mid, tmp.end());
        lv = *mid;
      }
    }
    double s = missing, c2 = 0;
    if (rb && config_.profile == ProfileMode::kAbsolute && n > 0) {
      // Marginal likelihood of e_b = b + noise with b ~ N(b_i, P_i); then the scalar Kalman update.
      const double P = bias_var_[i];
      double sr = 0;
      for (std::size_t j = 0; j < n; ++j) {
        const double r = ee[j] - b_[i];
        sr += r * iv_[j];
        c2 += r * r * iv_[j];
        s += lv_[j];
      }
      const double Pn = 1.0 / (sw + 1.0 / P);
      s += c2 - sr * sr * Pn + std::log1p(P * sw);
      chi2[i] = (c2 - sr * sr * Pn) / static_cast<double>(n);
      b_[i] += Pn * sr;
      bias_var_[i] = Pn;
      ll[i] = -0.5 * s;
      continue;
    }
    for (std::size_t j = 0; j < n; ++j) {
      const double r = ee[j] - lv;
      const double q = r * r * iv_[j];
      c2 += q;
      s += (config_.pdf == MeasurementPdf::kGaussian ? q : (nu + 1.0) * std::log1p(q / nu)) + lv_[j];
    }
    chi2[i] = n ? c2 / static_cast<double>(n) : 0.0;
    ll[i] = -0.5 * s;
  }
  double mx = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < np; ++i) {
    if (w_[i] > 0) mx = std::max(mx, ll[i]);
  }
  double sum = 0;
  for (std::size_t i = 0; i < np; ++i) {
    w_[i] *= std::exp(ll[i] - mx);
    sum += w_[i];
  }
  if (!(sum > 0)) {  // every surviving weight underflowed: restart from the likelihood alone
    sum = 0;
    for (std::size_t i = 0; i < np; ++i) sum += w_[i] = std::exp(ll[i] - mx);
  }
  for (double& w : w_) w /= sum;
  rep.chi2_per_beam = chi2[static_cast<std::size_t>(std::max_element(w_.begin(), w_.end()) - w_.begin())];
  rep.applied = true;
  rep.beams_used = beams_used_ = nb;
  if (effective_sample_size() < config_.resample_ess * static_cast<double>(np)) resample();
  return rep;
}

Estimate ParticleFilter::do_estimate() const {
  Estimate est;
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  double mb = 0, ml = 0;
  for (std::size_t i = 0; i < w_.size(); ++i) {
    m += w_[i] * Eigen::Vector2d(n_[i], e_[i]);
    mb += w_[i] * b_[i];
    ml += w_[i] * level_[i];
  }
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero();
  double vb = 0, vl = 0;
  Eigen::Vector2d cross = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < w_.size(); ++i) {
    const Eigen::Vector2d d(n_[i] - m.x(), e_[i] - m.y());
    P += w_[i] * d * d.transpose();
    vb += w_[i] * ((b_[i] - mb) * (b_[i] - mb) + bias_var_[i]);
    vl += w_[i] * ((level_[i] - ml) * (level_[i] - ml) + level_var_[i]);
    cross += w_[i] * (b_[i] - mb) * d;
  }
  est.delta_NE_m = m;
  est.cov_NE_m2 = P + pending_Q_.topLeftCorner<2, 2>();
  if (three_d_) {
    est.depth_bias_m = mb;
    est.depth_bias_std_m = std::sqrt(vb + pending_Q_(2, 2));
    est.depth_is_state = true;
    est.cov_NE_bias = cross;
  } else {
    est.depth_bias_m = ml;
    est.depth_bias_std_m = std::sqrt(vl);
  }
  est.beams_used = beams_used_;
  return est;
}

Snapshot ParticleFilter::snapshot() const {
  Snapshot s;
  s.is_grid = false;
  s.north_m.assign(n_.begin(), n_.end());
  s.east_m.assign(e_.begin(), e_.end());
  s.weight.assign(w_.begin(), w_.end());
  return s;
}

}  // namespace terrlab::nav
