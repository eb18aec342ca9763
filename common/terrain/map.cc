#include "common/terrain/map.h"

namespace terrlab::terrain {

const char* to_string(MapStatus status) {
  switch (status) {
    case MapStatus::kOk:
      return "ok";
    case MapStatus::kOutside:
      return "outside";
    case MapStatus::kNoData:
      return "nodata";
  }
  return "unknown";
}

void MapSamples::resize(std::size_t n, MapFields fields) {
  auto size_field = [n](std::vector<double>& v, bool wanted) {
    if (wanted) {
      v.resize(n);
    } else {
      v.clear();
    }
  };
  status.resize(n);
  size_field(depth_m, has(fields, MapFields::kDepth));
  size_field(std_m, has(fields, MapFields::kStd));
  size_field(ddepth_dnorth, has(fields, MapFields::kGradient));
  size_field(ddepth_deast, has(fields, MapFields::kGradient));
}

MapSample MapSamples::sample(std::size_t i) const {
  MapSample s;
  s.status = status[i];
  if (!depth_m.empty()) s.depth_m = depth_m[i];
  if (!std_m.empty()) s.std_m = std_m[i];
  if (!ddepth_dnorth.empty()) s.ddepth_dnorth = ddepth_dnorth[i];
  if (!ddepth_deast.empty()) s.ddepth_deast = ddepth_deast[i];
  return s;
}

}  // namespace terrlab::terrain
