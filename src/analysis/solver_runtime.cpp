#include "analysis/solver_runtime.hpp"

#include <slepcsys.h>

#include <cstdlib>
#include <stdexcept>

namespace colibri {

namespace {

bool g_started = false;  // by start_solver_runtime (not by a test's own SlepcInitialize)

}  // namespace

bool launched_by_mpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

void start_solver_runtime() {
  PetscBool up = PETSC_FALSE;
  PetscInitialized(&up);
  if (up) return;
  // A lone process: Open MPI's cheap singleton start (the settings and why: the header).
  if (!launched_by_mpirun()) {
    setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
    setenv("OMPI_MCA_pml", "ob1", 0);
    setenv("HWLOC_COMPONENTS", "-pci,-linuxio,-gl,-opencl", 0);
  }
  if (SlepcInitializeNoArguments() != 0)
    throw std::runtime_error("SLEPc (PETSc, MPI) failed to start");
  g_started = true;
}

void stop_solver_runtime() {
  if (!g_started) return;
  SlepcFinalize();
  g_started = false;
}

}  // namespace colibri
