#include "terrain_nav/pmf_likelihood.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace terrlab::nav {
namespace {

constexpr float kInvalidVar = 1e20F;  ///< lattice variance of a node without a map answer
constexpr float kValidVarMax = 1e6F;  ///< interpolated variances above this touched such a node
constexpr double kExactCostNs = 10.0; ///< Map::query_offsets, per query
constexpr double kLatticeCostNs = 0.7;

#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
#define TERRLAB_NAV_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define TERRLAB_NAV_CLONES
#endif

struct BeamWeights {
  float a0, a1, b0, b1;  ///< bilinear weights of (r, c), (r, c+1), (r+1, c), (r+1, c+1)
  float z, var_b, wbar;
};

/// One lattice row pair against one beam: each node's bilinear depth and variance from the four
/// lattice points around its footprint (`stride` lattice columns apart), added to its sums. kUnit
/// fixes the stride at 1 at compile time, so the loop streams and vectorises. Always inlined into
/// the two entry points below, whose parameters say what may alias (the unit one cloned per ISA).
template <bool kUnit>
[[gnu::always_inline]] inline void accumulate_row(const float* dA, const float* dB, const float* vA, const float* vB,
                                                  int n, int stride, BeamWeights bw, float vbar, float* s0, float* s1,
                                                  float* s2, float* cnt, float* ld) {
  for (int j = 0; j < n; ++j) {
    const int k = kUnit ? j : j * stride;
    const float h = bw.a0 * dA[k] + bw.a1 * dA[k + 1] + bw.b0 * dB[k] + bw.b1 * dB[k + 1];
    const float vm = bw.a0 * vA[k] + bw.a1 * vA[k + 1] + bw.b0 * vB[k] + bw.b1 * vB[k + 1];
    const float ok = vm < kValidVarMax ? 1.0F : 0.0F;
    const float w = ok / (bw.var_b + vm);
    const float e = bw.z - h;
    const float we = w * e;
    s0[j] += w;
    s1[j] += we;
    s2[j] += we * e;
    cnt[j] += ok;
    const float x = ok * (vm - vbar) * bw.wbar;  // log(var) = log(var_b + vbar) + log(1 + x), 2nd order
    ld[j] += ok * (x - 0.5F * x * x - 1.0F);
  }
}

/// Unit stride (the streaming inner loop).
TERRLAB_NAV_CLONES
void accumulate_row_unit(const float* __restrict dA, const float* __restrict dB, const float* __restrict vA,
                         const float* __restrict vB, int n, BeamWeights bw, float vbar, float* __restrict s0,
                         float* __restrict s1, float* __restrict s2, float* __restrict cnt, float* __restrict ld) {
  accumulate_row<true>(dA, dB, vA, vB, n, 1, bw, vbar, s0, s1, s2, cnt, ld);
}

/// With a stride (cells coarser than the lattice).
void accumulate_row_strided(const float* dA, const float* dB, const float* vA, const float* vB, int n, int stride,
                            BeamWeights bw, float vbar, float* s0, float* s1, float* s2, float* cnt, float* ld) {
  accumulate_row<false>(dA, dB, vA, vB, n, stride, bw, vbar, s0, s1, s2, cnt, ld);
}

/// Fractions within 1e-6 of 0 or 1 become exactly 0 (moving to the next node for 1).
void snap_to_corner(double& f, int& base) {
  constexpr double kSnap = 1e-6;
  if (f < kSnap) {
    f = 0.0;
  } else if (f > 1.0 - kSnap) {
    f = 0.0;
    ++base;
  }
}

std::pair<double, double> min_max(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return {*lo, *hi};
}

int divisions(double cell_m, double max_spacing_m) {
  return std::max(1, static_cast<int>(std::ceil(cell_m / max_spacing_m - 1e-9)));
}

}  // namespace

void BeamSoA::fold_common() {
  for (double& v : var_m2) v += common_var_m2;
  common_var_m2 = 0.0;
}

double CellStats::absolute_chi2(std::size_t k, double b) const {
  const double s0k = s0[k], s1k = s1[k], s2k = s2[k];
  double chi2 = s2k - 2.0 * b * s1k + b * b * s0k;
  if (common_var_m2 > 0 && s0k > 0) {
    const double r = s1k - b * s0k;
    chi2 -= r * r / (s0k + 1.0 / common_var_m2);
  }
  return chi2;
}

double CellStats::common_logdet(std::size_t k) const {
  return common_var_m2 > 0 ? std::log1p(common_var_m2 * static_cast<double>(s0[k])) : 0.0;
}

BeamSoA make_beams(const Meas& meas, double extra_std_m) {
  BeamSoA b;
  b.common_var_m2 = meas.common_var_m2;
  const std::size_t n = meas.beams.size();
  b.north_m.resize(n);
  b.east_m.resize(n);
  b.z_m.resize(n);
  b.var_m2.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    b.north_m[i] = meas.beams[i].d_N_m.x();
    b.east_m[i] = meas.beams[i].d_N_m.y();
    b.z_m[i] = meas.bottom_depth_m(i);
    b.var_m2[i] = std::max(1e-6, meas.beams[i].var_depth_m2 + extra_std_m * extra_std_m);
  }
  return b;
}

void add_cell_extent_variance(const terrain::Map& map, const terrain::NorthEast& centre,
                              const terrain::OffsetGrid& cells, BeamSoA& beams) {
  const int k = 7;
  const terrain::OffsetGrid sub{cells.north0_m, cells.east0_m, cells.dnorth_m * (cells.n_north - 1) / (k - 1),
                                cells.deast_m * (cells.n_east - 1) / (k - 1), k, k};
  terrain::MapSamples s;
  for (std::size_t b = 0; b < beams.size(); ++b) {
    map.query_offsets({centre.north_m + beams.north_m[b], centre.east_m + beams.east_m[b]}, sub,
                      terrain::MapFields::kGradient, s);
    double gn = 0, ge = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.status[i] != terrain::MapStatus::kOk) continue;
      gn += s.ddepth_dnorth[i] * s.ddepth_dnorth[i];
      ge += s.ddepth_deast[i] * s.ddepth_deast[i];
      ++n;
    }
    if (n == 0) continue;
    beams.var_m2[b] += (gn / n * cells.dnorth_m * cells.dnorth_m + ge / n * cells.deast_m * cells.deast_m) / 12.0;
  }
}

bool CellStats::any_valid() const {
  return std::any_of(n.begin(), n.end(), [](float c) { return c > 0.0F; });
}

MapLookup GridLikelihood::resolve(MapLookup lookup, std::size_t beams, std::size_t cells, std::size_t lattice_cells) {
  if (lookup != MapLookup::kAuto) return lookup;
  const double exact = kExactCostNs * static_cast<double>(beams * cells);
  const double lattice = kExactCostNs * static_cast<double>(lattice_cells) +
                         kLatticeCostNs * static_cast<double>(beams * cells);
  return lattice < exact ? MapLookup::kLattice : MapLookup::kExact;
}

std::size_t GridLikelihood::lattice_size(const terrain::OffsetGrid& cells, const BeamSoA& beams,
                                         double max_spacing_m) const {
  const int mn = divisions(cells.dnorth_m, max_spacing_m), me = divisions(cells.deast_m, max_spacing_m);
  const auto [n_lo, n_hi] = min_max(beams.north_m);
  const auto [e_lo, e_hi] = min_max(beams.east_m);
  const double rows = (cells.n_north - 1) * mn + std::ceil((n_hi - n_lo) / (cells.dnorth_m / mn)) + 2;
  const double cols = (cells.n_east - 1) * me + std::ceil((e_hi - e_lo) / (cells.deast_m / me)) + 2;
  return static_cast<std::size_t>(rows * cols);
}

void GridLikelihood::build_lattice(const terrain::Map& map, const terrain::NorthEast& centre,
                                   const terrain::OffsetGrid& cells, const BeamSoA& beams, double max_spacing_m) {
  m_north_ = divisions(cells.dnorth_m, max_spacing_m);
  m_east_ = divisions(cells.deast_m, max_spacing_m);
  lat_dn_ = cells.dnorth_m / m_north_;
  lat_de_ = cells.deast_m / m_east_;
  const auto [n_lo, n_hi] = min_max(beams.north_m);
  const auto [e_lo, e_hi] = min_max(beams.east_m);
  lat_north0_ = cells.north0_m + n_lo;
  lat_east0_ = cells.east0_m + e_lo;
  lat_rows_ = (cells.n_north - 1) * m_north_ + static_cast<int>(std::ceil((n_hi - n_lo) / lat_dn_)) + 2;
  lat_cols_ = (cells.n_east - 1) * m_east_ + static_cast<int>(std::ceil((e_hi - e_lo) / lat_de_)) + 2;
  const terrain::OffsetGrid lattice{lat_north0_, lat_east0_, lat_dn_, lat_de_, lat_rows_, lat_cols_};
  map.query_offsets(centre, lattice, terrain::MapFields::kDepth | terrain::MapFields::kStd, samples_);
  const std::size_t n = lattice.size();
  lat_depth_.resize(n);
  lat_var_.resize(n);
  // Holes (kNoData) and points off the map's outer edge (kOutside) carry the same invalid marker.
  lattice_has_gaps_ = std::any_of(samples_.status.begin(), samples_.status.end(),
                                  [](terrain::MapStatus st) { return st != terrain::MapStatus::kOk; });
  for (std::size_t i = 0; i < n; ++i) {
    if (samples_.status[i] == terrain::MapStatus::kOk) {
      lat_depth_[i] = static_cast<float>(samples_.depth_m[i]);
      const double s = samples_.std_m[i];
      lat_var_[i] = static_cast<float>(s * s);
    } else {
      lat_depth_[i] = 0.0F;
      lat_var_[i] = kInvalidVar;
    }
  }
}

void GridLikelihood::stats(const terrain::Map& map, const terrain::NorthEast& centre,
                           const terrain::OffsetGrid& cells, const BeamSoA& beams, MapLookup lookup,
                           double max_spacing_m, CellStats& out) {
  const std::size_t nc = cells.size(), nb = beams.size();
  out.n_north = cells.n_north;
  out.n_east = cells.n_east;
  out.beams = nb;
  out.common_var_m2 = beams.common_var_m2;
  for (auto* v : {&out.s0, &out.s1, &out.s2, &out.n, &out.logdet}) v->assign(nc, 0.0F);
  if (nb == 0) return;
  lookup = resolve(lookup, nb, nc, lattice_size(cells, beams, max_spacing_m));
  double vbar = 0.0;
  if (lookup == MapLookup::kLattice) {
    build_lattice(map, centre, cells, beams, max_spacing_m);
    std::size_t nv = 0;
    for (float v : lat_var_) {
      if (v < kValidVarMax) {
        vbar += v;
        ++nv;
      }
    }
    vbar = nv > 0 ? vbar / static_cast<double>(nv) : 0.0;
    std::vector<BeamWeights> bw(nb);
    std::vector<int> base_r(nb), base_c(nb);
    const double n_lo = lat_north0_ - cells.north0_m, e_lo = lat_east0_ - cells.east0_m;
    for (std::size_t b = 0; b < nb; ++b) {
      // max(0, .): (a + b) - a may round below b for the beam that set the lattice origin.
      const double u = std::max(0.0, (beams.north_m[b] - n_lo) / lat_dn_), v = std::max(0.0, (beams.east_m[b] - e_lo) / lat_de_);
      base_r[b] = static_cast<int>(std::floor(u));
      base_c[b] = static_cast<int>(std::floor(v));
      double fn = u - base_r[b], fe = v - base_c[b];
      if (lattice_has_gaps_) {
        // A hole or off-map corner must never leak into a valid-looking variance through a weight
        // of 1e-15 (1e20 x 1e-15 < kValidVarMax, and the second-order log below then explodes):
        // snap weights under 1e-6 of a lattice cell (micrometres) to a corner.
        snap_to_corner(fn, base_r[b]);
        snap_to_corner(fe, base_c[b]);
      }
      bw[b] = {static_cast<float>((1 - fn) * (1 - fe)), static_cast<float>((1 - fn) * fe),
               static_cast<float>(fn * (1 - fe)), static_cast<float>(fn * fe), static_cast<float>(beams.z_m[b]),
               static_cast<float>(beams.var_m2[b]), static_cast<float>(1.0 / (beams.var_m2[b] + vbar))};
    }
    const float fvbar = static_cast<float>(vbar);
    const std::size_t lc = static_cast<std::size_t>(lat_cols_);
    for (int i = 0; i < cells.n_north; ++i) {
      const std::size_t o = static_cast<std::size_t>(i) * static_cast<std::size_t>(cells.n_east);
      float* s0 = out.s0.data() + o;
      float* s1 = out.s1.data() + o;
      float* s2 = out.s2.data() + o;
      float* cn = out.n.data() + o;
      float* ld = out.logdet.data() + o;
      for (std::size_t b = 0; b < nb; ++b) {
        const std::size_t r = static_cast<std::size_t>(base_r[b] + i * m_north_);
        const std::size_t off = r * lc + static_cast<std::size_t>(base_c[b]);
        const float* dA = lat_depth_.data() + off;
        const float* vA = lat_var_.data() + off;
        if (m_east_ == 1) {
          accumulate_row_unit(dA, dA + lc, vA, vA + lc, cells.n_east, bw[b], fvbar, s0, s1, s2, cn, ld);
        } else {
          accumulate_row_strided(dA, dA + lc, vA, vA + lc, cells.n_east, m_east_, bw[b], fvbar, s0, s1, s2, cn, ld);
        }
      }
    }
  } else {
    bool have_vbar = false;
    for (std::size_t b = 0; b < nb; ++b) {
      const terrain::NorthEast c{centre.north_m + beams.north_m[b], centre.east_m + beams.east_m[b]};
      map.query_offsets(c, cells, terrain::MapFields::kDepth | terrain::MapFields::kStd, samples_);
      if (!have_vbar) {
        std::size_t nv = 0;
        for (std::size_t k = 0; k < nc; ++k) {
          if (samples_.status[k] == terrain::MapStatus::kOk) {
            vbar += samples_.std_m[k] * samples_.std_m[k];
            ++nv;
          }
        }
        if (nv > 0) {
          vbar /= static_cast<double>(nv);
          have_vbar = true;
        }
      }
      const double vb = beams.var_m2[b], z = beams.z_m[b];
      const double pen = 1.0 + std::log(vb + vbar);
      for (std::size_t k = 0; k < nc; ++k) {
        if (samples_.status[k] != terrain::MapStatus::kOk) continue;
        const double var = vb + samples_.std_m[k] * samples_.std_m[k];
        const double w = 1.0 / var, e = z - samples_.depth_m[k];
        out.s0[k] += static_cast<float>(w);
        out.s1[k] += static_cast<float>(w * e);
        out.s2[k] += static_cast<float>(w * e * e);
        out.n[k] += 1.0F;
        out.logdet[k] += static_cast<float>(std::log(var) - pen);
      }
    }
  }
  // logdet = sum_valid log(var) + sum_missing (1 + log(var_b + vbar)) (see CellStats).
  // Exact: ld = sum_valid (log var - pen_b), pen_b = 1 + log(var_b + vbar): add sum_all pen_b.
  // Lattice: ld = sum_valid (x - x^2/2 - 1), x = (vm - vbar) wbar_b, log var to second order about
  // vbar (error |x|^3 / 3): add sum_all log(var_b + vbar) + nb.
  double logs = 0.0;
  for (std::size_t b = 0; b < nb; ++b) logs += std::log(beams.var_m2[b] + vbar);
  const float add = static_cast<float>(logs + static_cast<double>(nb));
  for (std::size_t k = 0; k < nc; ++k) out.logdet[k] += add;
}

void GridLikelihood::residuals(const terrain::Map& map, const terrain::NorthEast& centre,
                               const terrain::OffsetGrid& cells, const BeamSoA& beams, MapLookup lookup,
                               double max_spacing_m, CellResiduals& out) {
  const std::size_t nc = cells.size(), nb = beams.size();
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  out.beams = nb;
  out.cells = nc;
  out.e.assign(nb * nc, kNaN);
  out.var.assign(nb * nc, kNaN);
  if (nb == 0) return;
  lookup = resolve(lookup, nb, nc, lattice_size(cells, beams, max_spacing_m));
  if (lookup == MapLookup::kLattice) {
    build_lattice(map, centre, cells, beams, max_spacing_m);
    const double n_lo = lat_north0_ - cells.north0_m, e_lo = lat_east0_ - cells.east0_m;
    const std::size_t lc = static_cast<std::size_t>(lat_cols_);
    for (std::size_t b = 0; b < nb; ++b) {
      // max(0, .): (a + b) - a may round below b for the beam that set the lattice origin.
      const double u = std::max(0.0, (beams.north_m[b] - n_lo) / lat_dn_), v = std::max(0.0, (beams.east_m[b] - e_lo) / lat_de_);
      int br = static_cast<int>(std::floor(u)), bc = static_cast<int>(std::floor(v));
      double dn = u - br, de = v - bc;
      if (lattice_has_gaps_) {  // as in stats(): no leak through a hair of weight
        snap_to_corner(dn, br);
        snap_to_corner(de, bc);
      }
      const float fn = static_cast<float>(dn), fe = static_cast<float>(de);
      const float a0 = (1 - fn) * (1 - fe), a1 = (1 - fn) * fe, b0 = fn * (1 - fe), b1 = fn * fe;
      for (int i = 0; i < cells.n_north; ++i) {
        for (int j = 0; j < cells.n_east; ++j) {
          const std::size_t o = static_cast<std::size_t>(br + i * m_north_) * lc +
                                static_cast<std::size_t>(bc + j * m_east_);
          const float vm = a0 * lat_var_[o] + a1 * lat_var_[o + 1] + b0 * lat_var_[o + lc] + b1 * lat_var_[o + lc + 1];
          if (!(vm < kValidVarMax)) continue;
          const float h = a0 * lat_depth_[o] + a1 * lat_depth_[o + 1] + b0 * lat_depth_[o + lc] +
                          b1 * lat_depth_[o + lc + 1];
          const std::size_t k = (static_cast<std::size_t>(i) * static_cast<std::size_t>(cells.n_east) +
                                 static_cast<std::size_t>(j)) * nb + b;
          out.e[k] = static_cast<float>(beams.z_m[b] - h);
          out.var[k] = static_cast<float>(beams.var_m2[b] + vm);
        }
      }
    }
  } else {
    for (std::size_t b = 0; b < nb; ++b) {
      const terrain::NorthEast c{centre.north_m + beams.north_m[b], centre.east_m + beams.east_m[b]};
      map.query_offsets(c, cells, terrain::MapFields::kDepth | terrain::MapFields::kStd, samples_);
      for (std::size_t k = 0; k < nc; ++k) {
        if (samples_.status[k] != terrain::MapStatus::kOk) continue;
        out.e[k * nb + b] = static_cast<float>(beams.z_m[b] - samples_.depth_m[k]);
        out.var[k * nb + b] = static_cast<float>(beams.var_m2[b] + samples_.std_m[k] * samples_.std_m[k]);
      }
    }
  }
}

void gaussian_loglik(const CellStats& st, ProfileMode mode, double bias_m, std::vector<double>& out,
                     std::vector<double>* chi2_out) {
  const std::size_t nc = st.size();
  out.resize(nc);
  if (chi2_out) chi2_out->resize(nc);
  for (std::size_t k = 0; k < nc; ++k) {
    const double s0 = st.s0[k], s1 = st.s1[k], s2 = st.s2[k];
    double chi2 = 0.0, logdet = st.logdet[k];
    if (mode == ProfileMode::kAbsolute) {
      chi2 = st.absolute_chi2(k, bias_m);
      logdet += st.common_logdet(k);
    } else {
      chi2 = s0 > 0 ? s2 - s1 * s1 / s0 : 0.0;
    }
    out[k] = -0.5 * (std::max(chi2, 0.0) + logdet);
    if (chi2_out) (*chi2_out)[k] = std::max(chi2, 0.0);
  }
}

void residual_loglik(const CellResiduals& r, ProfileMode mode, MeasurementPdf pdf, double nu, double bias_m,
                     std::vector<double>& out, std::vector<double>* level_m, std::vector<double>* chi2_per_beam) {
  const std::size_t nc = r.cells, nb = r.beams;
  out.assign(nc, 0.0);
  if (level_m) level_m->assign(nc, 0.0);
  if (chi2_per_beam) chi2_per_beam->assign(nc, 0.0);
  // Expected contribution of a beam without a map answer: its mean (chi2 + log var) over cells.
  std::vector<double> pen(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    double s = 0;
    std::size_t n = 0;
    for (std::size_t k = 0; k < nc; ++k) {
      const float v = r.var[k * nb + b];
      if (v == v) {
        s += std::log(static_cast<double>(v));
        ++n;
      }
    }
    pen[b] = 1.0 + (n ? s / static_cast<double>(n) : 0.0);
  }
  std::vector<double> e(nb), v(nb);
  for (std::size_t k = 0; k < nc; ++k) {
    std::size_t n = 0;
    double missing = 0.0;
    for (std::size_t b = 0; b < nb; ++b) {
      const float ev = r.e[k * nb + b];
      if (ev == ev) {
        e[n] = ev;
        v[n] = r.var[k * nb + b];
        ++n;
      } else {
        missing += pen[b];
      }
    }
    double level = bias_m;
    if (n > 0 && mode == ProfileMode::kRelativeMean) {
      double sw = 0, swe = 0;
      for (std::size_t i = 0; i < n; ++i) {
        sw += 1.0 / v[i];
        swe += e[i] / v[i];
      }
      level = swe / sw;
    } else if (n > 0 && mode == ProfileMode::kRelativeMedian) {
      std::vector<double> tmp(e.begin(), e.begin() + static_cast<std::ptrdiff_t>(n));
      const auto mid = tmp.begin() + static_cast<std::ptrdiff_t>(n / 2);
      std::nth_element(tmp.begin(), mid, tmp.end());
      level = *mid;
      if (n % 2 == 0) level = 0.5 * (level + *std::max_element(tmp.begin(), mid));
    }
    double sum = missing, chi2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double res = e[i] - level;
      chi2 += res * res / v[i];
      if (pdf == MeasurementPdf::kGaussian) {
        sum += res * res / v[i] + std::log(v[i]);
      } else {
        sum += (nu + 1.0) * std::log1p(res * res / (nu * v[i])) + std::log(v[i]);
      }
    }
    out[k] = -0.5 * sum;
    if (chi2_per_beam) (*chi2_per_beam)[k] = n ? chi2 / static_cast<double>(n) : 0.0;
    if (level_m) {
      if (mode == ProfileMode::kAbsolute && n > 0) {
        double sw = 0, swe = 0;
        for (std::size_t i = 0; i < n; ++i) {
          sw += 1.0 / v[i];
          swe += e[i] / v[i];
        }
        level = swe / sw;
      }
      (*level_m)[k] = level;
    }
  }
}

}  // namespace terrlab::nav

namespace terrlab::nav {

void grid_measurement(GridLikelihood& lik, const terrain::Map& map, const terrain::NorthEast& centre,
                      const terrain::OffsetGrid& cells, const BeamSoA& beams_in, const EstimatorConfig& cfg,
                      GridMeasurement& out) {
  const std::size_t nc = cells.size();
  BeamSoA beams = beams_in;
  add_cell_extent_variance(map, centre, cells, beams);
  const bool gaussian_stats = cfg.pdf == MeasurementPdf::kGaussian && cfg.profile != ProfileMode::kRelativeMedian;
  if (!gaussian_stats) beams.fold_common();
  out.level_m.assign(nc, 0.0);
  out.var_level_m2.assign(nc, 0.0);
  out.chi2_per_beam.assign(nc, 0.0);
  if (gaussian_stats) {
    CellStats st;
    lik.stats(map, centre, cells, beams, cfg.map_lookup, cfg.lattice_max_spacing_m, st);
    out.any_valid = st.any_valid();
    std::vector<double> chi2;
    gaussian_loglik(st, cfg.profile, 0.0, out.loglik, &chi2);
    for (std::size_t k = 0; k < nc; ++k) {
      if (st.s0[k] > 0) {
        out.level_m[k] = st.s1[k] / st.s0[k];
        out.var_level_m2[k] = 1.0 / st.s0[k];
        out.chi2_per_beam[k] = chi2[k] / st.n[k];
      }
    }
    return;
  }
  CellResiduals r;
  lik.residuals(map, centre, cells, beams, cfg.map_lookup, cfg.lattice_max_spacing_m, r);
  out.any_valid = std::any_of(r.e.begin(), r.e.end(), [](float v) { return v == v; });
  residual_loglik(r, cfg.profile, cfg.pdf, cfg.student_nu, 0.0, out.loglik, &out.level_m, &out.chi2_per_beam);
  for (std::size_t k = 0; k < nc; ++k) {
    double sw = 0;
    for (std::size_t b = 0; b < r.beams; ++b) {
      const float v = r.var[k * r.beams + b];
      if (v == v) sw += 1.0 / v;
    }
    out.var_level_m2[k] = sw > 0 ? 1.0 / sw : 0.0;
  }
}

}  // namespace terrlab::nav
