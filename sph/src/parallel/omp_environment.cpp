#include "omp_environment.h"

#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace sph {

void limit_omp_spin(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  // Under valgrind /proc/self/exe is valgrind's own launcher: do not execute it.
  const char* preload = std::getenv("LD_PRELOAD");
  if (preload && std::strstr(preload, "vgpreload")) return;
  if (setenv("GOMP_SPINCOUNT", kOmpSpinCount, 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Not reached unless execv failed: run as we are (the variable set now has no effect).
}

}  // namespace sph
