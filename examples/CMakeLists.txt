# Every examples/*.cpp is one executable of the same name, sharing one precompiled umbrella
# header (option LUMBRICUS_PCH).
if(LUMBRICUS_PCH)
  add_library(lumbricus_example_pch OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch.cpp)
  target_link_libraries(lumbricus_example_pch PRIVATE lumbricus::lumbricus lumbricus_warnings
                        Threads::Threads)
  target_precompile_headers(lumbricus_example_pch PRIVATE <lumbricus/lumbricus.hpp>)
endif()
file(GLOB lumbricus_example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS lumbricus_example_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lumbricus::lumbricus lumbricus_warnings Threads::Threads)
  target_compile_definitions(${name} PRIVATE LUMBRICUS_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  if(TARGET lumbricus_example_pch)
    target_precompile_headers(${name} REUSE_FROM lumbricus_example_pch)
  endif()
endforeach()
