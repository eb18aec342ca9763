#pragma once
/// The YAML names of the estimator's enums, shared by the reader (estimator_config.cc) and the key table
/// (estimator_keys.cc), so the accepted choices and the parsed values come from one list.
#include <cstddef>
#include <string>
#include <vector>

#include "terrain_nav/estimator_config.h"

namespace terrlab::nav::names {

template <class E>
struct Names {
  E value;
  const char* name;
};

inline constexpr Names<Algorithm> kAlgorithms[] = {{Algorithm::kPmf2d, "pmf2d"}, {Algorithm::kPmf2dAdaptive, "pmf2d_adaptive"},
                                                   {Algorithm::kPmf3d, "pmf3d"}, {Algorithm::kTercom, "tercom"},
                                                   {Algorithm::kPf2d, "pf2d"},   {Algorithm::kPf3d, "pf3d"}};
inline constexpr Names<ProfileMode> kProfiles[] = {{ProfileMode::kAbsolute, "absolute"},
                                                   {ProfileMode::kRelativeMean, "relative_mean"},
                                                   {ProfileMode::kRelativeMedian, "relative_median"}};
inline constexpr Names<MeasurementModel> kMeasurementModels[] = {{MeasurementModel::kSensor, "sensor"}, {MeasurementModel::kAxis, "axis"}};
inline constexpr Names<MeasurementPdf> kPdfs[] = {{MeasurementPdf::kGaussian, "gaussian"}, {MeasurementPdf::kStudentT, "student_t"}};
inline constexpr Names<PointEstimate> kEstimates[] = {{PointEstimate::kMmse, "mmse"}, {PointEstimate::kMl, "ml"}};
inline constexpr Names<DriftConvolution> kConvolutions[] = {
    {DriftConvolution::kAuto, "auto"}, {DriftConvolution::kSeparable, "separable"}, {DriftConvolution::kFft, "fft"}};
inline constexpr Names<MapLookup> kLookups[] = {{MapLookup::kAuto, "auto"}, {MapLookup::kExact, "exact"}, {MapLookup::kLattice, "lattice"}};
inline constexpr Names<TercomMetric> kMetrics[] = {{TercomMetric::kMad, "mad"}, {TercomMetric::kMsd, "msd"}};
inline constexpr Names<AidingFix> kAidingFixes[] = {
    {AidingFix::kInformation, "information"}, {AidingFix::kFeedback, "feedback"}, {AidingFix::kPosterior, "posterior"}};
inline constexpr Names<TercomCovariance> kTercomCovs[] = {{TercomCovariance::kPdf, "pdf"}, {TercomCovariance::kMlTheory, "ml_theory"}};

/// The names, in order (the key table's choices).
template <class E, std::size_t N>
std::vector<std::string> choices(const Names<E> (&names)[N]) {
  std::vector<std::string> out;
  for (const auto& n : names) out.emplace_back(n.name);
  return out;
}

template <class E, std::size_t N>
const char* name_of(E v, const Names<E> (&names)[N]) {
  for (const auto& n : names) {
    if (n.value == v) return n.name;
  }
  return "?";
}

}  // namespace terrlab::nav::names
