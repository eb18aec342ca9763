#pragma once
/// Bootstrap particle filters (paper §V.C, Figure 4; Gordon et al. 1993, Bergman 1999): 2D
/// (horizontal navigation error) and 3D (plus the vehicle depth error, [14]). Particles drawn from
/// the prior; each update first diffuses them by the drift accumulated since the last update plus
/// a process-noise floor (so a hovering vehicle keeps exploring), weights them by the beams'
/// likelihood (Gaussian or Student-t, absolute or relative profile), and resamples systematically
/// when the effective sample size falls below resample_ess * N.
/// 3D with Gaussian beams: the depth error is linear-Gaussian given a particle's position, so each
/// particle carries it as a mean and variance updated by a scalar Kalman filter and weighted by the
/// marginal likelihood (Rao-Blackwellised; far fewer particles than a sampled third axis needs).
/// With the Student-t PDF the depth error is sampled per particle (plain bootstrap).
/// Random draws: RandomStream(seed, "nav/<name>/prior" | ".../process" | ".../resample"); the
/// diffusion and roughening normals by the ziggurat on the streams' raw outputs (ziggurat_normal.h).
/// Enough particles for the prior: the first informative updates must leave many distinct ones
/// inside the posterior (e.g. 5000 for a 25 m prior and a 2-3 m posterior), or their spread
/// understates it.
#include <vector>

#include "common/core/random_stream.h"
#include "terrain_nav/estimator.h"

namespace terrlab::nav {

class ParticleFilter final : public Estimator {
 public:
  /// config.algorithm kPf2d or kPf3d.
  explicit ParticleFilter(EstimatorConfig config);
  Snapshot snapshot() const override;
  std::size_t size() const { return w_.size(); }
  const std::vector<double>& weights() const { return w_; }
  double effective_sample_size() const;
  Eigen::Matrix2d update_process_noise_NE_m2() const override {
    return Eigen::Matrix2d::Identity() * config_.noise_floor_m * config_.noise_floor_m;
  }

 protected:
  void do_reset(const Prior& prior) override;
  void do_predict(const Eigen::Matrix3d& Q) override { pending_Q_ += Q; }
  UpdateReport do_update(const Meas& meas, const terrain::Map& map) override;
  Estimate do_estimate() const override;
  void do_shift(const Eigen::Vector2d& d) override {
    for (double& v : n_) v += d.x();
    for (double& v : e_) v += d.y();
  }

 private:
  void resample();
  void diffuse();
  bool three_d_;
  RandomStream prior_rng_, process_rng_, resample_rng_;
  std::vector<double> n_, e_, b_, w_;  ///< north, east, depth bias (3D) per particle; weights
  std::vector<double> level_;          ///< 2D: per-particle bias level (weighted mean residual)
  std::vector<double> level_var_;
  std::vector<double> bias_var_;       ///< 3D Rao-Blackwellised: variance of b_ per particle
  Eigen::Matrix3d pending_Q_ = Eigen::Matrix3d::Zero();
  // Scratch of an update, kept between calls (no allocation in the hot path).
  std::vector<terrain::NorthEast> pts_;        ///< footprints, beam-major: [b * N + i]
  std::vector<double> z_, vb_, logv_, wbar_;   ///< per beam: bottom depth, variance without the DTM, ...
  std::vector<double> ll_, chi2_;              ///< per particle: log-likelihood, chi2 per beam
  std::vector<double> ee_, vv_, lv_, iv_;      ///< per valid beam of a particle (general path)
  std::vector<double> tmp_;                    ///< median scratch; resampling's gather
  terrain::MapSamples samples_;
  std::size_t beams_used_ = 0;
};

/// Systematic resampling (one uniform draw u0 in [0, 1/N)): indices of the survivors.
std::vector<std::size_t> systematic_resample(const std::vector<double>& w, double u0);

}  // namespace terrlab::nav
