// fos.json (see fos_result.h).
#include "fos_result.h"

#include "atomic_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace slope::srm {

namespace {

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json points_json(const std::vector<Vec2>& pts) {
  nlohmann::json a = nlohmann::json::array();
  for (const Vec2& p : pts) a.push_back({p[0], p[1]});
  return a;
}

nlohmann::json header(const Scene& scene, const SolverInfo& solver) {
  const StrengthReduction& sr = scene.strength_reduction;
  return {{"schema", kFosSchema},
          {"solver", solver.solver},
          {"scene", scene.name},
          {"scene_file", scene.file},
          {"feature_point", {scene.feature_point[0], scene.feature_point[1]}},
          {"plan",
           {{"plan", sr.plan == SrfPlan::bisect ? "bisect" : "paper"},
            {"min", sr.min},
            {"max", sr.max},
            {"step", sr.step},
            {"tolerance", sr.tolerance},
            {"batch", solver.batch}}},
          {"criterion", solver.criterion},
          {"resolution", solver.resolution}};
}

nlohmann::json runs_json(const std::vector<SrfRun>& runs) {
  nlohmann::json a = nlohmann::json::array();
  for (const SrfRun& r : runs) a.push_back(run_json(r));
  return a;
}

}  // namespace

std::string srf_tag(double srf) {
  char tag[32];
  std::snprintf(tag, sizeof tag, "%.4f", srf);
  return tag;
}

nlohmann::json run_json(const SrfRun& run) {
  nlohmann::json j = {{"srf", run.srf},
                      {"failed", run.failed},
                      {"verdict", run.failed ? "failed" : "stable"},
                      {"normalised_displacement", run.normalised_displacement},
                      {"displacement_m", run.displacement},
                      {"wall_time_s", run.wall_time_s},
                      {"failure_surface", points_json(run.failure_surface)}};
  if (std::isfinite(run.indicator)) j["indicator"] = run.indicator;
  for (const auto& [k, v] : run.details.items()) j[k] = v;
  return j;
}

nlohmann::json encode_run(const SrfRun& run) {
  return {{"srf", run.srf},
          {"failed", run.failed},
          {"normalised_displacement", run.normalised_displacement},
          {"displacement", run.displacement},
          {"wall_time_s", run.wall_time_s},
          {"failure_surface", points_json(run.failure_surface)},
          {"indicator", finite_or_null(run.indicator)},
          {"details", run.details}};
}

SrfRun decode_run(const nlohmann::json& j) {
  SrfRun r;
  r.srf = j.at("srf").get<double>();
  r.failed = j.at("failed").get<bool>();
  r.normalised_displacement = j.at("normalised_displacement").get<double>();
  r.displacement = j.at("displacement").get<double>();
  r.wall_time_s = j.at("wall_time_s").get<double>();
  for (const auto& p : j.at("failure_surface")) r.failure_surface.push_back({p[0].get<double>(), p[1].get<double>()});
  r.details = j.at("details");
  if (j.contains("indicator") && j["indicator"].is_number()) r.indicator = j["indicator"].get<double>();
  return r;
}

nlohmann::json partial_fos_json(const Scene& scene, const SolverInfo& solver, const std::vector<SrfRun>& runs) {
  nlohmann::json j = header(scene, solver);
  j["status"] = "running";
  j["bracketed"] = false;
  j["fos"] = nullptr;
  j["runs"] = runs_json(runs);
  j["srf_runs"] = runs.size();
  return j;
}

nlohmann::json fos_json(const Scene& scene, const SolverInfo& solver, const SearchResult& result,
                        double wall_time_s) {
  nlohmann::json j = header(scene, solver);
  j["status"] = result.bracketed ? "bracketed" : "not_bracketed";
  j["bracketed"] = result.bracketed;
  j["fos"] = result.bracketed ? nlohmann::json(result.fos) : nlohmann::json(nullptr);
  j["bracket"] = {finite_or_null(result.stable), finite_or_null(result.failed)};
  if (!result.bracketed) j["message"] = result.message;
  j["runs"] = runs_json(result.runs);
  j["srf_runs"] = result.runs.size();

  // Displacement against SRF, sorted by SRF.
  std::vector<const SrfRun*> sorted;
  for (const SrfRun& r : result.runs) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(), [](const SrfRun* a, const SrfRun* b) { return a->srf < b->srf; });
  nlohmann::json curve = nlohmann::json::array();
  for (const SrfRun* r : sorted) curve.push_back({r->srf, r->normalised_displacement, r->displacement});
  j["displacement_vs_srf"] = curve;

  // The failure surface at the smallest failed SRF that has one.
  j["failure_surface"] = nullptr;
  for (const SrfRun* r : sorted)
    if (r->failed && !r->failure_surface.empty()) {
      j["failure_surface"] = {{"srf", r->srf}, {"points", points_json(r->failure_surface)}};
      break;
    }
  j["details"] = solver.details;
  j["wall_time_s"] = wall_time_s;
  return j;
}

void write_json_atomically(const std::string& path, const nlohmann::json& j) {
  write_file_atomically(path, [&](std::ostream& f) { f << j.dump(2) << "\n"; });
}

}  // namespace slope::srm
