# Benchmarks measure speed; they are never part of the test suite.
find_package(benchmark REQUIRED)
file(GLOB ANISOGRAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${ANISOGRAN_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE anisogran benchmark::benchmark)
  target_compile_options(${name} PRIVATE ${ANISOGRAN_WARNINGS})
endforeach()

# Optional: hypre's BoomerAMG as one more preconditioner in bench_moduli (Debian libhypre-dev; not
# installed by scripts/setup.sh, since nothing but this measurement uses it).
find_package(MPI QUIET COMPONENTS CXX)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
find_library(HYPRE_LIBRARY HYPRE)
if(MPI_CXX_FOUND AND HYPRE_INCLUDE_DIR AND HYPRE_LIBRARY)
  target_compile_definitions(bench_moduli PRIVATE ANISOGRAN_HAVE_HYPRE)
  target_include_directories(bench_moduli SYSTEM PRIVATE ${HYPRE_INCLUDE_DIR})
  target_link_libraries(bench_moduli PRIVATE ${HYPRE_LIBRARY} MPI::MPI_CXX)
else()
  message(STATUS "bench_moduli without BM_BoomerAmgCG (no hypre: apt-get install libhypre-dev)")
endif()
