#include "ins_bridge/make_nav_model.h"

#include "ins_bridge/aided_ins.h"
#include "ins_bridge/bias_model.h"
#include "ins_bridge/translation_model.h"

namespace terrlab::ins {

std::unique_ptr<NavModel> make_nav_model(const InsConfig& config, std::uint64_t seed) {
  switch (config.model) {
    case InsModelKind::kBias:
      return std::make_unique<BiasModel>(config.bias, seed);
    case InsModelKind::kStrapdown:
      return std::make_unique<AidedIns>(config.strapdown, seed);
    case InsModelKind::kTranslation:
      return std::make_unique<TranslationModel>(config.translation);
    case InsModelKind::kExternal:
      return nullptr;
  }
  return nullptr;
}

}  // namespace terrlab::ins
