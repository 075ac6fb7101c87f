// The MPI side of slope-sph, optional at build time (SLOPE_HAVE_MPI, CMake option
// SLOPE_WITH_MPI): which rank this process is, how many there are, and the two collective
// operations the factor-of-safety search needs.
//
// MPI is initialised only when the process was started by an MPI launcher (mpirun, mpiexec or
// srun set OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK), so a plain `slope-sph` start, and a
// build without MPI, is one rank of one, with no MPI call at all.
#pragma once

#include <string>
#include <vector>

namespace sph::mpi {

// Initialises MPI when launched by an MPI launcher; safe to call once at the start of main.
void init(int* argc, char*** argv);
// Finalises MPI if init started it.
void finalize();
bool active();
int rank();
int size();
// Ranks on this machine (OMPI_COMM_WORLD_LOCAL_SIZE, MPI_LOCAL_NRANKS or SLURM_NTASKS_PER_NODE;
// 1 when unknown or without MPI).
int local_size();

// Replaces `bytes` on every rank by root's.
void broadcast(std::vector<char>& bytes, int root = 0);
// Every rank's string, in rank order, on every rank.
std::vector<std::string> all_gather(const std::string& mine);

}  // namespace sph::mpi
