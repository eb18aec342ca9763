#pragma once

#include <string>

namespace terrlab::terrain {

/// Scope guard for GDAL calls: registers the drivers once (thread-safe) and, while alive, keeps
/// GDAL's messages off stderr on this thread so they end up in our exceptions instead.
class GdalSession {
 public:
  GdalSession();
  ~GdalSession();
  GdalSession(const GdalSession&) = delete;
  GdalSession& operator=(const GdalSession&) = delete;
};

/// GDAL's last error message on this thread, or "" if none.
std::string gdal_last_error();

}  // namespace terrlab::terrain
