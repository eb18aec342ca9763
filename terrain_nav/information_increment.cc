#include "terrain_nav/information_increment.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace terrlab::nav {

Eigen::Matrix2d symmetric(const Eigen::Matrix2d& m) { return 0.5 * (m + m.transpose()); }

namespace {

/// Eigenvalues of Y within this share of its largest are the moments' rounding, not information.
constexpr double kNoiseShare = 1e-3;

bool information_of(const Eigen::Matrix2d& P, Eigen::Matrix2d& info) {
  const Eigen::Matrix2d S = symmetric(P);
  Eigen::LLT<Eigen::Matrix2d> llt(S);
  if (!S.allFinite() || llt.info() != Eigen::Success) return false;
  info = symmetric(llt.solve(Eigen::Matrix2d::Identity()));
  return true;
}

}  // namespace

bool InformationAccumulator::add(const Eigen::Vector2d& x_pred, const Eigen::Matrix2d& P_pred,
                                 const Eigen::Vector2d& x_post, const Eigen::Matrix2d& P_post) {
  Eigen::Matrix2d I_pred, I_post;
  if (!x_pred.allFinite() || !x_post.allFinite() || !information_of(P_pred, I_pred) || !information_of(P_post, I_post)) {
    return false;
  }
  Y_ = symmetric(Y_ + I_post - I_pred);
  y_ += I_post * x_post - I_pred * x_pred;
  return true;
}

void InformationAccumulator::navigation_jump(const Eigen::Vector2d& jump) {
  if (jump.allFinite()) y_ -= Y_ * jump;
}

std::optional<InformationIncrement> InformationAccumulator::take(const Eigen::Matrix2d& P_post, double min_gain) {
  Eigen::Matrix2d I_post;
  if (!information_of(P_post, I_post)) return std::nullopt;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(Y_);
  const double noise = kNoiseShare * es.eigenvalues().cwiseAbs().maxCoeff();
  enum class Use { kPublish, kKeep, kDrop };
  Use use[2];
  int published = 0;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d u = es.eigenvectors().col(i);
    const double lambda = es.eigenvalues()(i);
    if (std::abs(lambda) <= noise) {
      use[i] = Use::kDrop;  // rounding of the moments, of either sign: dropped alike (if anything is published)
    } else if (lambda > 0 && lambda >= min_gain * u.dot(I_post * u)) {
      use[i] = Use::kPublish;
      ++published;
    } else {
      use[i] = Use::kKeep;
    }
  }
  if (published == 0) return std::nullopt;
  InformationIncrement inc;
  Eigen::Matrix2d keep_Y = Eigen::Matrix2d::Zero();
  Eigen::Vector2d keep_y = Eigen::Vector2d::Zero();
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d u = es.eigenvectors().col(i);
    const double lambda = es.eigenvalues()(i);
    if (use[i] == Use::kPublish) {
      inc.info_NE_per_m2 += lambda * u * u.transpose();
      inc.delta_NE_m += u * (u.dot(y_) / lambda);
      ++inc.rank;
    } else if (use[i] == Use::kKeep) {
      keep_Y += lambda * u * u.transpose();
      keep_y += u * u.dot(y_);
    }
  }
  inc.info_NE_per_m2 = symmetric(inc.info_NE_per_m2);
  Y_ = symmetric(keep_Y);
  y_ = keep_y;
  return inc;
}

void InformationAccumulator::clear() {
  Y_.setZero();
  y_.setZero();
}

}  // namespace terrlab::nav
