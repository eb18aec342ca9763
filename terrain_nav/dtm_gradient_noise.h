#pragma once
/// The covariance of the DTM error's gradient at a position: the node errors of the Map's error
/// model (paper eq. (5)-(6): node std, correlation rho^|drow| rho^|dcol|) through the derivative
/// of the bilinear interpolation. A DTM gradient is the terrain's plus this noise, so the outer
/// product g g^T of DTM gradients overstates the terrain's by this covariance on average; the
/// Fisher information of a batch of beams is sum (g g^T - C) / var (TERCOM's ML theory).
/// Known for the bilinear Map exactly and, in the same form, approximately for the bicubic one;
/// other plug-ins (nearest: no gradient) have no model and get std::nullopt.
#include <optional>

#include <Eigen/Core>

#include "common/terrain/map.h"

namespace terrlab::nav {

std::optional<Eigen::Matrix2d> dtm_gradient_noise_cov(const terrain::Map& map, const terrain::NorthEast& p_ne);

}  // namespace terrlab::nav
