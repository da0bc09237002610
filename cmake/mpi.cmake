# MPI (OpenMPI, Debian libopenmpi-dev) for `mpirun -np N raceway sweep …`
# (src/sweep/mpi_executor.cpp, docs/dataset.md).
#
# Optional: when no MPI is found (or -DRACEWAY_MPI=OFF), the library is built without it and
# run_mpi() throws a clear error; `raceway sweep` then always uses the local thread executor.
# When found, RACEWAY_WITH_MPI is a PUBLIC compile definition of `raceway`, so the CLI
# (src/app/cmd_sweep.cpp) and the tests see it too. Only mpi_executor.cpp includes <mpi.h>.
# Included from the root CMakeLists.txt after the `raceway` target exists; guarded so that a
# second include is harmless.
include_guard(GLOBAL)

option(RACEWAY_MPI "Build the MPI sweep executor when an MPI library is found" ON)

set(RACEWAY_HAVE_MPI OFF)
if(RACEWAY_MPI)
  # Raceway calls the MPI C API from C++; the deprecated MPI C++ bindings (libmpi_cxx) are
  # neither needed nor linked.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(RACEWAY_HAVE_MPI ON)
    target_link_libraries(raceway PUBLIC MPI::MPI_CXX)
    target_compile_definitions(raceway PUBLIC RACEWAY_WITH_MPI=1)
    message(STATUS "Raceway: MPI sweep executor enabled (MPI ${MPI_CXX_VERSION})")
  else()
    message(STATUS "Raceway: no MPI found, `raceway sweep` runs on local threads only")
  endif()
else()
  message(STATUS "Raceway: MPI disabled (RACEWAY_MPI=OFF)")
endif()
