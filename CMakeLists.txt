cmake_minimum_required(VERSION 3.20)
project(lumbricus VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only dynamics of an earthworm-inspired multi-mode underwater robot")

include(GNUInstallDirs)

set(LUMBRICUS_IS_TOP_LEVEL OFF)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(LUMBRICUS_IS_TOP_LEVEL ON)
endif()

option(LUMBRICUS_BUILD_TESTS "Build the lumbricus test suite" ${LUMBRICUS_IS_TOP_LEVEL})
option(LUMBRICUS_BUILD_EXAMPLES "Build the lumbricus examples" ${LUMBRICUS_IS_TOP_LEVEL})
option(LUMBRICUS_BUILD_BENCHMARKS "Build the lumbricus benchmarks" ${LUMBRICUS_IS_TOP_LEVEL})
option(LUMBRICUS_INSTALL "Generate the lumbricus install rules" ${LUMBRICUS_IS_TOP_LEVEL})
option(LUMBRICUS_PCH "Precompile the umbrella header for the tests and examples" ON)

# Python bindings (python/): ON by default when this is the top-level project and an
# interpreter with numpy and pybind11 is found (cmake/lumbricusPython.cmake), quietly OFF
# otherwise; asking for ON without them is an error.
if(LUMBRICUS_IS_TOP_LEVEL)
  include(cmake/lumbricusPython.cmake)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

add_library(lumbricus INTERFACE)
add_library(lumbricus::lumbricus ALIAS lumbricus)
target_compile_features(lumbricus INTERFACE cxx_std_20)
target_include_directories(lumbricus INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lumbricus INTERFACE Eigen3::Eigen Boost::headers)

# Optional: vehicle files (include/lumbricus/external/json/), target lumbricus::json, when
# nlohmann-json (Debian nlohmann-json3-dev) is found. Never part of the main umbrella.
find_package(nlohmann_json 3 QUIET)
if(nlohmann_json_FOUND)
  add_library(lumbricus_json INTERFACE)
  add_library(lumbricus::json ALIAS lumbricus_json)
  set_target_properties(lumbricus_json PROPERTIES EXPORT_NAME json)
  target_link_libraries(lumbricus_json INTERFACE lumbricus nlohmann_json::nlohmann_json)
endif()

if(LUMBRICUS_IS_TOP_LEVEL)
  # Warnings for the project's own targets only; never exported to consumers.
  add_library(lumbricus_warnings INTERFACE)
  target_compile_options(lumbricus_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
                         -Wno-deprecated-declarations
                         # GCC 12 false positives on copies of odeint steppers holding Eigen states
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized> -Wno-uninitialized)
  find_package(Threads REQUIRED)

  # What every own executable (tests, examples) compiles with: the library, the warnings and,
  # with LUMBRICUS_SANITIZE, AddressSanitizer + UBSan.
  option(LUMBRICUS_SANITIZE "Build the tests and examples with AddressSanitizer and UBSan" OFF)
  add_library(lumbricus_dev INTERFACE)
  target_link_libraries(lumbricus_dev INTERFACE lumbricus::lumbricus lumbricus_warnings
                        Threads::Threads)
  # An optimisation flag for the tests and examples that replaces the build type's (empty: the
  # build type's). scripts/run-tests.sh sets -O1: the tests check the same numbers at any level
  # (no -ffast-math, no -march), and -O1 compiles in less CPU time than -O3 (both at once on
  # one machine: test_actuators 22 %, test_control 12 %). The benchmarks (-O3) and the Python
  # module (-O2/-O3) keep their own flags. Ignored with LUMBRICUS_SANITIZE (see below).
  set(LUMBRICUS_DEV_OPTIMIZATION "" CACHE STRING
      "Optimisation flag of the tests and examples, e.g. -O1 (empty: the build type's)")
  if(LUMBRICUS_DEV_OPTIMIZATION AND NOT LUMBRICUS_SANITIZE)
    target_compile_options(lumbricus_dev INTERFACE ${LUMBRICUS_DEV_OPTIMIZATION})
  endif()
  # -Og -g1 by default: sanitizer builds of this template-heavy code are slow to compile; with
  # GCC, -Og compiles ~30 % faster than -O1 (test_models) and no slower than -O0 (test_actuators
  # 77 vs 75 s), runs the suite nearly as fast and keeps the reports readable. .ci/run uses
  # clang++-14 at -O0 instead (test_actuators 32 s).
  set(LUMBRICUS_SANITIZE_OPTIMIZATION "-Og" CACHE STRING
      "Optimisation flag of the tests and examples with LUMBRICUS_SANITIZE")
  if(LUMBRICUS_SANITIZE)
    target_compile_options(lumbricus_dev INTERFACE ${LUMBRICUS_SANITIZE_OPTIMIZATION} -g1
                           -fsanitize=address,undefined
                           -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    target_link_options(lumbricus_dev INTERFACE -fsanitize=address,undefined)
    target_compile_definitions(lumbricus_dev INTERFACE LUMBRICUS_SANITIZED=1)
  endif()

  # One precompiled umbrella header (Eigen + Boost.Odeint + lumbricus) for the tests and the
  # examples alike: parsing it is ~7 s, most of a small translation unit's compile time.
  # Targets use it with lumbricus_use_pch(target).
  # The header also declares the analysis headers' dynamic-size Eigen decompositions `extern
  # template` (cmake/eigen_instances.hpp): they compile once, in lumbricus_dev_eigen, which every
  # target using the PCH links.
  if(LUMBRICUS_PCH AND (LUMBRICUS_BUILD_TESTS OR LUMBRICUS_BUILD_EXAMPLES))
    add_library(lumbricus_dev_eigen STATIC cmake/eigen_instances.cpp)
    target_link_libraries(lumbricus_dev_eigen PRIVATE lumbricus_dev)
    if(LUMBRICUS_BUILD_PYTHON AND NOT LUMBRICUS_SANITIZE)
      # The Python module links this one copy too (python/CMakeLists.txt): position-independent,
      # hidden like the module's symbols and at -O3 like its sweeps (the same results at any
      # level; one compile of ~40 s instead of two).
      set_target_properties(lumbricus_dev_eigen PROPERTIES POSITION_INDEPENDENT_CODE ON
                            CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
      set_source_files_properties(cmake/eigen_instances.cpp PROPERTIES COMPILE_OPTIONS -O3)
    endif()
    add_library(lumbricus_dev_pch OBJECT cmake/pch.cpp)
    target_link_libraries(lumbricus_dev_pch PRIVATE lumbricus_dev)
    target_precompile_headers(lumbricus_dev_pch PRIVATE
                              ${CMAKE_CURRENT_SOURCE_DIR}/cmake/eigen_instances.hpp
                              <lumbricus/lumbricus.hpp>)
  endif()
  function(lumbricus_use_pch target)
    if(TARGET lumbricus_dev_pch)
      target_precompile_headers(${target} REUSE_FROM lumbricus_dev_pch)
      target_link_libraries(${target} PRIVATE lumbricus_dev_eigen)
    endif()
  endfunction()
endif()

if(LUMBRICUS_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  # The documents the headers cite (docs/theory.md, ...) ship with them.
  install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
  install(DIRECTORY data/vehicles DESTINATION ${CMAKE_INSTALL_DATADIR}/lumbricus)
  install(TARGETS lumbricus EXPORT lumbricusTargets)
  install(EXPORT lumbricusTargets NAMESPACE lumbricus::
          DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/lumbricus)
  if(TARGET lumbricus_json)
    # A separate export set: consumers load it (and find nlohmann_json) only when they ask for
    # the json component: find_package(lumbricus COMPONENTS json).
    install(TARGETS lumbricus_json EXPORT lumbricusJsonTargets)
    install(EXPORT lumbricusJsonTargets NAMESPACE lumbricus::
            DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/lumbricus)
  endif()
  configure_package_config_file(cmake/lumbricusConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/lumbricusConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/lumbricus)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lumbricusConfigVersion.cmake
    COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lumbricusConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/lumbricusConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/lumbricus)
endif()

# The API reference (Doxygen): target `docs` writes build/docs/api/html; the test suite checks
# that it builds with every warning an error (no undocumented public symbol).
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(LUMBRICUS_DOCS_DIR ${CMAKE_CURRENT_BINARY_DIR}/docs/api)
  set(LUMBRICUS_DOCS_WARN_AS_ERROR NO)
  configure_file(docs/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/docs/Doxyfile @ONLY)
  set(LUMBRICUS_DOCS_WARN_AS_ERROR FAIL_ON_WARNINGS)
  set(LUMBRICUS_DOCS_DIR ${CMAKE_CURRENT_BINARY_DIR}/docs/api-check)
  configure_file(docs/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/docs/Doxyfile.check @ONLY)
  add_custom_target(docs COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/docs/Doxyfile
                    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                    COMMENT "API reference: ${CMAKE_CURRENT_BINARY_DIR}/docs/api/html/index.html")
endif()

# Examples first: the test suite checks the command-line tools from outside.
if(LUMBRICUS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(LUMBRICUS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LUMBRICUS_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(LUMBRICUS_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
