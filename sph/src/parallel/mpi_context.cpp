#include "mpi_context.h"

#include <algorithm>
#include <cstdlib>

#ifdef SLOPE_HAVE_MPI
#include <mpi.h>
#endif

namespace sph::mpi {

namespace {

bool g_active = false;

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

}  // namespace

void init(int* argc, char*** argv) {
#ifdef SLOPE_HAVE_MPI
  const bool launched = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
  if (!launched) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_active = true;
#else
  (void)argc;
  (void)argv;
#endif
}

void finalize() {
#ifdef SLOPE_HAVE_MPI
  if (g_active) MPI_Finalize();
  g_active = false;
#endif
}

bool active() { return g_active; }

int rank() {
#ifdef SLOPE_HAVE_MPI
  if (g_active) {
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
  }
#endif
  return 0;
}

int size() {
#ifdef SLOPE_HAVE_MPI
  if (g_active) {
    int s = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &s);
    return s;
  }
#endif
  return 1;
}

int local_size() {
  if (!g_active) return 1;
  int n = env_int("OMPI_COMM_WORLD_LOCAL_SIZE", 0);
  if (n <= 0) n = env_int("MPI_LOCAL_NRANKS", 0);
  if (n <= 0) n = env_int("SLURM_NTASKS_PER_NODE", 0);
  return n > 0 ? n : 1;
}

void broadcast(std::vector<char>& bytes, int root) {
#ifdef SLOPE_HAVE_MPI
  if (!g_active) return;
  unsigned long long n = bytes.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, root, MPI_COMM_WORLD);
  bytes.resize(n);
  // In pieces below 2^31 bytes (MPI counts are int).
  const unsigned long long chunk = 1ull << 30;
  for (unsigned long long off = 0; off < n; off += chunk)
    MPI_Bcast(bytes.data() + off, static_cast<int>(std::min(chunk, n - off)), MPI_CHAR, root, MPI_COMM_WORLD);
#else
  (void)bytes;
  (void)root;
#endif
}

std::vector<std::string> all_gather(const std::string& mine) {
#ifdef SLOPE_HAVE_MPI
  if (g_active) {
    const int n = size();
    int len = static_cast<int>(mine.size());
    std::vector<int> lens(n), offsets(n);
    MPI_Allgather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, MPI_COMM_WORLD);
    int total = 0;
    for (int r = 0; r < n; ++r) {
      offsets[r] = total;
      total += lens[r];
    }
    std::string all(static_cast<size_t>(total), '\0');
    MPI_Allgatherv(mine.data(), len, MPI_CHAR, all.data(), lens.data(), offsets.data(), MPI_CHAR, MPI_COMM_WORLD);
    std::vector<std::string> out(n);
    for (int r = 0; r < n; ++r) out[r] = all.substr(offsets[r], lens[r]);
    return out;
  }
#endif
  return {mine};
}

}  // namespace sph::mpi
