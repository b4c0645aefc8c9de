# Each test_*.cpp is one GoogleTest executable, registered with CTest:
#   tests/lib/<module>/  one part of the library, against closed-form cases and conservation
#                        laws; links only that module (anisogran_<module>) and what it needs
#   tests/tools/         each tool's executable: outputs, errors, exit codes
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(anisogran_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp)
target_include_directories(anisogran_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(anisogran_test_support PUBLIC GTest::gtest)
target_compile_definitions(anisogran_test_support PUBLIC
  ANISOGRAN_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  ANISOGRAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Expensive inputs shared by the test processes of one ctest run (shared_inputs in
# support/test_support.hpp: packings that several TESTs of a suite start from, made by the first
# of them): kept in test-cache/, which the fixture test_cache empties at the start of every run, so
# that no input outlives the build that made it.
set(ANISOGRAN_TEST_CACHE ${CMAKE_BINARY_DIR}/test-cache)
add_test(NAME test_cache COMMAND ${CMAKE_COMMAND} -E rm -rf ${ANISOGRAN_TEST_CACHE})
set_tests_properties(test_cache PROPERTIES FIXTURES_SETUP test_cache)

function(anisogran_test source library)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${library} anisogran_test_support GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${ANISOGRAN_WARNINGS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900
                       ENVIRONMENT ANISOGRAN_TEST_CACHE=${ANISOGRAN_TEST_CACHE}
                       FIXTURES_REQUIRED test_cache)
endfunction()

foreach(module core scene packing measures engine interchange protocols probes model app)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/${module}/test_*.cpp)
  foreach(source ${sources})
    anisogran_test(${source} anisogran_${module})
  endforeach()
endforeach()

file(GLOB tool_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_*.cpp)
foreach(source ${tool_tests})
  anisogran_test(${source} anisogran)
  get_filename_component(name ${source} NAME_WE)
  add_dependencies(${name} ${ANISOGRAN_TOOL_NAMES})  # tool tests run bin/<tool> (often several)
endforeach()

# A GoogleTest executable that runs the built tools, registered with the given CTest properties
# (a label, a time limit, fixtures).
function(anisogran_labelled_test source)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE anisogran anisogran_test_support GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${ANISOGRAN_WARNINGS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_dependencies(${name} ${ANISOGRAN_TOOL_NAMES})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${ARGN})
endfunction()

# --- hard cases (label "hard"; docs/hard_cases.md) ---------------------------------------------
# Numerically hard inputs (near jamming, high compression, tiny probes, long shear, degenerate
# inputs, the model's edges, degenerate fits): each case asserts stability and a correct outcome,
# and has its own time limit so that nothing can hang. `ctest -L hard` runs them alone.
file(GLOB hard_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hard/test_*.cpp)
foreach(source ${hard_tests})
  anisogran_labelled_test(${source} TIMEOUT 120 LABELS hard FIXTURES_REQUIRED hard_inputs)
  get_filename_component(name ${source} NAME_WE)
  target_compile_definitions(${name} PRIVATE
    ANISOGRAN_HARD_INPUTS="${CMAKE_BINARY_DIR}/hard-inputs")
endforeach()
add_test(NAME hard_inputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hard/make_inputs.sh
                                  ${CMAKE_BINARY_DIR}/bin ${CMAKE_BINARY_DIR}/hard-inputs)
set_tests_properties(hard_inputs PROPERTIES TIMEOUT 120 LABELS hard FIXTURES_SETUP hard_inputs)

# --- LAMMPS (label "lammps"; tests/lammps/) ---------------------------------------------------
# LAMMPS (Debian package lammps, installed by scripts/setup.sh) runs on states that convert
# exports and must find measure's stress; each test is skipped where `lmp` is not on PATH.
# `ctest -L lammps` runs them alone.
file(GLOB lammps_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lammps/test_*.cpp)
foreach(source ${lammps_tests})
  anisogran_labelled_test(${source} TIMEOUT 300 LABELS lammps)
endforeach()

# --- ParaView (label "viewer") -------------------------------------------------------------------
# A jammed state's XDMF sidecar opened headless by pvpython (Debian package python3-paraview,
# about 0.5 GB: installed by `scripts/setup.sh --viewer` only); exit 77 (skipped) where pvpython
# is absent. The sidecar's XML and datasets are checked everywhere by ConvertTool.*
# (check_xdmf.py).
add_test(NAME xdmf_paraview
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/paraview_open.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(xdmf_paraview PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS viewer)

# --- setup (label "setup"; scripts/packages.txt) -------------------------------------------------
# One list of what the project needs: scripts/packages.txt, which scripts/setup.sh installs, against
# the REQUIRED finds of the CMake files (what build/CMakeCache.txt found), the commands and the
# Python modules of the tests and the workflow; each must come from a listed package (dpkg).
add_test(NAME setup_packages COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup/check_packages.py
                                     ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(setup_packages PROPERTIES TIMEOUT 60 LABELS setup)
# The library's layers (lib/CMakeLists.txt) held by every #include in lib/: no module includes
# one it does not link, and only the app layer includes CLI11.
add_test(NAME library_layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup/check_layers.py)
set_tests_properties(library_layers PROPERTIES TIMEOUT 60 LABELS setup)
# A configure with the opt-in parts asked for succeeds on any machine and names what it left out
# (a half-installed MPI, as Debian's lammps leaves it, never fails the configure step).
add_test(NAME configure_optional
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup/configure_optional.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(configure_optional PROPERTIES TIMEOUT 120 LABELS setup)

# --- workflow smoke test (owner: workflow; tests/workflow/smoke.sh) ------------------------------
# Runs the whole Snakemake DAG on config/tiny.yaml into a temporary folder and checks every
# output; exit 77 (skipped) while a tool is not built. Not RUN_SERIAL, which kept every other test
# waiting for both DAGs (about 3.5 of 8 minutes of a ctest -j2 run): their jobs share the cores
# with the library and tool tests. The lock keeps the two DAGs apart: run together, they left no
# core to anything else.
add_test(NAME workflow_smoke
         COMMAND ${PROJECT_SOURCE_DIR}/tests/workflow/smoke.sh ${CMAKE_BINARY_DIR})
set_tests_properties(workflow_smoke PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
                     RESOURCE_LOCK workflow_dag LABELS workflow)
# The same DAG on two realizations (config/tiny_ensemble.yaml): per-realization chains and fits,
# the means with standard errors the figures draw, the pooled fit with its realization scatter.
add_test(NAME workflow_ensemble
         COMMAND ${PROJECT_SOURCE_DIR}/tests/workflow/smoke.sh ${CMAKE_BINARY_DIR} --ensemble)
set_tests_properties(workflow_ensemble PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
                     RESOURCE_LOCK workflow_dag LABELS workflow)
# SLURM (label "slurm"; opt-in): a one-node SLURM cluster started for the test (munged,
# slurmctld, slurmd from a temporary folder, stopped on exit) runs config/tiny.yaml through
# workflow/profiles/slurm, and the results must equal a local-profile run's (compare_runs.py).
# Exit 77 (skipped, "SKIPPED: ..." on stderr) without the Debian packages slurm-wlm and munge
# (`scripts/setup.sh --slurm`) or without root. About 14 minutes on 2 cores (822 s beside a
# build, 2026-12-16); `ctest -L slurm` runs it alone, `ctest -LE slurm` leaves it out.
add_test(NAME workflow_slurm
         COMMAND ${PROJECT_SOURCE_DIR}/tests/workflow/slurm.sh ${CMAKE_BINARY_DIR})
set_tests_properties(workflow_slurm PROPERTIES TIMEOUT 3600 SKIP_RETURN_CODE 77
                     RUN_SERIAL TRUE LABELS slurm)
# Dry runs only (no tool is run; seconds): every shipped config plans its jobs, a misspelt key or a
# value out of range stops the workflow naming it (workflow/schemas/config.schema.yaml).
add_test(NAME workflow_config COMMAND ${PROJECT_SOURCE_DIR}/tests/workflow/dry_run.py)
set_tests_properties(workflow_config PROPERTIES TIMEOUT 300 LABELS workflow)
# The docs' config-key and figure tables follow the schema and workflow/figures.yaml.
add_test(NAME workflow_tables COMMAND ${PROJECT_SOURCE_DIR}/tests/workflow/check_tables.py)
set_tests_properties(workflow_tables PROPERTIES TIMEOUT 60 LABELS workflow)
# Column names from one source: no column name typed outside lib/core/columns.yaml, and
# docs/format.md's column table is the registry's.
add_test(NAME column_names COMMAND ${PROJECT_SOURCE_DIR}/tests/workflow/check_columns.py)
set_tests_properties(column_names PROPERTIES TIMEOUT 60 LABELS workflow)
# The presets' Table-1-against-cost comparison (workflow/scripts/presets.py) on made-up runs.
add_test(NAME workflow_presets COMMAND ${PROJECT_SOURCE_DIR}/tests/workflow/check_presets.py)
set_tests_properties(workflow_presets PROPERTIES TIMEOUT 60 LABELS workflow)
# The committed reference results (results/reference/<name>/: long runs kept with their
# provenance by workflow/scripts/keep_reference.py) are complete, parse, and come from an ancestor
# of HEAD; first the checker on a made-up run (tests/workflow/check_reference.py).
add_test(NAME reference_results COMMAND ${PROJECT_SOURCE_DIR}/tests/workflow/check_reference.py)
set_tests_properties(reference_results PROPERTIES TIMEOUT 60 LABELS workflow)
# The convergence-in-N table and figures (workflow/scripts/n_series.py) on made-up runs.
add_test(NAME workflow_n_series COMMAND ${PROJECT_SOURCE_DIR}/tests/workflow/check_n_series.py)
set_tests_properties(workflow_n_series PROPERTIES TIMEOUT 60 LABELS workflow)
# --- end of workflow smoke test ------------------------------------------------------------------
