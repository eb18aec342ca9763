#pragma once

/// The bridge from a real navigation system (issue 6 part 5): a navigation log in a documented CSV
/// format, imported and republished in lockstep as NavSolution.
///
/// Format (UTF-8 text, one header line naming the columns, then one row per epoch; comma separated;
/// blank lines and lines starting with '#' are skipped; columns in any order, extra columns ignored):
///
///   required: time_s, lat_deg, lon_deg, depth_m, roll_deg, pitch_deg, heading_deg,
///             north_std_m, east_std_m, depth_std_m, roll_std_deg, pitch_std_deg, heading_std_deg
///   optional: cov_ne_m2 (north-east covariance; default 0), cov_nn_m2, cov_ee_m2 (default the
///             squared stds), vn_mps, ve_mps, vd_mps (velocity in N; default 0)
///
/// time_s is simulation time (seconds since scenario start), strictly increasing; every value finite;
/// stds >= 0; |lat| <= 90. Errors are ExternalNavError with "FILE:LINE: problem" (the header is line 1
/// unless comments precede it): a missing column, a non-monotonic time, NaN, a short row, text that is
/// not a number.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "ins_bridge/nav_types.h"

namespace terrlab::ins {

class ExternalNavError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads the whole file (or text, `name` standing for the file in messages).
std::vector<NavOutput> read_external_nav_csv(const std::filesystem::path& file);
std::vector<NavOutput> parse_external_nav_csv(const std::string& text, const std::string& name);

}  // namespace terrlab::ins
