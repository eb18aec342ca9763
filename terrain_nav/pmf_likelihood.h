#pragma once
/// The grid filters' measurement likelihood: every beam of a Meas against every hypothesis of a
/// lattice of navigation errors (PMF, TERCOM), with the DTM std of eq. (6) per lookup.
///
/// Two ways to ask the Map (MapLookup):
/// - exact: one Map::query_offsets a beam (the lattice shifted by the beam's footprint); the Map's
///   own answers, ~10 ns a cell-beam.
/// - lattice: one query_offsets over a shared lattice at the cell spacing divided by an integer
///   (so its spacing is <= lattice_max_spacing_m) covering every beam's footprint over the window;
///   each beam then reads that lattice with constant bilinear weights (the beam's sub-lattice
///   offset is the same for every cell), so the inner loop streams through contiguous floats with
///   no call per lookup (< 1 ns a cell-beam). A second bilinear interpolation on top of the Map's:
///   exact where the beam offsets fall on the lattice, otherwise the difference is of the order of
///   the DTM curvature times the lattice spacing squared (tests bound it against exact). log(var)
///   is taken to second order about the beam's mean variance (no log per cell-beam; error |x|^3/3,
///   x the relative deviation of the variance, 0.012 at x = 0.33).
///
/// Gaussian beams reduce to per-cell sufficient statistics (CellStats), from which the absolute,
/// relative-mean (paper §V.D) and depth-bias (3D) likelihoods all follow; the median profile and
/// the heavy-tailed PDF need the per-beam residuals (residuals()).
#include <cstddef>
#include <vector>

#include "common/terrain/map.h"
#include "terrain_nav/estimator_config.h"
#include "terrain_nav/meas.h"

namespace terrlab::nav {

/// Beams of a Meas as structure of arrays: footprint offset (N/E from the vehicle), measured
/// bottom depth, and the variance of eq. (5) without the DTM term (plus extra_std_m^2).
struct BeamSoA {
  std::vector<double> north_m, east_m, z_m, var_m2;
  /// A depth error common to every beam (Meas::common_var_m2), integrated out by the Gaussian stats.
  double common_var_m2 = 0.0;
  std::size_t size() const { return z_m.size(); }
  /// Treats the common error as each beam's own (paths that cannot integrate it: residual PDFs, batches
  /// of pings, a depth bias state).
  void fold_common();
};
BeamSoA make_beams(const Meas& meas, double extra_std_m);

/// Adds to each beam the depth variance of a position uniform within one cell, (g_n^2 dn^2 +
/// g_e^2 de^2) / 12 with the DTM gradient's mean square over a 7 x 7 subsample of the cells: a
/// coarse grid then does not read a rough DTM as if each cell centre were exact.
void add_cell_extent_variance(const terrain::Map& map, const terrain::NorthEast& centre,
                              const terrain::OffsetGrid& cells, BeamSoA& beams);

/// Per cell c: s0 = sum w, s1 = sum w e, s2 = sum w e^2 over the beams with a map answer
/// (w = 1 / (var_b + std_map^2), e = z_b - h), n = their count, logdet = sum of log(var) over them
/// plus, for each beam without an answer, its expected contribution (1 + log var_b): so cells with
/// beams off the map compete fairly. miss_total = sum over all beams of (1 + log var) is not in
/// logdet; every cell shares it.
struct CellStats {
  int n_north = 0, n_east = 0;
  std::size_t beams = 0;
  double common_var_m2 = 0.0;  ///< BeamSoA::common_var_m2 of the beams
  /// The chi2 of cell k in absolute mode with a depth offset bias_m, the common level integrated out.
  double absolute_chi2(std::size_t k, double bias_m) const;
  /// log(1 + common s0): the common level's share of the log-determinant of cell k.
  double common_logdet(std::size_t k) const;
  std::vector<float> s0, s1, s2, n, logdet;
  std::size_t size() const { return s0.size(); }
  /// Whether any cell saw any beam on the map.
  bool any_valid() const;
};

/// Per-beam residuals, cell-major (a cell's beams are contiguous): e[c * beams + b],
/// var[c * beams + b] (var includes the map std); NaN where the map has no answer.
struct CellResiduals {
  std::size_t beams = 0, cells = 0;
  std::vector<float> e, var;
};

class GridLikelihood {
 public:
  GridLikelihood() = default;
  GridLikelihood(const GridLikelihood&) = delete;
  GridLikelihood& operator=(const GridLikelihood&) = delete;

  /// `centre`: the vehicle (navigation solution) in the map's frame; `cells`: the navigation error
  /// hypotheses (offsets from centre). lattice_max_spacing_m is used by the lattice lookup only.
  void stats(const terrain::Map& map, const terrain::NorthEast& centre, const terrain::OffsetGrid& cells,
             const BeamSoA& beams, MapLookup lookup, double lattice_max_spacing_m, CellStats& out);
  void residuals(const terrain::Map& map, const terrain::NorthEast& centre, const terrain::OffsetGrid& cells,
                 const BeamSoA& beams, MapLookup lookup, double lattice_max_spacing_m, CellResiduals& out);

  /// The lookup `lookup` resolves to for this many beams and cells (kAuto: by cost).
  static MapLookup resolve(MapLookup lookup, std::size_t beams, std::size_t cells, std::size_t lattice_cells);

 private:
  struct Lattice;
  void build_lattice(const terrain::Map& map, const terrain::NorthEast& centre, const terrain::OffsetGrid& cells,
                     const BeamSoA& beams, double lattice_max_spacing_m);
  std::size_t lattice_size(const terrain::OffsetGrid& cells, const BeamSoA& beams, double lattice_max_spacing_m) const;

  terrain::MapSamples samples_;
  std::vector<float> lat_depth_, lat_var_;
  bool lattice_has_gaps_ = false;  ///< some lattice point is in a hole of the DTM or off its edge
  int lat_rows_ = 0, lat_cols_ = 0, m_north_ = 1, m_east_ = 1;
  double lat_north0_ = 0, lat_east0_ = 0, lat_dn_ = 1, lat_de_ = 1;
};

/// Log-likelihood per cell from Gaussian stats (up to a constant shared by all cells):
/// absolute: -0.5 (s2 + logdet); relative mean: -0.5 (s2 - s1^2/s0 + logdet);
/// with a depth bias b (3D filters, absolute): -0.5 (s2 - 2 b s1 + b^2 s0 + logdet).
/// A common level of variance c (CellStats::common_var_m2; absolute mode, the relative modes remove it
/// anyway) is integrated out exactly (Woodbury, R = D + c 1 1^T): chi2 -= (s1 - b s0)^2 / (s0 + 1/c),
/// logdet += log(1 + c s0).
/// chi2_out (optional): each cell's chi2 (the same that enters its log-likelihood).
void gaussian_loglik(const CellStats& st, ProfileMode mode, double bias_m, std::vector<double>& out,
                     std::vector<double>* chi2_out = nullptr);

/// Log-likelihood per cell from residuals for any profile mode and PDF (Gaussian or Student-t
/// with nu degrees of freedom, the heavy-tailed option); bias_m is subtracted in absolute mode.
/// Also returns the representative level per cell (mean or median of e; the bias estimate).
void residual_loglik(const CellResiduals& r, ProfileMode mode, MeasurementPdf pdf, double nu, double bias_m,
                     std::vector<double>& out, std::vector<double>* level_m = nullptr,
                     std::vector<double>* chi2_per_beam = nullptr);

}  // namespace terrlab::nav

namespace terrlab::nav {

/// One grid update's measurement term for a 2D grid (Pmf2d, Pmf2dAdaptive, Tercom's PDF): the
/// log-likelihood per cell (Gaussian stats when they suffice, residuals otherwise), the depth
/// level per cell (the bias estimate: weighted mean of measured - DTM), the chi2 per beam per cell
/// and whether any cell saw a beam on the map.
struct GridMeasurement {
  std::vector<double> loglik, level_m, var_level_m2, chi2_per_beam;
  bool any_valid = false;
};
void grid_measurement(GridLikelihood& lik, const terrain::Map& map, const terrain::NorthEast& centre,
                      const terrain::OffsetGrid& cells, const BeamSoA& beams, const EstimatorConfig& cfg,
                      GridMeasurement& out);

}  // namespace terrlab::nav
