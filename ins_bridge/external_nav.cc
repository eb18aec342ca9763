#include "ins_bridge/external_nav.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "common/core/csv_table.h"
#include "common/core/rotations.h"
#include "common/core/text_file.h"

namespace terrlab::ins {
namespace {

const std::vector<std::string>& required_columns() {
  static const std::vector<std::string> c = {"time_s",      "lat_deg",     "lon_deg",      "depth_m",
                                             "roll_deg",    "pitch_deg",   "heading_deg",  "north_std_m",
                                             "east_std_m",  "depth_std_m", "roll_std_deg", "pitch_std_deg",
                                             "heading_std_deg"};
  return c;
}

}  // namespace

std::vector<NavOutput> parse_external_nav_csv(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::map<std::string, std::size_t> col;
  std::size_t n_cols = 0;
  std::vector<NavOutput> out;
  int prev_line = 0;
  auto fail = [&](int at, const std::string& what) -> void {
    throw ExternalNavError(name + ":" + std::to_string(at) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim_blanks(line);
    if (t.empty() || t[0] == '#') continue;
    const auto cells = split_csv_line(t);
    if (col.empty()) {
      for (std::size_t i = 0; i < cells.size(); ++i) col[cells[i]] = i;
      n_cols = cells.size();
      for (const auto& c : required_columns()) {
        if (!col.count(c)) fail(line_no, "missing column '" + c + "' in the header");
      }
      continue;
    }
    if (cells.size() != n_cols) {
      fail(line_no, "row has " + std::to_string(cells.size()) + " fields, the header " + std::to_string(n_cols));
    }
    auto value = [&](const std::string& c) -> std::optional<double> {
      auto it = col.find(c);
      if (it == col.end()) return std::nullopt;
      const std::string& s = cells[it->second];
      double v = 0;
      if (s == "nan" || s == "NaN" || s == "NAN") fail(line_no, "column '" + c + "' is NaN");
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) {
        fail(line_no, "column '" + c + "': '" + s + "' is not a number");
      }
      if (!std::isfinite(v)) fail(line_no, "column '" + c + "' is not finite (" + s + ")");
      return v;
    };
    auto req = [&](const std::string& c) { return *value(c); };
    NavOutput o;
    const double t_s = req("time_s");
    // from_seconds throws std::invalid_argument past int64 ns (found by tests/fuzz/external_nav_fuzzer).
    if (!(std::abs(t_s) <= 9.2e9)) fail(line_no, "time_s " + cells[col.at("time_s")] + " is outside the simulation clock (|time_s| <= 9.2e9 s)");
    o.t = from_seconds(t_s);
    if (!out.empty() && o.t <= out.back().t) {
      std::ostringstream s;
      s << "time_s " << t_s << " is not after " << to_seconds(out.back().t) << " (line " << prev_line
        << "): time must increase";
      fail(line_no, s.str());
    }
    const double lat = req("lat_deg");
    if (std::abs(lat) > 90) fail(line_no, "lat_deg must be in [-90, 90]");
    o.lat_rad = deg_to_rad(lat);
    o.lon_rad = wrap_pi(deg_to_rad(req("lon_deg")));
    o.depth_m = req("depth_m");
    o.roll_rad = deg_to_rad(req("roll_deg"));
    o.pitch_rad = deg_to_rad(req("pitch_deg"));
    o.heading_rad = wrap_pi(deg_to_rad(req("heading_deg")));
    for (const char* c : {"north_std_m", "east_std_m", "depth_std_m", "roll_std_deg", "pitch_std_deg", "heading_std_deg"}) {
      if (req(c) < 0) fail(line_no, std::string("column '") + c + "' must be >= 0");
    }
    o.north_std_m = req("north_std_m");
    o.east_std_m = req("east_std_m");
    o.depth_std_m = req("depth_std_m");
    o.roll_std_rad = deg_to_rad(req("roll_std_deg"));
    o.pitch_std_rad = deg_to_rad(req("pitch_std_deg"));
    o.heading_std_rad = deg_to_rad(req("heading_std_deg"));
    const double nn = value("cov_nn_m2").value_or(o.north_std_m * o.north_std_m);
    const double ee = value("cov_ee_m2").value_or(o.east_std_m * o.east_std_m);
    const double ne = value("cov_ne_m2").value_or(0.0);
    o.cov_NE_m2 << nn, ne, ne, ee;
    o.v_N_mps = Eigen::Vector3d(value("vn_mps").value_or(0), value("ve_mps").value_or(0), value("vd_mps").value_or(0));
    out.push_back(o);
    prev_line = line_no;
  }
  if (col.empty()) throw ExternalNavError(name + ":" + std::to_string(std::max(line_no, 1)) + ": no header line");
  return out;
}

std::vector<NavOutput> read_external_nav_csv(const std::filesystem::path& file) {
  const std::optional<std::string> text = read_text_file(file);
  if (!text) throw ExternalNavError(file.string() + ": cannot open the navigation CSV");
  return parse_external_nav_csv(*text, file.string());
}

}  // namespace terrlab::ins
