#include "common/terrain/gdal_session.h"

#include <mutex>

#include <cpl_error.h>
#include <gdal.h>

namespace terrlab::terrain {

GdalSession::GdalSession() {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
}

GdalSession::~GdalSession() { CPLPopErrorHandler(); }

std::string gdal_last_error() {
  const char* msg = CPLGetLastErrorMsg();
  return msg != nullptr ? std::string(msg) : std::string();
}

}  // namespace terrlab::terrain
