#include "thread_governor.h"

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <dirent.h>

namespace sph {

ThreadGovernor::ThreadGovernor() {
  const char* env = std::getenv("SLOPE_ADAPTIVE_THREADS");
  adaptive_ = !(env && std::strcmp(env, "0") == 0);
}

double ThreadGovernor::Samples::typical() const {
  if (count == 0) return -1.0;
  if (count == 1) return t[0];
  if (count == 2) return 0.5 * (t[0] + t[1]);
  return std::max(std::min(t[0], t[1]), std::min(std::max(t[0], t[1]), t[2]));  // median of 3
}

int ThreadGovernor::preferred() const {
  const double one = one_.typical(), full = full_team_.typical();
  if (one < 0.0 || full < 0.0) return 0;
  // One thread unless the full team is clearly faster: a wrong full team costs far more
  // (threads waiting at every loop's end) than a wrong single thread (the other core idle).
  return full < kMargin * one ? full_ : 1;
}

int ThreadGovernor::begin_step() {
  full_ = omp_get_max_threads();
  if (!adaptive_ || full_ <= 1) return team_ = full_;
  int want = 1;
  if (steps_ < kProbe) {
    // the first probe: one thread
  } else if (steps_ < 2 * kProbe) {
    want = full_;
  } else if (const int best = preferred(); best == 0) {
    // A team without a measured step yet (its probe steps were all left out): measure it.
    want = one_.count == 0 ? 1 : full_;
  } else {
    if (probing_ == 0 && since_probe_ >= period_) {
      probing_ = kProbe;
      before_probe_ = best;
    }
    want = probing_ > 0 ? (best == 1 ? full_ : 1) : best;
  }
  // From one thread to the full team only where the machine has the cores free: while another
  // process holds a core, the team's thread on it waits for its time slice at every loop, and
  // the probes alone kept 2-thread runs of the three-crack slope at 0.95 of one thread.
  if (want > 1 && last_team_ == 1 && !room_for_team()) {
    want = 1;
    if (probing_ > 0) {
      probing_ = 0;
      // A look with reads left is taken up again at the next step, the probe with it.
      since_probe_ = reads_left_ > 0 ? period_ : 0;
    }
  }
  return team_ = want;
}

bool ThreadGovernor::room_for_team() {
  if (steps_ < next_look_) return false;
  // A look reads the load at up to kLoadReads steps in a row and finds room at the first read
  // that does: a read is a snapshot, and a task that runs for a moment (a kernel thread, a
  // shell) must not count as a process that holds a core (one read in 13 found two such
  // tasks on an idle machine). The steps between the reads are the gaps: sleeping between
  // reads instead cost the three-crack slope 2 % under a busy loop.
  if (reads_left_ == 0) {
    reads_left_ = kLoadReads;
    ++load_looks_;
  }
  const MachineLoad load = load_source_();
  // Unknown (no /proc/stat): measure instead.
  const bool room = load.cpus <= 0 || load.cpus - load.others() >= full_;
  --reads_left_;
  if (room) reads_left_ = 0;
  else next_look_ = reads_left_ > 0 ? steps_ + 1 : steps_ + kPeriod;
  return room;
}

namespace {
// Threads of this process in state R (running or runnable), the caller included: the field
// after the command name, which is in parentheses and may itself hold spaces and ')'.
int own_running_threads() {
  DIR* dir = opendir("/proc/self/task");
  if (!dir) return 1;
  int running = 0;
  char path[64], line[512];
  while (const dirent* e = readdir(dir)) {
    if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    std::snprintf(path, sizeof path, "/proc/self/task/%.20s/stat", e->d_name);
    std::FILE* f = std::fopen(path, "r");
    if (!f) continue;
    const bool read = std::fgets(line, sizeof line, f) != nullptr;
    std::fclose(f);
    if (!read) continue;
    const char* close = std::strrchr(line, ')');
    if (close && close[1] == ' ' && close[2] == 'R') ++running;
  }
  closedir(dir);
  return std::max(running, 1);
}
}  // namespace

MachineLoad read_machine_load() {
  std::FILE* f = std::fopen("/proc/stat", "r");
  if (!f) return {};
  MachineLoad load;
  char line[512];
  while (std::fgets(line, sizeof line, f)) {
    if (std::strncmp(line, "cpu", 3) == 0 && line[3] >= '0' && line[3] <= '9') ++load.cpus;
    else if (std::strncmp(line, "procs_running ", 14) == 0) load.runnable = std::atoi(line + 14);
  }
  std::fclose(f);
  if (load.runnable <= 0) return {};
  load.own = own_running_threads();
  return load;
}

void ThreadGovernor::end_step(double seconds, bool comparable) {
  ++(team_ > 1 ? steps_on_full_ : steps_on_one_);
  if (!adaptive_ || full_ <= 1) return;
  const bool team_changed = team_ != last_team_;
  last_team_ = team_;
  if (!team_changed && comparable) (team_ == 1 ? one_ : full_team_).add(seconds);
  ++steps_;
  const int now = preferred();
  if (probing_ > 0) {
    if (--probing_ == 0) {
      since_probe_ = 0;
      period_ = now == before_probe_ ? std::min(2 * period_, kMaxPeriod) : kPeriod;
    }
  } else {
    ++since_probe_;
    // The team in use became the slower one: probe the other again soon.
    if (now != last_preferred_ && last_preferred_ != 0) {
      period_ = kRecheck;
      since_probe_ = 0;
    }
  }
  last_preferred_ = now;
}

}  // namespace sph
