// Verification: factors of safety by strength reduction in SPH (the paper's section 4.2).
//   - Griffiths & Lane (1999) Example 1: SPH FOS within the published FE band [1.36, 1.42]
//     widened by 0.06 below (the coarse SPH lattices lie below it: LOG.md) and 0.03
//     above, i.e. [1.30, 1.45].
//     The same band for the arrest criterion (local damping, runs until at rest or run away).
//   - The same slope by SPH (dx = 0.5 m) and by the FEM reference (run here, h = 0.5 m, the
//     Q9/P1 element): FOS differ by at most 0.03, the accuracy goal at the suite's resolutions.
//     A comparison of two solvers is only as tight as the sum of their discretisation errors:
//     against the FEM's Richardson-extrapolated FOS 1.3344 (docs/fos.md, What holds now)
//     the standard element is 0.025 high at h = 0.5 m and 0.050 high at h = 1 m, Q9/P1 0.006
//     high at h = 0.5 m; the corrected onset SPH at dx = 0.5 m is 0.011 low.
//   - The one-crack slope: SPH FOS within 10 % of Bishop's simplified method (run here, the
//     project's LEM) — the spread that separates the methods on this slope (docs/fos.md).
//   - The onset criterion's verdict does not depend on its displacement threshold or its
//     window: the FOS with delta_fail halved and doubled and the cap t_settle halved and
//     doubled moves by less than the bisection tolerance (the sensitivity goal),
//     Griffiths & Lane at dx 0.5 m (quick) and the one-crack slope at dx 2/30 m (full).
#include "bishop.h"
#include "fos_analysis.h"
#include "published_values.h"
#include "record.h"
#include "scene.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

namespace {

std::string scene_path(const std::string& name) { return std::string(SLOPE_SCENES) + "/" + name; }

// `setup` (optional) changes the options from the defaults (the onset criterion), e.g.
// sph::use_creep_criterion; `overrides` are further scene keys. A search with the default
// options runs once per scene and keys: the search is deterministic (ctest fos_resume), and
// three tests below judge the same default search of Griffiths & Lane.
nlohmann::json sph_fos(const std::string& file, double dx,
                       const std::function<void(sph::FosOptions&)>& setup = {},
                       const std::vector<std::string>& overrides = {}) {
  std::ostringstream d;
  d << "sph.dx = " << dx;
  std::vector<std::string> keys{d.str()};
  keys.insert(keys.end(), overrides.begin(), overrides.end());
  static std::map<std::vector<std::string>, nlohmann::json> default_searches;
  std::vector<std::string> memo_key{file};
  memo_key.insert(memo_key.end(), keys.begin(), keys.end());
  if (!setup)
    if (const auto it = default_searches.find(memo_key); it != default_searches.end()) {
      std::printf("SPH %s at dx = %g: FOS %s, the default search above\n", file.c_str(), dx,
                  it->second["fos"].dump().c_str());
      return it->second;
    }
  const slope::Scene scene = slope::read_scene(scene_path(file), keys);
  sph::FosOptions opt;
  opt.quiet = true;
  if (setup) setup(opt);
  const nlohmann::json j = sph::run_factor_of_safety(scene, opt);
  const nlohmann::json& det = j["details"];
  std::printf("SPH %s at dx = %g: FOS %s, bracket %s, %zu SRF runs, %.1f s wall "
              "(geostatic %.1f s; early stopping saved %.1f s of simulated time, ~%.0f s wall)\n",
              file.c_str(), dx, j["fos"].dump().c_str(), j["bracket"].dump().c_str(),
              j["srf_runs"].get<size_t>(), j["wall_time_s"].get<double>(),
              det["geostatic"]["wall_time_s"].get<double>(),
              det["savings"]["early_stop_simulated_time_s"].get<double>(),
              det["savings"]["early_stop_wall_time_s_estimate"].get<double>());
  if (!setup) default_searches[memo_key] = j;
  return j;
}

// Bishop's simplified FOS of the scene with the critical-circle search (the project's LEM,
// slope-lem's defaults).
double bishop_fos(const std::string& file) {
  const slope::Scene scene = slope::read_scene(scene_path(file));
  const lem::SearchResult r = lem::search(lem::slope_from_scene(scene), lem::SearchOptions{});
  EXPECT_TRUE(r.found) << file;
  std::printf("LEM %s: Bishop simplified FOS %.4f (%d circles)\n", file.c_str(), r.fos, r.evaluations);
  return r.fos;
}

std::string resolution(double dx) {
  std::ostringstream r;
  r << "SPH dx = " << dx << " m";
  return r.str();
}

// `name` names the record; `setup` chooses the criterion (none: the default, onset).
void check_griffiths_lane(double dx, const std::string& name = "griffiths_lane_ex1_sph",
                          const std::function<void(sph::FosOptions&)>& setup = {}) {
  const nlohmann::json j = sph_fos("griffiths_lane_ex1.toml", dx, setup);
  ASSERT_TRUE(j["bracketed"].get<bool>()) << j.value("message", "");
  EXPECT_LE(j["bracket"][1].get<double>() - j["bracket"][0].get<double>(), j["plan"]["tolerance"].get<double>() + 1e-9);
  namespace pub = slope::published;
  std::ostringstream ref;
  ref << "published: " << pub::griffiths_lane_fe_fos.source << " " << pub::griffiths_lane_fe_fos.value << "; "
      << pub::griffiths_lane_bishop_fos.source << " " << pub::griffiths_lane_bishop_fos.value;
  verification::expect_record({name, "fos", j["fos"].get<double>(), "range", pub::griffiths_lane_fe_low.value - 0.06,
                               pub::griffiths_lane_fe_high.value + 0.03, ref.str(), resolution(dx),
                               j["wall_time_s"].get<double>()});
}

}  // namespace

TEST(FactorOfSafety, GriffithsLaneExample1) { check_griffiths_lane(0.5); }

// The same band for the other criteria (docs/fos.md): creep (the default before 2026-12-20:
// light viscous damping, judged at t_settle) and arrest (onset's runs, failed only on a runaway).
TEST(FactorOfSafety, GriffithsLaneExample1CreepCriterion) {
  check_griffiths_lane(0.5, "griffiths_lane_ex1_sph_creep", [](sph::FosOptions& o) { sph::use_creep_criterion(o); });
}
TEST(FactorOfSafety, GriffithsLaneExample1ArrestCriterion) {
  check_griffiths_lane(0.5, "griffiths_lane_ex1_sph_arrest", sph::use_arrest_criterion);
}

TEST(FactorOfSafetyFull, GriffithsLaneExample1Fine) { check_griffiths_lane(0.25); }

namespace {

// The onset criterion (docs/fos.md, The onset criterion) at its defaults and with delta_fail
// and the cap t_settle halved and doubled: each FOS within the bisection tolerance of the
// default's (a move of less than the tolerance is the sensitivity goal; a move of a whole
// bracket or more fails).
void check_onset_sensitivity(const std::string& file, const std::string& name, double dx,
                             const std::vector<std::string>& overrides) {
  auto fos = [&](const std::function<void(sph::FosOptions&)>& change) {
    return sph_fos(file, dx,
                   [&](sph::FosOptions& o) {
                     sph::use_onset_criterion(o);
                     change(o);
                   },
                   overrides);
  };
  const nlohmann::json base = sph_fos(file, dx, {}, overrides);  // the defaults are the onset criterion's
  ASSERT_TRUE(base["bracketed"].get<bool>()) << base.value("message", "");
  const double f0 = base["fos"].get<double>(), tol = base["plan"]["tolerance"].get<double>();
  sph::FosOptions defaults, plain;
  sph::use_onset_criterion(defaults);
  ASSERT_TRUE(plain.criterion == defaults.criterion && plain.damping_fraction == defaults.damping_fraction &&
              plain.local_damping == defaults.local_damping && plain.viscosity_alpha == defaults.viscosity_alpha &&
              plain.artificial_stress == defaults.artificial_stress && plain.settle_periods == defaults.settle_periods)
      << "FosOptions' defaults are no longer the onset criterion's: the base search is not the default one";
  const double delta0 = defaults.delta_fail, cap0 = defaults.settle_periods;
  struct Variant {
    const char* metric;
    std::function<void(sph::FosOptions&)> change;
  };
  const std::vector<Variant> variants{
      {"fos_change_delta_fail_halved", [&](sph::FosOptions& o) { o.delta_fail = 0.5 * delta0; }},
      {"fos_change_delta_fail_doubled", [&](sph::FosOptions& o) { o.delta_fail = 2.0 * delta0; }},
      {"fos_change_cap_halved", [&](sph::FosOptions& o) { o.settle_periods = 0.5 * cap0; }},
      {"fos_change_cap_doubled", [&](sph::FosOptions& o) { o.settle_periods = 2.0 * cap0; }}};
  for (const Variant& v : variants) {
    const nlohmann::json j = fos(v.change);
    ASSERT_TRUE(j["bracketed"].get<bool>()) << v.metric;
    std::ostringstream ref;
    ref << "the default onset verdict, FOS " << f0 << "; below the bisection tolerance " << tol;
    verification::expect_record({name, v.metric, std::abs(j["fos"].get<double>() - f0), "max", 0.0,
                                 tol * (1.0 - 1e-9), ref.str(), resolution(dx), j["wall_time_s"].get<double>()});
  }
}

}  // namespace

TEST(FactorOfSafety, OnsetVerdictIgnoresThresholdAndWindowOnGriffithsLane) {
  check_onset_sensitivity("griffiths_lane_ex1.toml", "griffiths_lane_ex1_sph_onset", 0.5, {});
}

TEST(FactorOfSafetyFull, OnsetVerdictIgnoresThresholdAndWindowOnOneCrackSlope) {
  check_onset_sensitivity("slope_one_crack.toml", "slope_one_crack_sph_onset", 2.0 / 30.0,
                          {"strength_reduction.tolerance = 0.01"});
}

TEST(FactorOfSafety, OneCrackSlopeAgreesWithLimitEquilibrium) {
  const nlohmann::json j = sph_fos("slope_one_crack.toml", 0.08);
  ASSERT_TRUE(j["bracketed"].get<bool>()) << j.value("message", "");
  const double fos = j["fos"].get<double>();
  const double lem = bishop_fos("slope_one_crack.toml");
  std::ostringstream ref;
  ref << "LEM: Bishop simplified " << lem << " (run; the paper gives " << slope::published::paper_one_crack_fos.value
      << ")";
  verification::expect_record({"slope_one_crack_sph", "fos", fos, "range", lem * 0.9, lem * 1.1, ref.str(),
                               resolution(0.08), j["wall_time_s"].get<double>()});
}

#ifdef SLOPE_FEM_BIN
namespace {

// The FEM reference's FOS of a scene; element_size 0 keeps the scene's own mesh; `keys` are
// further scene keys for slope-fem (--set).
double fem_fos(const std::string& file, double element_size, const std::vector<std::string>& keys = {}) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("slope_fem_fos_" + std::to_string(::getpid()));
  std::ostringstream cmd;
  cmd << SLOPE_FEM_BIN << " fos " << scene_path(file) << " --out " << out.string();
  if (element_size > 0) cmd << " --set \"fem.element_size = " << element_size << "\"";
  for (const std::string& k : keys) cmd << " --set '" << k << "'";
  cmd << " > " << out.string() << ".log 2>&1";
  const int rc = std::system(cmd.str().c_str());
  EXPECT_EQ(rc, 0) << cmd.str();
  nlohmann::json j;
  std::ifstream(out / "fos.json") >> j;
  std::filesystem::remove_all(out);
  std::filesystem::remove(out.string() + ".log");
  std::printf("FEM %s at h = %g: FOS %.4f, bracket %s, %zu SRF runs, %.1f s wall\n", file.c_str(), element_size,
              j["fos"].get<double>(), j["bracket"].dump().c_str(), j["srf_runs"].get<size_t>(),
              j["wall_time_s"].get<double>());
  return j["fos"].get<double>();
}

}  // namespace

// The FEM with its default element, Q9/P1, the least-locking (docs/fem_reference.md): at
// h = 0.5 m it lies 0.006 above the standard Q8 element's three-grid extrapolation, where Q8
// lies 0.025 above it.
TEST(FactorOfSafety, SphAgreesWithFemOnGriffithsLane) {
  const double sph = sph_fos("griffiths_lane_ex1.toml", 0.5)["fos"].get<double>();
  const double fem = fem_fos("griffiths_lane_ex1.toml", 0.5);
  verification::expect_record({"griffiths_lane_ex1_sph_vs_fem", "abs_fos_difference", std::abs(sph - fem), "max", 0,
                               0.03, "the other solver: FEM reference (Q9/P1, h = 0.5 m)", resolution(0.5), 0.0});
}

// Both solvers at the scene's own resolution: SPH dx = 0.04 m, FEM h = 0.05 m with the default
// element (Q9/P1). (At h = 0.1 m the Q8 element was too coarse for this comparison: its 3.559
// differed from SPH by 0.105.)
TEST(FactorOfSafetyFull, SphAgreesWithFemOnOneCrackSlope) {
  const double sph = sph_fos("slope_one_crack.toml", 0.04)["fos"].get<double>();
  const double fem = fem_fos("slope_one_crack.toml", 0.0);
  verification::expect_record({"slope_one_crack_sph_vs_fem", "abs_fos_difference", std::abs(sph - fem), "max", 0, 0.1,
                               "the other solver: FEM reference (h = 0.05 m)", resolution(0.04), 0.0});
}
#endif
