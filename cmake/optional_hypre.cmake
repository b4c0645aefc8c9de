# Optional: hypre's BoomerAMG as one more preconditioner in bench_moduli (Debian libhypre-dev,
# which brings libopenmpi-dev). Nothing but that measurement uses it, so scripts/setup.sh does not
# install it and nothing is probed unless -DANISOGRAN_WITH_HYPRE=ON asks for it.
#
# Even when asked, a half-installed MPI never fails the configure step. Debian's lammps brings
# openmpi-bin (the mpicxx wrapper) without libopenmpi-dev (mpi.h); FindMPI then imports a target
# whose include folder does not exist and its try_compile is a hard CMake error, which QUIET does
# not silence. So the wrapper's include folders are checked for mpi.h before FindMPI runs.
function(anisogran_optional_hypre target)
  if(NOT ANISOGRAN_WITH_HYPRE)
    message(STATUS "Optional: ${target} without BM_BoomerAmgCG "
                   "(hypre is opt-in: -DANISOGRAN_WITH_HYPRE=ON, Debian libhypre-dev)")
    return()
  endif()
  set(missing "")
  find_program(ANISOGRAN_MPICXX NAMES mpicxx mpic++)
  set(mpi_headers_found FALSE)
  if(ANISOGRAN_MPICXX)
    execute_process(COMMAND ${ANISOGRAN_MPICXX} --showme:incdirs OUTPUT_VARIABLE incdirs
                    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
    if(rc EQUAL 0)
      separate_arguments(incdirs UNIX_COMMAND "${incdirs}")
      foreach(dir ${incdirs})
        if(EXISTS "${dir}/mpi.h")
          set(mpi_headers_found TRUE)
        endif()
      endforeach()
    endif()
  endif()
  if(mpi_headers_found)
    find_package(MPI QUIET COMPONENTS CXX)
  endif()
  if(NOT MPI_CXX_FOUND)
    list(APPEND missing "MPI for C++ (mpicxx and mpi.h: Debian libopenmpi-dev)")
  endif()
  find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
  find_library(HYPRE_LIBRARY HYPRE)
  if(NOT HYPRE_INCLUDE_DIR OR NOT HYPRE_LIBRARY)
    list(APPEND missing "hypre (HYPRE.h and libHYPRE: Debian libhypre-dev)")
  endif()
  if(missing)
    list(JOIN missing "; " missing_text)
    message(WARNING "ANISOGRAN_WITH_HYPRE=ON, but ${target} is built without BM_BoomerAmgCG: "
                    "missing ${missing_text}")
    return()
  endif()
  message(STATUS "Optional: ${target} with BM_BoomerAmgCG (hypre ${HYPRE_LIBRARY})")
  target_compile_definitions(${target} PRIVATE ANISOGRAN_HAVE_HYPRE)
  target_include_directories(${target} SYSTEM PRIVATE ${HYPRE_INCLUDE_DIR})
  target_link_libraries(${target} PRIVATE ${HYPRE_LIBRARY} MPI::MPI_CXX)
endfunction()
