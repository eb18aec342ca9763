#include "terrain_nav/estimator.h"
#include "terrain_nav/particle_filter.h"
#include "terrain_nav/pmf_2d.h"
#include "terrain_nav/pmf_2d_adaptive.h"
#include "terrain_nav/pmf_3d.h"
#include "terrain_nav/tercom.h"

namespace terrlab::nav {

std::unique_ptr<Estimator> make_estimator(const EstimatorConfig& config) {
  switch (config.algorithm) {
    case Algorithm::kPmf2d: return std::make_unique<Pmf2d>(config);
    case Algorithm::kPmf2dAdaptive: return std::make_unique<Pmf2dAdaptive>(config);
    case Algorithm::kPmf3d: return std::make_unique<Pmf3d>(config);
    case Algorithm::kTercom: return std::make_unique<Tercom>(config);
    case Algorithm::kPf2d:
    case Algorithm::kPf3d: return std::make_unique<ParticleFilter>(config);
  }
  throw std::invalid_argument("unknown algorithm");
}

}  // namespace terrlab::nav
