# Every examples/*.cpp is one executable of the same name.
file(GLOB lumbricus_example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS lumbricus_example_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lumbricus::lumbricus lumbricus_warnings Threads::Threads)
  target_compile_definitions(${name} PRIVATE LUMBRICUS_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()
