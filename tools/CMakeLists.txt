# One executable per folder: tools/<name>/main.cpp -> bin/<name>.
file(GLOB ANISOGRAN_TOOL_MAINS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/main.cpp)
foreach(main ${ANISOGRAN_TOOL_MAINS})
  get_filename_component(dir ${main} DIRECTORY)
  get_filename_component(name ${dir} NAME)
  add_executable(${name} ${main})
  target_link_libraries(${name} PRIVATE anisogran_app)
  target_compile_options(${name} PRIVATE ${ANISOGRAN_WARNINGS})
  list(APPEND ANISOGRAN_TOOL_NAMES ${name})
endforeach()
set(ANISOGRAN_TOOL_NAMES ${ANISOGRAN_TOOL_NAMES} PARENT_SCOPE)
# `cmake --build build --target tools`: the executables only (scripts/reproduce.sh needs no
# tests or benchmarks, which take most of a cold build)
add_custom_target(tools DEPENDS ${ANISOGRAN_TOOL_NAMES})
