# The library (target `anisogran`) and the tools' layer above it (`anisogran_app`, which every
# tool links), built from one static library per folder so that each part of the paper can be
# built and tested on its own. Folders map to the paper:
#   core/      state, HDF5 format, provenance                         (infrastructure)
#   scene/     contact laws and effects a scene lists                (section 2, Eq. contactmodel)
#   measures/  coordination, stress, fabric, invariants              (sections 2.1-2.3)
#   engine/    neighbour search, force loop, integrator, deforming box, relaxation (sections 2-3)
#   interchange/ states for other programs: XDMF sidecars (ParaView), LAMMPS data and dump files
#   protocols/ the test procedures of section 3: compression, relaxation, undrained shear,
#              with series recording and progress reports
#   probes/    strain probes and linear-response moduli              (section 4)
#   model/     moduli relations, incremental model, fitting          (sections 4.3 and 5)
#   app/       what the tools share: the command line (CLI11, linked here only), output planning,
#              the start of a run on a packing state, run outputs and checkpoint options
function(anisogran_module name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(anisogran_${name} STATIC ${sources})
    target_include_directories(anisogran_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(anisogran_${name} PRIVATE ${ANISOGRAN_WARNINGS})
    target_link_libraries(anisogran_${name} PUBLIC ${ARGN})
  else()  # a module with headers only (or not written yet)
    add_library(anisogran_${name} INTERFACE)
    target_include_directories(anisogran_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(anisogran_${name} INTERFACE ${ARGN})
  endif()
endfunction()

anisogran_module(core Eigen3::Eigen hdf5::hdf5 yaml-cpp OpenMP::OpenMP_CXX)
target_include_directories(anisogran_core SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
# The column names and units of the tools' series: lib/core/columns.yaml (one source of truth, also
# read by the workflow's scripts) becomes the header anisogran/columns.hpp.
include(core/columns.cmake)
anisogran_generate_columns(${CMAKE_CURRENT_SOURCE_DIR}/core/columns.yaml
                           ${CMAKE_CURRENT_SOURCE_DIR}/core/columns.hpp.in
                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(anisogran_core PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
anisogran_module(scene anisogran_core)
# The paper's scene text is compiled in from config/scenes/paper.yaml (one source of truth).
file(READ ${PROJECT_SOURCE_DIR}/config/scenes/paper.yaml ANISOGRAN_PAPER_SCENE)
configure_file(scene/paper_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_scene.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/config/scenes/paper.yaml)
target_sources(anisogran_scene PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_scene.cpp)
anisogran_module(measures anisogran_scene)
anisogran_module(engine anisogran_measures)
anisogran_module(interchange anisogran_engine)
anisogran_module(packing anisogran_measures)
anisogran_module(protocols anisogran_interchange anisogran_packing)
anisogran_module(probes anisogran_protocols CHOLMOD::CHOLMOD)
anisogran_module(model anisogran_measures)  # path components: measures/invariants
# The paper's stated values are compiled in from config/paper_values.yaml (one source of truth,
# also read by the workflow's figures).
file(READ ${PROJECT_SOURCE_DIR}/config/paper_values.yaml ANISOGRAN_PAPER_VALUES)
configure_file(model/paper_values.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_values.cpp
               @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/config/paper_values.yaml)
target_sources(anisogran_model PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_values.cpp)

# The library: every part of the paper, with no command line in it.
add_library(anisogran INTERFACE)
target_link_libraries(anisogran INTERFACE anisogran_probes anisogran_model anisogran_packing)
# The tools' layer above it, the only one that links CLI11.
anisogran_module(app anisogran CLI11::CLI11)
