#pragma once
/// The terrain information an estimator gained since it last handed some to the INS, as an equivalent
/// measurement (issue 14; the "tracklet" / channel-filter decorrelation of distributed estimation):
/// per update  Y += P_post⁻¹ − P_pred⁻¹  and  y += P_post⁻¹ x_post − P_pred⁻¹ x_pred, where pred is the
/// estimator's own belief after its drift prediction and post after the update (Gaussian moments).
/// Fused by the INS as a measurement of the navigation error with information Y, the likelihoods of
/// the pings count once: a recursive filter's posterior also holds its prior (at the start the INS's
/// own covariance, later the fixes the INS already fused), which the INS must not count again.
///
/// A single beam informs one direction (along the slope), and the moments of a non-Gaussian belief
/// can lose information in a direction (an eigenvalue of Y below zero). take() hands out only the
/// directions with enough new information (λ ≥ min_gain × the posterior's information along them);
/// the rest, negative parts included, stays and is offset by later updates, so noise in the moments
/// is not published one-sidedly.
#include <optional>

#include <Eigen/Core>

namespace terrlab::nav {

/// An equivalent measurement of the navigation error delta = p_true − p_nav (north/east), in
/// information form: directions without information have zero eigenvalues of `info`.
struct InformationIncrement {
  Eigen::Matrix2d info_NE_per_m2 = Eigen::Matrix2d::Zero();  ///< Y, symmetric positive semi-definite
  Eigen::Vector2d delta_NE_m = Eigen::Vector2d::Zero();      ///< Y⁺ y: the measured delta (minimum norm)
  int rank = 0;                                              ///< 1 or 2 informative directions
};

/// A 2x2 covariance or information matrix made exactly symmetric (its mean with its transpose): sums
/// such as Σ w d dᵀ come out asymmetric by an ulp, and a consumer may rightly insist on symmetry.
Eigen::Matrix2d symmetric(const Eigen::Matrix2d& m);

class InformationAccumulator {
 public:
  /// One update: the belief before (after the drift prediction) and after. Non-positive-definite
  /// moments are ignored (returns false).
  bool add(const Eigen::Vector2d& x_pred, const Eigen::Matrix2d& P_pred, const Eigen::Vector2d& x_post,
           const Eigen::Matrix2d& P_post);
  /// The navigation jumped by `jump_NE_m`: every delta moves by −jump (y −= Y jump).
  void navigation_jump(const Eigen::Vector2d& jump_NE_m);
  /// The directions where Y holds at least min_gain × the posterior information P_post⁻¹ along them
  /// (P_post: the estimator's current covariance); removed from the accumulator. nullopt: none yet.
  std::optional<InformationIncrement> take(const Eigen::Matrix2d& P_post, double min_gain);
  /// Forgets everything (a re-initialised filter: what it held was wrong).
  void clear();

  const Eigen::Matrix2d& information() const { return Y_; }
  const Eigen::Vector2d& information_vector() const { return y_; }

 private:
  Eigen::Matrix2d Y_ = Eigen::Matrix2d::Zero();
  Eigen::Vector2d y_ = Eigen::Vector2d::Zero();
};

}  // namespace terrlab::nav
