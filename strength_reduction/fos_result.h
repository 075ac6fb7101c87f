// The result of a factor-of-safety search and its one JSON writer (fos.json), the same schema
// for `slope-sph fos` and `slope-fem fos` (docs/fos.md lists every field).
//
// This module owns fos.json: the bracket and FOS, the plan, the criterion of the solver that
// judged the runs, one record per SRF run (common fields first, the solver's own after), the
// displacement-against-SRF curve, the failure surface at the smallest failed SRF and the
// solver's own summary figures. It writes atomically (temporary file, then rename), so a
// reader never sees half a file, and it writes partial files (status "running") as runs end.
#pragma once

#include "srf_search.h"

#include <nlohmann/json.hpp>

#include <string>

namespace slope::srm {

inline constexpr const char* kFosSchema = "slope-fos/1";

// What the solver says about itself in fos.json.
struct SolverInfo {
  std::string solver;                                   // "sph" or "fem"
  nlohmann::json criterion = nlohmann::json::object();  // {"text": ..., its numbers}
  nlohmann::json resolution = nlohmann::json::object(); // e.g. {"dx": 0.08} or {"element_size": 1}
  nlohmann::json details = nlohmann::json::object();    // solver-specific summary figures
  int batch = 1;                                        // SRF runs at a time
};

// fos.json of a finished search.
nlohmann::json fos_json(const Scene& scene, const SolverInfo& solver, const SearchResult& result,
                        double wall_time_s);
// fos.json while the search runs: status "running", the runs so far.
nlohmann::json partial_fos_json(const Scene& scene, const SolverInfo& solver,
                                const std::vector<SrfRun>& runs);
// The record of one run (as it appears in fos.json's "runs").
nlohmann::json run_json(const SrfRun& run);
// An SRF as the name of its run's outputs and progress lines, both solvers: 4 decimals
// ("3.4531": slope-fem's solution_3.4531.vtu, slope-sph's runs/srf_3.4531/).
std::string srf_tag(double srf);

// A run, losslessly, for handing it between processes (MPI ranks): encode then decode gives
// the same SrfRun (doubles round-trip exactly through JSON's shortest representation).
nlohmann::json encode_run(const SrfRun& run);
SrfRun decode_run(const nlohmann::json& j);

// Writes `j` to `path` atomically; throws std::runtime_error naming the path on failure.
void write_json_atomically(const std::string& path, const nlohmann::json& j);

}  // namespace slope::srm
