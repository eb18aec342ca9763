#pragma once

/// TerrLab's second simulator's navigation (paper section IV, simulator 2): the true trajectory (a
/// post-processed real one) moved by a pure, constant 3D translation. It stands for a real-time
/// solution that is off by an unknown but fixed amount, which the terrain navigation must find. The
/// reported covariance is what the configuration declares (the user's belief about the offset); fixes
/// are not fused (a translated truth has nothing to correct: aiding is a configuration error).

#include <cstdint>

#include "ins_bridge/epoch_nav_model.h"

namespace terrlab::ins {

struct TranslationOptions {
  double north_m = 0, east_m = 0, down_m = 0;  ///< the translation, local level frame at the truth
  double horizontal_std_m = 10;                ///< declared 1-sigma of the north and east offsets
  double depth_std_m = 0.5;
  double attitude_std_rad = 0.0017;            ///< declared roll/pitch/heading 1-sigma (attitude is the truth's)
  double history_s = 30;
};

/// A navigation epoch of TranslationModel: a truth sample as received.
struct TruthEpoch {
  SimTime t{0};
  TruthSample truth;
};

class TranslationModel final : public EpochNavModel<TruthEpoch> {
 public:
  /// Throws std::invalid_argument for non-finite values, negative standard deviations or history_s <= 0.
  explicit TranslationModel(const TranslationOptions& options);

  void add_truth(const TruthSample& truth) override;
  /// Counted as rejected: there is no filter to fuse it into.
  FixOutcome add_fix(const PositionFixSample& fix) override;
  /// The latest truth moved on by its velocity to t, then translated.
  std::optional<NavOutput> predict(SimTime t) const override;

 private:
  NavOutput output(const TruthEpoch& e) const override { return translated(e.truth); }
  NavOutput translated(const TruthSample& truth) const;

  TranslationOptions options_;
};

}  // namespace terrlab::ins
