# Every examples/*.cpp is one executable of the same name. What several examples share
# (support/*.cpp: one swimming run for every model and stepper, the trim) is compiled once, into
# lumbricus_example_support. All of them use the precompiled umbrella header (LUMBRICUS_PCH).
file(GLOB lumbricus_example_support_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(lumbricus_example_support STATIC ${lumbricus_example_support_sources})
target_link_libraries(lumbricus_example_support PUBLIC lumbricus_dev)
lumbricus_use_pch(lumbricus_example_support)

file(GLOB lumbricus_example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS lumbricus_example_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lumbricus_example_support)
  target_compile_definitions(${name} PRIVATE LUMBRICUS_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  lumbricus_use_pch(${name})
endforeach()
