#include "common/config/readers.h"

#include <regex>

#include "common/core/rotations.h"

namespace terrlab::config {

bool is_name(std::string_view text) {
  static const std::regex kName("[A-Za-z0-9_.-]+");
  return std::regex_match(text.begin(), text.end(), kName);
}

void check_name(const Section& s, std::string_view key, const std::string& name) {
  if (!is_name(name)) s.fail(key, "must be letters, digits, '_', '-' or '.', got '" + name + "'");
}

void get_deg(Section& s, std::string_view key, double& rad, const Check& check) {
  double deg = rad_to_deg(rad);
  s.get(key, deg, check);
  rad = deg_to_rad(deg);
}

}  // namespace terrlab::config
