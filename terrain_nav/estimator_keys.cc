#include "terrain_nav/estimator_keys.h"

#include "terrain_nav/estimator_names.h"

namespace terrlab::nav {

const config::KeyTable& estimator_keys() {
  using config::Check;
  using config::Key;
  using names::choices;
  const Check positive = Check::positive();
  const Check non_negative = Check::non_negative();
  static const config::KeyTable table("navigation[]", {
      Key::of<std::string>("name").required().doc("unique; the PositionFix estimator name (process nav_<name>)"),
      Key::of<std::string>("algorithm").def("pmf2d").check(Check::choices(choices(names::kAlgorithms)))
          .doc("point-mass filters (2D, adaptive grid, 3D with depth), TERCOM, particle filters (2D, 3D)"),
      Key::of<std::vector<std::string>>("sensors").def("[]").doc("the sensors whose BathyPing it uses ([]: all)"),
      Key::map("prior").doc("the a priori position error"),
      Key::of<double>("prior.std_m", "m").def("100").check(positive).doc("horizontal 1-sigma"),
      Key::of<double>("prior.depth_std_m", "m").def("2").check(positive).doc("depth 1-sigma (3D filters)"),
      Key::of<bool>("prior.from_nav").def("false").doc("take the NavSolution's cov_NE instead of std_m"),
      Key::map("grid").doc("pmf2d, pmf3d, tercom: the grid / search window around the navigation"),
      Key::of<double>("grid.half_width_m", "m").def("400").check(positive)
          .doc("window half width (>= 3 prior sigma unless prior.from_nav)"),
      Key::of<int>("grid.cells").def("201").check(Check::range(3, 2001)).doc("cells per axis"),
      Key::of<double>("grid.depth_half_width_m", "m").def("8").check(positive)
          .doc("pmf3d: depth window half width (>= 3 prior depth sigma)"),
      Key::of<int>("grid.depth_cells").def("17").check(Check::range(3, 401)).doc("pmf3d: depth cells"),
      Key::of<std::string>("profile").def("absolute").check(Check::choices(choices(names::kProfiles)))
          .doc("absolute depths, or profiles with their mean or median removed (paper section V.D)"),
      Key::map("measurement").doc("the beams' measurement model (beam_model.h)"),
      Key::of<std::string>("measurement.model").def("sensor").check(Check::choices(choices(names::kMeasurementModels)))
          .doc("sensor: cone, detection, slope and DTM errors; axis: the beam axis only"),
      Key::of<double>("measurement.shared_nodes_memory_s", "s").def("60").check(non_negative)
          .doc("sensor model: how long used footprints keep sharing DTM errors with new ones"),
      Key::of<std::string>("measurement.pdf").def("gaussian").check(Check::choices(choices(names::kPdfs)))
          .doc("likelihood of a beam residual"),
      Key::of<double>("measurement.student_nu").def("4").check(positive).doc("student_t: degrees of freedom"),
      Key::of<double>("measurement.extra_std_m", "m").def("0").check(non_negative)
          .doc("added in quadrature to every beam (unmodelled errors)"),
      Key::of<std::string>("estimate").def("mmse").check(Check::choices(choices(names::kEstimates)))
          .doc("the fix: posterior mean or maximum likelihood"),
      Key::map("drift").doc("the prediction: the navigation error's growth between updates"),
      Key::of<double>("drift.std_m_per_sqrt_s", "m/sqrt(s)").def("0.05").check(non_negative)
          .doc("random walk per axis"),
      Key::of<double>("drift.pct_of_distance", "%").def("0").check(non_negative)
          .doc("plus this percentage of the distance run, per axis"),
      Key::of<bool>("drift.from_nav").def("false")
          .doc("grow as the NavSolution's covariance does instead of std_m_per_sqrt_s"),
      Key::of<std::string>("drift.convolution").def("auto").check(Check::choices(choices(names::kConvolutions)))
          .doc("grid filters: how the prediction convolves the density"),
      Key::of<std::string>("map_lookup").def("auto").check(Check::choices(choices(names::kLookups)))
          .doc("grid filters: exact Map queries per beam, one shared lattice, or chosen by cost"),
      Key::of<double>("lattice_max_spacing_m", "m").def("5").check(positive).doc("map_lookup lattice: its spacing at most"),
      Key::of<int>("batch_pings").def("1").check(Check::range(1, 100000))
          .doc("1: recursive; n: an update from a batch of n pings (paper section III.D)"),
      Key::of<double>("batch_distance_m", "m").def("0").check(non_negative)
          .doc("> 0: a batch also spans this much navigated track"),
      Key::map("decimation").doc("which pings and footprints are used, for every sensor"),
      Key::of<double>("decimation.min_interval_s", "s").def("0").check(non_negative)
          .doc("a ping closer in time than this to the last used one is dropped"),
      Key::of<double>("decimation.min_spacing_m", "m").def("0").check(non_negative)
          .doc("a footprint closer than this to a kept one is dropped"),
      Key::of<double>("decimation.memory_s", "s").def("30").check(non_negative)
          .doc("how long kept footprints block new ones"),
      Key::names("decimation.sensors").doc("per-sensor overrides, by sensor name (keys left out keep the values above)"),
      Key::of<double>("decimation.sensors.<name>.min_interval_s", "s").def_note("the flat one")
          .check(non_negative).doc("as decimation.min_interval_s, for this sensor"),
      Key::of<double>("decimation.sensors.<name>.min_spacing_m", "m").def_note("the flat one")
          .check(non_negative).doc("as decimation.min_spacing_m, for this sensor"),
      Key::of<double>("decimation.sensors.<name>.memory_s", "s").def_note("the flat one")
          .check(non_negative).doc("as decimation.memory_s, for this sensor"),
      Key::map("wild_point").doc("rejection of wild beams against a robust level"),
      Key::of<bool>("wild_point.enabled").def("false").doc("reject wild beams"),
      Key::of<double>("wild_point.k_sigma").def("4").check(positive).doc("reject |residual - level| > k_sigma sigma"),
      Key::map("adaptive").doc("pmf2d_adaptive: the grid that follows the density"),
      Key::of<int>("adaptive.cells").def("81").check(Check::range(3, 2001)).doc("cells per axis"),
      Key::of<double>("adaptive.sigma_span").def("5").check(positive).doc("the grid spans this many sigma"),
      Key::of<double>("adaptive.min_cell_m", "m").def("0.25").check(positive).doc("never finer cells than this"),
      Key::map("particles").doc("pf2d, pf3d: the particle filter"),
      Key::of<int>("particles.count").def("10000").check(Check::range(1, 10000000)).doc("number of particles"),
      Key::of<double>("particles.resample_ess").def("0.5").check(Check::range(0, 1))
          .doc("resample when the effective sample size is below this fraction"),
      Key::of<double>("particles.noise_floor_m", "m").def("0.3").check(non_negative)
          .doc("process-noise floor per update, per axis"),
      Key::of<double>("particles.roughening_k").def("0.2").check(non_negative)
          .doc("jitter after resampling, K of Gordon et al. 1993 (0: none)"),
      Key::map("tercom").doc("tercom: the matching and its window"),
      Key::of<std::string>("tercom.metric").def("mad").check(Check::choices(choices(names::kMetrics)))
          .doc("mean absolute or mean squared difference"),
      Key::of<std::string>("tercom.covariance").def("pdf").check(Check::choices(choices(names::kTercomCovs)))
          .doc("the fix covariance from the matching surface as a PDF, or the ML theory"),
      Key::of<double>("tercom.gate_k").def("4").check(positive)
          .doc("window half width = gate_k sigma_max of the navigation (at most grid.half_width_m)"),
      Key::of<double>("tercom.min_half_width_m", "m").def("30").check(positive).doc("never a narrower window"),
      Key::map("status").doc("the status a fix reports"),
      Key::of<double>("status.converged_std_m", "m").def("15").check(positive)
          .doc("CONVERGED when the largest 1-sigma is below this"),
      Key::of<double>("status.diverged_chi2").def("9").check(positive)
          .doc("DIVERGED when the mean chi-square per beam stays above this"),
      Key::of<double>("snapshot_interval_s", "s").def("10").check(positive).doc("FilterSnapshot period (plots)"),
      Key::map("aiding").doc("what this estimator offers an INS that lists it in ins.aiding (docs/CLOSED_LOOP.md)"),
      Key::of<std::string>("aiding.fix").def("feedback").check(Check::choices(choices(names::kAidingFixes)))
          .doc("information new since the last fix, the posterior as the INS's position, or the posterior as is"),
      Key::of<double>("aiding.min_gain").def("0.01").check(non_negative)
          .doc("information: publish a direction once it gained this share of the posterior information"),
      Key::of<double>("aiding.max_mass_outside_mode").def("0.05").check(Check::range(0, 1))
          .doc("above it the fix is flagged multimodal (multimodality.h)"),
      Key::map("health").doc("filter health: a lost filter restarts from the navigation's covariance"),
      Key::of<bool>("health.reinitialise").def("true").doc("restart a lost filter"),
      Key::of<int>("health.window_updates").def("20").check(Check::range(1, 100000))
          .doc("the fit of this many last updates is judged"),
      Key::of<double>("health.probability").def("0.999").check(Check::range(0.5, 0.999999999))
          .doc("lost when that fit exceeds this chi-square quantile"),
  });
  return table;
}

}  // namespace terrlab::nav
