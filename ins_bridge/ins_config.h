#pragma once

/// The scenario section `ins:` (DESIGN.md §7) as plain structs with their defaults, read and validated
/// in one place (common/config: every error names the key and its file:line), for example
///
///   ins:
///     model: strapdown            # bias | strapdown | external | translation
///     aiding: [pmf]               # estimators whose PositionFix is fused; [] = open loop
///     imu: {grade: tactical, gyro_bias_deg_per_h: 0.5}   # explicit values override the grade's
///     dvl: {noise_std_mps: 0.02}
///
/// Every key with its type, default, unit, range and meaning: `terrlab scenario keys ins` (declared once in
/// ins_keys.cc; read_ins_config reads only those). The subsections belong to the models: imu, initial, dvl,
/// depth, heading and gnss to strapdown; bias to bias; translation to translation (TerrLab's simulator 2: the
/// truth moved by a constant offset, aiding must be []); external to external: a navigation log
/// (external.csv, format in external_nav.h, relative to the scenario) or a real INS (external.participant:
/// that lockstep participant, not started by terrlab, publishes NavSolution and ins_bridge is not started).

#include <filesystem>
#include <string>
#include <vector>

#include "common/config/config.h"
#include "ins_bridge/aided_ins.h"
#include "ins_bridge/bias_model.h"
#include "ins_bridge/translation_model.h"

namespace terrlab::ins {

enum class InsModelKind { kBias, kStrapdown, kExternal, kTranslation };

struct InsConfig {
  InsModelKind model = InsModelKind::kStrapdown;
  std::vector<std::string> aiding;
  double rate_hz = 10;
  std::string imu_grade = "tactical";
  AidedInsOptions strapdown;           ///< imu filled from the grade and the explicit keys
  BiasModelOptions bias;
  TranslationOptions translation;
  std::filesystem::path external_csv;  ///< model: external replayed from a log (this, or external_participant)
  std::string external_participant;    ///< model: external published by this participant (docs/DDS_CONTRACT.md, "Connecting real equipment")
};

/// Reads `ins` (absent keys keep their defaults, recorded for the resolved scenario), checks ranges,
/// and calls finish() on it and its subsections. Throws config::Error.
InsConfig read_ins_config(config::Section ins);

}  // namespace terrlab::ins
