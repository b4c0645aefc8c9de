# Benchmarks measure speed; they are never part of the test suite.
find_package(benchmark REQUIRED)
file(GLOB ANISOGRAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${ANISOGRAN_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE anisogran benchmark::benchmark)
  target_compile_options(${name} PRIVATE ${ANISOGRAN_WARNINGS})
endforeach()

# Optional, off by default (cmake/optional_hypre.cmake): hypre's BoomerAMG in bench_moduli.
include(${PROJECT_SOURCE_DIR}/cmake/optional_hypre.cmake)
anisogran_optional_hypre(bench_moduli)
