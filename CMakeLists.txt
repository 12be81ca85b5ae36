cmake_minimum_required(VERSION 3.25)
project(sphWaveFoam VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the solver is useless at -O0.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(SWF_NATIVE "Tune for the build machine's processor (-march=native)" ON)
option(SWF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SWF_BUILD_BENCH "Build the Google Benchmark binaries" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)
# sqrt without errno: the pair loops call it per pair and errno forbids vectorising it.
# No floating-point traps: the kernels' max(1 - q, 0) pieces are branches until GCC may
# compute both sides, and with trapping math it may not (a product could trap), so the
# kernel loops of src/sph/pairLoop.H stayed scalar: "control flow in loop" in
# -fopt-info-vec-missed. Neither option changes a computed value; nothing here reads
# the floating-point exception flags.
add_compile_options(-fno-math-errno -fno-trapping-math)
if(SWF_NATIVE)
  add_compile_options(-march=native)
endif()

# Every executable lands in one folder that etc/RunFunctions puts on PATH.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# MPI is optional: without it everything builds, src/parallel as a single rank, and
# the multi-rank tests are skipped. SWF_USE_MPI=OFF builds as if it were absent.
option(SWF_USE_MPI "Use MPI for parallel runs when it is found" ON)
if(SWF_USE_MPI)
  set(MPI_CXX_SKIP_MPICXX TRUE)    # the C API only: no deprecated C++ bindings
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  message(STATUS "MPI ${MPI_CXX_VERSION} found (${MPIEXEC_EXECUTABLE}): parallel runs enabled")
elseif(NOT SWF_USE_MPI)
  message(STATUS "SWF_USE_MPI is OFF: serial build, parallel tests skipped")
else()
  message(STATUS "MPI not found (install libopenmpi-dev openmpi-bin): serial build, parallel tests skipped")
endif()

add_subdirectory(src)
add_subdirectory(src/parallel)
add_subdirectory(applications)

if(SWF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()

if(SWF_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
  if(MPI_CXX_FOUND)
    add_subdirectory(bench/mpi)
  endif()
endif()
