// The search over the strength reduction factor (SRF) for a factor of safety.
//
// Owns the plan, independent of the solver: it asks for verdicts on batches of SRFs (a batch
// is evaluated in parallel, one SRF per core) and keeps the bracket
// [largest SRF judged stable, smallest SRF judged failed].
//  - bisect (default): bracket from SRF 1 in steps of `step` (upwards while stable, downwards
//    while failed, within [min, max]), then shrink the bracket by evaluating `batch` interior
//    points at a time until it is narrower than `tolerance`. FOS = bracket midpoint.
//  - paper (section 4.2): from 1.0 in steps of `step` until the first failed SRF, which is
//    the FOS (below 1 when SRF 1 already fails: then downwards until stable).
// A plan that cannot bracket (stable up to max, or failed down to min) reports so.
#pragma once

#include "scene.h"

#include <functional>
#include <string>
#include <vector>

namespace sph {

struct SrfSearchResult {
  bool bracketed = false;
  double fos = 0.0;
  double stable = 0.0, failed = 0.0;  // the bracket
  std::string message;                // why it could not bracket
  std::vector<std::pair<double, bool>> tried;  // (srf, failed) in the order evaluated
};

// `evaluate` returns, for each SRF of the batch, whether the slope failed.
using SrfBatchEvaluator = std::function<std::vector<bool>(const std::vector<double>&)>;

SrfSearchResult search_factor_of_safety(const slope::StrengthReduction& plan, int batch,
                                        const SrfBatchEvaluator& evaluate);

}  // namespace sph
