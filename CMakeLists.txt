cmake_minimum_required(VERSION 3.25)
project(anisogran VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

# Release by default: every number in this project comes from optimised code.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ANISOGRAN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ANISOGRAN_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(ANISOGRAN_NATIVE "Optimise for the build machine's CPU (-march=native)" OFF)
option(ANISOGRAN_WITH_HYPRE "bench_moduli's BM_BoomerAmgCG (needs Debian libhypre-dev)" OFF)

# All dependencies are Debian packages installed by scripts/setup.sh.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# CHOLMOD (SuiteSparse, Debian libsuitesparse-dev): the supernodal sparse Cholesky factorisation
# of linear response (lib/probes). SuiteSparse 5 ships no CMake package, hence the search.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(CHOLMOD::CHOLMOD UNKNOWN IMPORTED)
set_target_properties(CHOLMOD::CHOLMOD PROPERTIES IMPORTED_LOCATION ${CHOLMOD_LIBRARY}
                                                  INTERFACE_INCLUDE_DIRECTORIES ${CHOLMOD_INCLUDE_DIR})
# CHOLMOD's dense blocks run in the BLAS that libblas.so.3 names at run time. Debian's reference
# (netlib) BLAS makes linear response at N = 9261 about 7 times slower than OpenBLAS
# (docs/performance.md): say so where that is the one installed.
set(ANISOGRAN_RUNTIME_BLAS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libblas.so.3)
if(CMAKE_LIBRARY_ARCHITECTURE AND EXISTS ${ANISOGRAN_RUNTIME_BLAS})
  file(REAL_PATH ${ANISOGRAN_RUNTIME_BLAS} ANISOGRAN_RUNTIME_BLAS_FILE)
  if(ANISOGRAN_RUNTIME_BLAS_FILE MATCHES "/blas/libblas\\.so")
    message(WARNING "libblas.so.3 is the reference BLAS (${ANISOGRAN_RUNTIME_BLAS_FILE}): "
                    "linear response's factorisation will be about 7 times slower than with "
                    "OpenBLAS; scripts/setup.sh installs libopenblas0-serial")
  endif()
endif()

# Floating point: no contraction of a * b + c into a fused multiply-add, so that a build with
# -march=native computes the same IEEE operations, and the same numbers, as the portable one (GCC
# contracts by default in C++ wherever the target has FMA); and no errno from the math
# functions, which nothing reads and whose check keeps sqrt out of vectorised loops.
add_compile_options(-ffp-contract=off -fno-math-errno)
# -Wno-psabi: the cluster kernel (lib/engine/cluster_kernel.hpp) passes AVX registers to inline
# functions compiled for AVX-512 by attribute; GCC's note that such a call would change the ABI
# of a call from code without AVX concerns calls that never happen.
set(ANISOGRAN_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                       -Wno-psabi)
if(ANISOGRAN_NATIVE)
  add_compile_options(-march=native)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_subdirectory(lib)
add_subdirectory(tools)
if(ANISOGRAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ANISOGRAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
