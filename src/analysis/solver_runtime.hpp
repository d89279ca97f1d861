// MPI, PETSc and SLEPc, started when an analysis first needs them and once per process
// (issue 16: start-up). `colibri check`, `colibri template` and an analysis with no
// eigenproblem (equilibrium, time march) in a single process start none of them; the eigen
// solver (analysis/eigen_analysis.cpp) starts SLEPc before its first PETSc call; a process
// launched by mpirun starts them at once, on every rank alike, for the sweep's ranks
// (analysis/sweep_ranks.hpp).
//
// A single process not launched by mpirun is an Open MPI singleton. Its default start is
// slow and of no use to a process that talks to no other, so before MPI_Init such a process
// sets for itself, only where the user has not set them (setenv without overwrite):
//   OMPI_MCA_ess_singleton_isolated=1  no singleton server (orted) is started
//   OMPI_MCA_pml=ob1                   the point-to-point layer that needs no matching
//                                      transport, so the PSM and PSM2 libraries are never
//                                      loaded: each calibrates the CPU clock by sleeping
//                                      about 0.1 s when it loads
//   HWLOC_COMPONENTS=-pci,-linuxio,-gl,-opencl
//                                      hwloc maps the cores and memory only: no PCI
//                                      devices, no probing of X displays for GPUs
// SlepcInitialize measured on the project's 2-core machine kind (bench/RESULTS.md, "Sweeps
// over the operating point on one model"): 0.26 s with the first setting alone, 0.050 s
// with the second, 0.037 s with all three. Under mpirun nothing is set: the transports are
// the launcher's and the user's choice.
#pragma once

namespace colibri {

// Whether this process was started by an MPI launcher (Open MPI's mpirun sets
// OMPI_COMM_WORLD_SIZE; PMI and PMIx launchers set PMI_SIZE, PMIX_RANK).
bool launched_by_mpirun();

// Starts SLEPc, and with it PETSc and MPI, unless PETSc is up already (a test's main, a
// benchmark). No PETSc options are read from the command line.
void start_solver_runtime();

// Ends SLEPc, PETSc and MPI if start_solver_runtime started them (at the end of the program).
void stop_solver_runtime();

}  // namespace colibri
