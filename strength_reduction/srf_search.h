// The search over the strength reduction factor (SRF) for a factor of safety, shared by the
// SPH solver and the FEM reference.
//
// This module owns the plan, the bracket and the bisection, independent of any solver: a
// solver plugs in "run these SRFs, return a verdict for each" (a batch runs in parallel where
// the solver can, one SRF per worker), and the search keeps the bracket
// [largest SRF judged stable, smallest SRF judged failed]. Both plans start at
// s0 = clamp(1, min, max) and step by `step` within [min, max], `batch` SRFs at a time:
//  - bisect: upwards from s0 while every SRF is stable, downwards (from s0 - step) while every
//    SRF has failed, until the bracket holds one of each; then shrink the bracket by running
//    `batch` equally spaced interior points at a time until it is no wider than `tolerance`.
//    FOS = the bracket's midpoint.
//    Where the solver gives each run an indicator (SrfRun::indicator), the interior points are
//    placed around the zero of its linear interpolation between the bracket's ends, 0.9
//    tolerance apart, so that one batch can close the bracket; a batch that did not halve the
//    bracket is followed by an equally spaced one.
//  - paper (the paper's section 4.2): the same stepping, without the bisection: the FOS is the
//    smallest failed SRF found by the stepping (the SRF at which the displacement jumps).
// A plan that cannot bracket (stable up to max, or failed down to min) says so in `message`.
// docs/fos.md describes both plans and the fos.json schema (fos_result.h writes it).
#pragma once

#include "scene.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace slope::srm {

// One SRF run, as a solver reports it: the verdict and the solver's own figures for the
// run's record in fos.json (merged into it; the search adds "srf" and "failed").
struct SrfRun {
  double srf = 0.0;
  bool failed = false;
  double normalised_displacement = 0.0;  // E |du| / (gamma H^2) at the feature point
  double displacement = 0.0;             // |du| at the feature point, m
  double wall_time_s = 0.0;
  std::vector<Vec2> failure_surface;     // band centreline of a failed run, if extracted
  // A signed measure of the verdict, positive where failed, continuous in the SRF (SPH: the
  // creep exponent minus its failure value); NaN where the solver gives none (FEM).
  double indicator = NAN;
  nlohmann::json details = nlohmann::json::object();  // solver-specific figures
};

// Runs every SRF of the batch, in any order or in parallel; returns the runs in batch order.
using BatchRunner = std::function<std::vector<SrfRun>(const std::vector<double>& srfs)>;

struct SearchResult {
  bool bracketed = false;
  double fos = 0.0;
  double stable = -INFINITY, failed = INFINITY;  // the bracket (infinite where not found)
  std::string message;                           // why it could not bracket
  std::vector<SrfRun> runs;                      // in the order they were run
};

// `on_batch` (optional) is called after every batch with the runs so far (to write partial
// results as they go).
// `interpolate`: in the bisection, where both ends of the bracket carry a finite indicator of
// opposite signs, the batch is placed around the indicator's linear interpolation zero instead
// of equally spaced (see the .cpp); false, or no indicators: plain equally spaced points.
SearchResult search_factor_of_safety(
    const StrengthReduction& plan, int batch, const BatchRunner& run,
    const std::function<void(const std::vector<SrfRun>&)>& on_batch = {}, bool interpolate = true);

}  // namespace slope::srm
