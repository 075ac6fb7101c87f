// A serial strength-reduction search run on several workers, with the serial search's result.
//
// This module owns the look-ahead: while the SRF run the serial search asks for next is being
// solved, the other workers solve the runs the search would ask for after it, under an assumed
// verdict of the runs still in flight. A result is used only when the search asks for its SRF,
// in the search's own order, and a run whose SRF the search will no longer ask for is cancelled.
// So the SRFs solved and used, their verdicts, the bracket and the FOS are those of the serial
// search, whatever the timing; only the wall time and the discarded runs differ.
//
// How: a serial search is a function of "solve this SRF" (SerialSearch). Replaying it with the
// verdicts known so far, and a solve that stops it at the first SRF it does not know, names the
// SRF it needs next; replaying it again with that SRF's verdict (its own once finished, else an
// assumed one) names the one after, and so on while workers are free: the chain, replanned as
// runs finish. The verdict assumed of an unfinished run: failed once a run before it in the
// chain has failed, or once it has run for more than twice the longest stable run used so far
// (a failed run is the slow one: it goes to the iteration ceiling); stable otherwise (the
// stepping upwards from the start, whose runs are the short stable ones). The assumption steers
// only which runs are started; the timing thus changes the runs started and cancelled, never
// the runs used.
//
// Each solve runs on its own std::thread; `solve` must be safe to call from several threads at
// once and should return early (its result is discarded) once its `cancel` flag is set. The
// bookkeeping of a used run (`on_used`) is called on the calling thread, in the search's order.
// docs/fem_reference.md (Several SRF runs at once) describes its use by slope-fem.
#pragma once

#include "srf_search.h"

#include <atomic>
#include <functional>

namespace slope::srm {

// A serial search: given solve(srf) -> SrfRun, returns its result (search_factor_of_safety with
// batch 1, or slope-fem's search_cycle). It must have no side effects of its own beyond calling
// solve, and ask for the SRFs it needs in an order that depends only on the verdicts.
using SerialSearch = std::function<SearchResult(const std::function<SrfRun(double)>& solve)>;

// Solves one SRF on a worker thread; may return early once `cancel` is set.
using CancellableSolve = std::function<SrfRun(double srf, const std::atomic<bool>& cancel)>;

struct LookaheadStats {
  int workers = 1;
  int runs_started = 0;
  int runs_used = 0;       // the serial search's runs
  int runs_cancelled = 0;  // stopped early: the search would not ask for them
  int runs_discarded = 0;  // finished, but not asked for
};

// The serial search's result, solved on `workers` threads at once (1: the serial search itself,
// on this thread). `on_used(run)` is called for each run of the result, in its order, as soon as
// the search has asked for it (to print it and write partial results).
SearchResult search_with_lookahead(const SerialSearch& search, const CancellableSolve& solve, int workers,
                                   const std::function<void(const SrfRun&)>& on_used = {},
                                   LookaheadStats* stats = nullptr);

}  // namespace slope::srm
