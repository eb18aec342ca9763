#include "terrain_nav/particle_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "terrain_nav/ziggurat_normal.h"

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
    tmp_.resize(v.size());
    for (std::size_t j = 0; j < idx.size(); ++j) tmp_[j] = v[idx[j]];
    v.swap(tmp_);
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
    n_[i] += sn * ZigguratNormal::draw(resample_rng_);
    e_[i] += se * ZigguratNormal::draw(resample_rng_);
    if (sampled_bias) b_[i] += sb * ZigguratNormal::draw(resample_rng_);
  }
}

namespace {

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define TERRLAB_PF_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define TERRLAB_PF_CLONES
#endif

/// One beam's terms for the particles [0, m) of a block (status, depth, std: the Map's answers at
/// the beam's footprint for each), added to the block's Gaussian sums: w = 1 / (vb + std^2),
/// sum w, sum w e, sum w e^2 and log(var) to second order about the mean map variance vbar (x
/// the relative deviation: no log per particle-beam); a beam without an answer adds its expected
/// term 1 + log(vb + vbar) instead. Branch-free so that it vectorises.
TERRLAB_PF_CLONES
void add_beam(std::size_t m, const terrain::MapStatus* st, const double* depth, const double* sd, double z, double vb,
              double vbar, double logv, double wbar, double* sw, double* swe, double* swee, double* sl, double* cnt) {
  for (std::size_t j = 0; j < m; ++j) {
    const bool ok = st[j] == terrain::MapStatus::kOk;
    const double vm = ok ? sd[j] * sd[j] : vbar;
    const double e = ok ? z - depth[j] : 0.0;
    const double iv = ok ? 1.0 / (vb + vm) : 0.0;
    const double x = (vm - vbar) * wbar;
    sw[j] += iv;
    swe[j] += e * iv;
    swee[j] += e * e * iv;
    sl[j] += ok ? logv + x - 0.5 * x * x : 1.0 + logv;
    cnt[j] += ok ? 1.0 : 0.0;
  }
}

}  // namespace

void ParticleFilter::diffuse() {
  // Drift since the last update plus the floor, one ziggurat normal a particle and axis.
  const std::size_t np = w_.size();
  const double floor2 = config_.noise_floor_m * config_.noise_floor_m;
  const Eigen::Matrix2d Qh = pending_Q_.topLeftCorner<2, 2>() + floor2 * Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d L = Qh.llt().matrixL();
  const double l00 = L(0, 0), l10 = L(1, 0), l11 = L(1, 1);
  const bool rb = three_d_ && config_.pdf == MeasurementPdf::kGaussian;
  const double qz = std::max(pending_Q_(2, 2), 0.0) + (three_d_ ? 0.01 * floor2 : 0.0);
  const double sz = std::sqrt(qz);
  for (std::size_t i = 0; i < np; ++i) {
    const double a = ZigguratNormal::draw(process_rng_), b = ZigguratNormal::draw(process_rng_);
    n_[i] += l00 * a;
    e_[i] += l10 * a + l11 * b;
    if (rb) {
      bias_var_[i] += qz;
    } else if (three_d_) {
      b_[i] += sz * ZigguratNormal::draw(process_rng_);
    }
  }
  pending_Q_.setZero();
}

UpdateReport ParticleFilter::do_update(const Meas& meas, const terrain::Map& map) {
  UpdateReport rep;
  const std::size_t np = w_.size(), nb = meas.beams.size();
  diffuse();
  const bool rb = three_d_ && config_.pdf == MeasurementPdf::kGaussian;
  const bool fused = !three_d_ && config_.pdf == MeasurementPdf::kGaussian && config_.profile != ProfileMode::kRelativeMedian;
  const double common = fused && config_.profile == ProfileMode::kAbsolute ? meas.common_var_m2 : 0.0;

  // Footprints beam-major (k = b * np + i): each beam's answers for all particles are contiguous.
  const terrain::NorthEast centre = map.frame().to_local({meas.lat_rad, meas.lon_rad});
  pts_.resize(np * nb);
  z_.resize(nb);
  vb_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    z_[b] = meas.bottom_depth_m(b);
    vb_[b] = std::max(1e-6, meas.beams[b].var_depth_m2 + config_.extra_std_m * config_.extra_std_m);
    if (!fused) vb_[b] += meas.common_var_m2;  // only the fused sums integrate the common level out
    const double dn = centre.north_m + meas.beams[b].d_N_m.x(), de = centre.east_m + meas.beams[b].d_N_m.y();
    terrain::NorthEast* p = pts_.data() + b * np;
    for (std::size_t i = 0; i < np; ++i) p[i] = {dn + n_[i], de + e_[i]};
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
  logv_.resize(nb);
  wbar_.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    logv_[b] = std::log(vb_[b] + vbar);
    wbar_[b] = 1.0 / (vb_[b] + vbar);
  }
  ll_.resize(np);
  chi2_.resize(np);
  if (fused) {
    // Gaussian 2D, absolute or relative mean (the hot path): sufficient sums per particle, in
    // blocks of particles that stay in L1 while every beam is added.
    constexpr std::size_t kBlock = 256;
    double sw[kBlock], swe[kBlock], swee[kBlock], sl[kBlock], cnt[kBlock];
    const bool relative = config_.profile == ProfileMode::kRelativeMean;
    for (std::size_t i0 = 0; i0 < np; i0 += kBlock) {
      const std::size_t m = std::min(kBlock, np - i0);
      std::fill_n(sw, m, 0.0);
      std::fill_n(swe, m, 0.0);
      std::fill_n(swee, m, 0.0);
      std::fill_n(sl, m, 0.0);
      std::fill_n(cnt, m, 0.0);
      for (std::size_t b = 0; b < nb; ++b) {
        const std::size_t k0 = b * np + i0;
        add_beam(m, samples_.status.data() + k0, samples_.depth_m.data() + k0, samples_.std_m.data() + k0, z_[b], vb_[b],
                 vbar, logv_[b], wbar_[b], sw, swe, swee, sl, cnt);
      }
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t i = i0 + j;
        double c2 = swee[j], ld = sl[j];
        if (cnt[j] > 0) {
          level_[i] = swe[j] / sw[j];
          level_var_[i] = 1.0 / sw[j];
          if (relative) c2 = std::max(0.0, swee[j] - swe[j] * level_[i]);
          if (common > 0) {  // a level common to the beams, integrated out (pmf_likelihood.h)
            c2 = std::max(0.0, c2 - swe[j] * swe[j] / (sw[j] + 1.0 / common));
            ld += std::log1p(common * sw[j]);
          }
        }
        chi2_[i] = cnt[j] > 0 ? c2 / cnt[j] : 0.0;
        ll_[i] = -0.5 * (c2 + ld);
      }
    }
  }
  ee_.resize(nb);
  vv_.resize(nb);
  lv_.resize(nb);
  iv_.resize(nb);
  const double nu = config_.student_nu;
  for (std::size_t i = 0; !fused && i < np; ++i) {
    std::size_t n = 0;
    double missing = 0, sw = 0, swe = 0;
    for (std::size_t b = 0; b < nb; ++b) {
      const std::size_t k = b * np + i;
      if (samples_.status[k] != terrain::MapStatus::kOk) {
        missing += 1.0 + logv_[b];
        continue;
      }
      ee_[n] = z_[b] - samples_.depth_m[k];
      const double vm = samples_.std_m[k] * samples_.std_m[k];
      vv_[n] = vb_[b] + vm;
      iv_[n] = 1.0 / vv_[n];
      // log(var) to second order about the mean map variance (one log a beam, not a beam-particle).
      const double x = (vm - vbar) * wbar_[b];
      lv_[n] = logv_[b] + x - 0.5 * x * x;
      sw += iv_[n];
      swe += ee_[n] * iv_[n];
      ++n;
    }
    double lv = three_d_ && config_.profile == ProfileMode::kAbsolute ? b_[i] : 0.0;
    if (n > 0) {
      level_[i] = swe / sw;
      level_var_[i] = 1.0 / sw;
      if (config_.profile == ProfileMode::kRelativeMean) lv = swe / sw;
      if (config_.profile == ProfileMode::kRelativeMedian) {
        tmp_.assign(ee_.begin(), ee_.begin() + static_cast<std::ptrdiff_t>(n));
        auto mid = tmp_.begin() + static_cast<std::ptrdiff_t>(n / 2);
        std::nth_element(tmp_.begin(), mid, tmp_.end());
        lv = *mid;
      }
    }
    double s = missing, c2 = 0;
    if (rb && config_.profile == ProfileMode::kAbsolute && n > 0) {
      // Marginal likelihood of e_b = b + noise with b ~ N(b_i, P_i); then the scalar Kalman update.
      const double P = bias_var_[i];
      double sr = 0;
      for (std::size_t j = 0; j < n; ++j) {
        const double r = ee_[j] - b_[i];
        sr += r * iv_[j];
        c2 += r * r * iv_[j];
        s += lv_[j];
      }
      const double Pn = 1.0 / (sw + 1.0 / P);
      s += c2 - sr * sr * Pn + std::log1p(P * sw);
      chi2_[i] = (c2 - sr * sr * Pn) / static_cast<double>(n);
      b_[i] += Pn * sr;
      bias_var_[i] = Pn;
      ll_[i] = -0.5 * s;
      continue;
    }
    for (std::size_t j = 0; j < n; ++j) {
      const double r = ee_[j] - lv;
      const double q = r * r * iv_[j];
      c2 += q;
      s += (config_.pdf == MeasurementPdf::kGaussian ? q : (nu + 1.0) * std::log1p(q / nu)) + lv_[j];
    }
    chi2_[i] = n ? c2 / static_cast<double>(n) : 0.0;
    ll_[i] = -0.5 * s;
  }
  // Weights: one exp a particle (not a particle-beam).
  double mx = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < np; ++i) {
    if (w_[i] > 0) mx = std::max(mx, ll_[i]);
  }
  double sum = 0;
  for (std::size_t i = 0; i < np; ++i) {
    w_[i] *= std::exp(ll_[i] - mx);
    sum += w_[i];
  }
  if (!(sum > 0)) {  // every surviving weight underflowed: restart from the likelihood alone
    mx = *std::max_element(ll_.begin(), ll_.end());
    sum = 0;
    for (std::size_t i = 0; i < np; ++i) sum += w_[i] = std::exp(ll_[i] - mx);
  }
  const double inv_sum = 1.0 / sum;
  double s2 = 0;
  std::size_t best = 0;
  for (std::size_t i = 0; i < np; ++i) {
    w_[i] *= inv_sum;
    s2 += w_[i] * w_[i];
    if (w_[i] > w_[best]) best = i;
  }
  rep.chi2_per_beam = chi2_[best];
  rep.applied = true;
  rep.beams_used = beams_used_ = nb;
  if (1.0 / s2 < config_.resample_ess * static_cast<double>(np)) resample();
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
