# Builds and runs a tiny downstream project against lumbricus, as a user would.
#   MODE=install  install the build tree to a temporary prefix, find_package() it
#   MODE=subdir   add_subdirectory() the source tree
#   MODE=broken   find_package() with Eigen3 hidden: must fail in CMake with a clear message
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}")
  endif()
endfunction()
if(MODE STREQUAL "subdir")
  run(${CMAKE_COMMAND} -S ${SOURCE}/tests/package/subdir -B ${WORK}/build
      -DLUMBRICUS_SOURCE_DIR=${SOURCE} -DCMAKE_BUILD_TYPE=Release)
else()
  run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
  set(extra)
  if(MODE STREQUAL "broken")
    # Hide Debian's Eigen3 package: the consumer must stop in CMake, naming the dependency.
    set(extra -DCMAKE_IGNORE_PATH=/usr/share/eigen3/cmake)
  endif()
  run(${CMAKE_COMMAND} -S ${SOURCE}/tests/package/consumer -B ${WORK}/build
      -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release ${extra})
endif()
run(${CMAKE_COMMAND} --build ${WORK}/build --parallel 2)
run(${WORK}/build/consumer)
