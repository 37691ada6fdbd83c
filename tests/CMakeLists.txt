# lumbricus test suite: doctest, one main compiled once (an OBJECT library), one executable per
# test source, every TEST_CASE registered with ctest individually.
find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

option(LUMBRICUS_PACKAGE_TESTS "Test the installed and add_subdirectory packages" ON)

add_library(lumbricus_test_options INTERFACE)
target_link_libraries(lumbricus_test_options INTERFACE lumbricus_dev doctest::doctest)

add_library(lumbricus_test_main OBJECT test_main.cpp)
target_link_libraries(lumbricus_test_main PUBLIC lumbricus_test_options)

# The sanitizer build checks run-time behaviour; what is checked at compile time (the explicit
# instantiation of every member in test_instantiation, the compile-fail tests) runs once, in the
# normal build. test_instantiation alone is ~150 s of compiling under the sanitizers.
set(lumbricus_compile_time_tests test_instantiation)
file(GLOB_RECURSE lumbricus_test_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(src IN LISTS lumbricus_test_sources)
  get_filename_component(name ${src} NAME_WE)
  if(LUMBRICUS_SANITIZE AND name IN_LIST lumbricus_compile_time_tests)
    continue()
  endif()
  if(name STREQUAL "test_vehicle_files" AND NOT TARGET lumbricus_json)
    continue()  # vehicle files need nlohmann-json (scripts/install-deps.sh installs it)
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lumbricus_test_main lumbricus_test_options)
  if(name STREQUAL "test_vehicle_files")
    target_link_libraries(${name} PRIVATE lumbricus::json)
    target_compile_definitions(${name} PRIVATE
                               LUMBRICUS_DATA_DIR="${PROJECT_SOURCE_DIR}/data/vehicles")
  endif()
  lumbricus_use_pch(${name})
  doctest_discover_tests(${name} TEST_PREFIX "${name}: "
                         PROPERTIES ENVIRONMENT "LUMBRICUS_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}")
endforeach()

# Compile-fail tests: each source must fail to compile with the named static_assert message.
# Format of the first line of each file: // expect: <regular expression>
file(GLOB lumbricus_compile_fail_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp)
if(LUMBRICUS_SANITIZE)
  set(lumbricus_compile_fail_sources "")
endif()
foreach(src IN LISTS lumbricus_compile_fail_sources)
  get_filename_component(name ${src} NAME_WE)
  file(STRINGS ${src} first_line LIMIT_COUNT 1)
  string(REGEX REPLACE "^// expect: " "" expected "${first_line}")
  add_executable(compile_fail_${name} EXCLUDE_FROM_ALL ${src})
  target_link_libraries(compile_fail_${name} PRIVATE lumbricus_dev)
  lumbricus_use_pch(compile_fail_${name})
  add_test(NAME "compile_fail: ${name}"
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target compile_fail_${name})
  set_tests_properties("compile_fail: ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "${expected}"
                       RESOURCE_LOCK build_tree)
endforeach()

if(LUMBRICUS_PACKAGE_TESTS)
  set(pkg ${CMAKE_CURRENT_BINARY_DIR}/package)
  add_test(NAME "package: find_package consumer of the install tree"
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${CMAKE_BINARY_DIR}
            -DWORK=${pkg}/installed -DMODE=install
            -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)
  add_test(NAME "package: add_subdirectory consumer of the source tree"
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${CMAKE_BINARY_DIR}
            -DWORK=${pkg}/subdir -DMODE=subdir
            -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)
  add_test(NAME "package: consumer with a missing dependency fails in CMake"
    COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${CMAKE_BINARY_DIR}
            -DWORK=${pkg}/broken -DMODE=broken
            -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)
  set_tests_properties("package: consumer with a missing dependency fails in CMake" PROPERTIES
    PASS_REGULAR_EXPRESSION "Could not find a package configuration file provided by \"Eigen3\".*lumbricusConfig.cmake")
  set_tests_properties("package: find_package consumer of the install tree"
    "package: consumer with a missing dependency fails in CMake" PROPERTIES RESOURCE_LOCK install_tree)
endif()

# The README's usage example, extracted from README.md and compiled and run as a test.
file(READ ${PROJECT_SOURCE_DIR}/README.md lumbricus_readme)
string(REGEX MATCH "<!-- readme-example[^\n]*\n```cpp\n(.*)" _ "${lumbricus_readme}")
string(REGEX REPLACE "\n```.*" "\n" lumbricus_readme_code "${CMAKE_MATCH_1}")
if(NOT lumbricus_readme_code)
  message(FATAL_ERROR "README.md: no <!-- readme-example --> cpp block found")
endif()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp "${lumbricus_readme_code}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
add_executable(readme_example ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp)
target_link_libraries(readme_example PRIVATE lumbricus_dev)
lumbricus_use_pch(readme_example)
add_test(NAME "readme: usage example compiles and runs" COMMAND readme_example)

# The docs/ pages' examples (docs/*.md, "<!-- docs-example -->"): one TU, one ctest per page.
include(${CMAKE_CURRENT_SOURCE_DIR}/docs_examples.cmake)

# Hostile input, from outside: every case of tests/cli/hostile.table is one ctest (exit code,
# message, one-line usage errors, whole CSV rows, a timeout and a memory cap per case). The
# tools are examples: a build without them (the sanitizer pass of .ci/run, which sets
# LUMBRICUS_BUILD_EXAMPLES=OFF) has no such tests and says so.
if(TARGET maneuver AND TARGET crawl AND TARGET fig13_locomotion_maps)
  set(hostile_table ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile.table)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${hostile_table})
  file(STRINGS ${hostile_table} hostile_lines ENCODING UTF-8)
  foreach(line IN LISTS hostile_lines)
    if(line MATCHES "^#" OR NOT line MATCHES " @@ ")
      continue()
    endif()
    string(FIND "${line}" " @@ " cut)
    string(SUBSTRING "${line}" 0 ${cut} case_name)
    add_test(NAME "cli hostile: ${case_name}"
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile.sh $<TARGET_FILE_DIR:maneuver>
                     ${hostile_table} "${case_name}")
    set_tests_properties("cli hostile: ${case_name}" PROPERTIES TIMEOUT 90 SKIP_RETURN_CODE 77)
  endforeach()
else()
  message(STATUS "lumbricus: examples not built: the hostile-input CLI tests are skipped")
endif()

# Command-line tools, checked from outside: exit codes, one-line errors, CSV headers.
if(TARGET maneuver)
  set(cli ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
  function(lumbricus_cli_test name rc)
    cmake_parse_arguments(A "" "OUT;CSV;HEADER" "CMD" ${ARGN})
    add_test(NAME "cli: ${name}" COMMAND ${CMAKE_COMMAND} "-DCMD=${A_CMD}" -DRC=${rc}
             "-DOUT=${A_OUT}" "-DCSV=${A_CSV}" "-DHEADER=${A_HEADER}" -P ${cli})
  endfunction()
  set(m $<TARGET_FILE:maneuver>)
  set(tmp ${CMAKE_CURRENT_BINARY_DIR})
  lumbricus_cli_test("maneuver circle" 0 CMD ${m} --model surge-yaw --thrust 10,-5,0,0 --duration 60
                     --csv ${tmp}/m.csv OUT "circle diameter: 1\\.73[0-9]* m"
                     CSV ${tmp}/m.csv HEADER "t,x,y,z,phi,theta,psi,u,v,w,p,q,r")
  lumbricus_cli_test("maneuver dopri5 six-dof-quat" 0 CMD ${m} --model six-dof-quat
                     --thrust 1,1,0.5,0.5 --duration 5 --stepper dopri5 --rtol 1e-8 --atol 1e-10
                     --current 0.1,0,0 --initial 0.1,0,0,0,0,0.1 OUT "final state:")
  lumbricus_cli_test("maneuver unknown flag" 2 CMD ${m} --model surge --thrust 1,1,0,0 --duration 1 --bogus 3
                     OUT "--bogus")
  lumbricus_cli_test("maneuver bad model" 2 CMD ${m} --model boat --thrust 1,1,0,0 --duration 1 OUT "--model")
  lumbricus_cli_test("maneuver malformed thrust" 2 CMD ${m} --model surge --thrust 1,x,0,0 --duration 1
                     OUT "--thrust")
  lumbricus_cli_test("maneuver non-finite duration" 2 CMD ${m} --model surge --thrust 1,1,0,0 --duration inf
                     OUT "--duration")
  lumbricus_cli_test("maneuver negative dt" 2 CMD ${m} --model surge --thrust 1,1,0,0 --duration 1 --dt -0.1
                     OUT "--dt")
  lumbricus_cli_test("maneuver bad stepper" 2 CMD ${m} --model surge --thrust 1,1,0,0 --duration 1 --stepper rk9
                     OUT "--stepper")
  lumbricus_cli_test("maneuver missing thrust" 2 CMD ${m} --model surge --duration 1 OUT "--thrust")
  lumbricus_cli_test("maneuver trim circle" 0 CMD ${m} --trim --model surge-yaw --thrust 10,-5,0,0
                     OUT "diameter = 1\\.734[0-9]* m.*stable: yes")
  lumbricus_cli_test("maneuver trim at rest" 0 CMD ${m} --trim --model planar --thrust 0,0,0,0
                     OUT "steady state")
  lumbricus_cli_test("maneuver trim with duration" 2 CMD ${m} --trim --model surge --thrust 1,1,0,0 --duration 5
                     OUT "--duration")
  lumbricus_cli_test("maneuver short current" 2 CMD ${m} --model surge --thrust 1,1,0,0 --duration 1 --current 1,2
                     OUT "--current")
  # Actuators: the CSV keeps today's columns and appends the delivered thrust; bad values exit 2.
  lumbricus_cli_test("maneuver propeller csv" 0 CMD ${m} --model six-dof --actuators propeller
                     --thrust 10,-5,1,1 --duration 5 --csv ${tmp}/mp.csv OUT "delivered thrust: F_L="
                     CSV ${tmp}/mp.csv HEADER "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,F_L,F_R,F_F,F_B")
  lumbricus_cli_test("maneuver lag dopri5" 0 CMD ${m} --model planar --actuators lag --time-constant 0.3
                     --thrust 10,-5,0,0 --duration 5 --stepper dopri5 OUT "delivered thrust")
  lumbricus_cli_test("maneuver bad actuators" 2 CMD ${m} --model surge --thrust 1,1,0,0 --duration 1
                     --actuators jet OUT "--actuators")
  lumbricus_cli_test("maneuver bad time constant" 2 CMD ${m} --model surge --thrust 1,1,0,0 --duration 1
                     --actuators lag --time-constant -1 OUT "--time-constant")
  lumbricus_cli_test("maneuver time constant with ideal" 2 CMD ${m} --model surge --thrust 1,1,0,0
                     --duration 1 --time-constant 0.2 OUT "--time-constant")
  lumbricus_cli_test("maneuver bad max thrust" 2 CMD ${m} --model surge --thrust 1,1,0,0 --duration 1
                     --actuators propeller --max-thrust 0 OUT "--max-thrust")
  lumbricus_cli_test("maneuver actuators with cash-karp" 2 CMD ${m} --model surge --thrust 1,1,0,0
                     --duration 1 --actuators lag --stepper cash-karp OUT "--stepper")
  add_test(NAME "cli: maneuver saturated lag settles on the ideal 2,-2 circle"
           COMMAND ${CMAKE_COMMAND}
           "-DCMD_A=${m};--model;surge-yaw;--actuators;lag;--max-thrust;2;--thrust;10,-5,0,0;--duration;120"
           "-DCMD_B=${m};--model;surge-yaw;--thrust;2,-2,0,0;--duration;120"
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare_settled.cmake)
  if(TARGET lumbricus_json)
    set(remus ${PROJECT_SOURCE_DIR}/data/vehicles/remus100.json)
    lumbricus_cli_test("maneuver --vehicle remus100 cruise" 0 CMD ${m} --model surge --vehicle ${remus}
                       --thrust 3.86,0,0 --duration 60 OUT "u=1\\.543")
    lumbricus_cli_test("maneuver --vehicle trim" 0 CMD ${m} --trim --model six-dof --vehicle ${remus}
                       --thrust 3.86,0,0 OUT "hydrostatic trim: phi = ")
    lumbricus_cli_test("maneuver --vehicle thrust count" 2 CMD ${m} --model surge --vehicle ${remus}
                       --thrust 1,1,0,0 --duration 1 OUT "--thrust: needs exactly 3")
    lumbricus_cli_test("maneuver --vehicle bad file" 2 CMD ${m} --model surge
                       --vehicle ${PROJECT_SOURCE_DIR}/README.md --thrust 1 --duration 1
                       OUT "--vehicle: .*is not valid JSON")
  endif()
endif()
if(TARGET remus100_turn)
  lumbricus_cli_test("remus100 worked example (docs/vehicles.md)" 0 CMD $<TARGET_FILE:remus100_turn>
                     OUT "steady speed at X_prop = 3\\.86 N: 1\\.5436 m/s")
endif()
# Every tool command line shown in the README and docs/ runs (or, for a synopsis, names only
# flags that the tool's --help lists): the docs cannot advertise a flag a tool rejects.
if(TARGET maneuver)
  file(GLOB lumbricus_doc_pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
  add_test(NAME "readme: every command line shown in README.md and docs/ runs"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_commands.sh
                   $<TARGET_FILE_DIR:maneuver> ${PROJECT_SOURCE_DIR}/README.md ${lumbricus_doc_pages})
endif()
if(TARGET showcase)
  lumbricus_cli_test("showcase reproduces the paper" 0 CMD $<TARGET_FILE:showcase>
                     OUT "SurgeYaw \\(Eq\\. 4\\) +1\\.733 +1\\.734.*straight line\\): yes")
endif()
if(TARGET crawl)
  set(c $<TARGET_FILE:crawl>)
  lumbricus_cli_test("crawl paper gait" 0 CMD ${c} --segments 6 --modules 1 --anchoring 1 --relaxing 1
                     --csv ${CMAKE_CURRENT_BINARY_DIR}/c.csv OUT "period: 6 s"
                     CSV ${CMAKE_CURRENT_BINARY_DIR}/c.csv HEADER "t,head,tail,mean")
  lumbricus_cli_test("crawl impossible gait" 2 CMD ${c} --segments 2 --modules 1 --anchoring 1 --relaxing 2)
  lumbricus_cli_test("crawl bad efficiency" 2 CMD ${c} --segments 6 --modules 1 --anchoring 1 --relaxing 1
                     --efficiency 1.5 OUT "--efficiency")
  lumbricus_cli_test("crawl unknown flag" 2 CMD ${c} --segments 6 --modules 1 --anchoring 1 --relaxing 1 --x 1)
endif()
if(TARGET autopilot AND TARGET mission)
  set(ap $<TARGET_FILE:autopilot>)
  set(ms $<TARGET_FILE:mission>)
  set(tmp ${CMAKE_CURRENT_BINARY_DIR})
  set(cl_header "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,F_L,F_R,F_F,F_B,psi_ref,z_ref,u_ref")
  lumbricus_cli_test("autopilot heading and depth steps" 0 CMD ${ap} --model six-dof --heading 30
                     --depth 1 --speed 0.3 --duration 120 --noise 1 --csv ${tmp}/ap.csv --png ${tmp}/ap.png
                     OUT "heading: set-point 30 deg, rise time [0-9.]+ s.*final error -?0\\.[0-9]+ deg.*depth: set-point 1 m"
                     CSV ${tmp}/ap.csv HEADER "${cl_header}")
  lumbricus_cli_test("autopilot quaternion speed step" 0 CMD ${ap} --model six-dof-quat --speed 0.3
                     --duration 60 OUT "speed: set-point 0\\.3 m/s.*settling time \\(2 %\\) [0-9.]+ s")
  lumbricus_cli_test("autopilot heading on vertical" 2 CMD ${ap} --model vertical --heading 30 OUT "--heading")
  lumbricus_cli_test("autopilot nothing commanded" 2 CMD ${ap} --model planar OUT "--heading")
  # Actuator dynamics: lagged thrust and propellers settle heading and depth steps (settled to
  # 2 %, final errors below 1 deg and 0.1 m); closed_loop_checks.sh: the CSV's delivered thrust
  # keeps within --max-thrust, --vehicle data/vehicles/fang2021.json changes nothing, and a
  # vehicle file with other thrusters is allocated to them. The
  # propellers' steps run on the reduced models: their reaction torques roll the six-DOF robot.
  lumbricus_cli_test("autopilot lag actuators settle" 0 CMD ${ap} --model six-dof --heading 30
                     --depth 1 --actuators lag --time-constant 0.3 --max-thrust 8 --duration 120
                     --csv ${tmp}/ap_lag.csv
                     OUT "actuators lag.*heading: set-point 30 deg, rise time [0-9.]+ s, overshoot [-+.0-9e]+ %, settling time \\(2 %\\) [0-9.]+ s, final error -?(0\\.[0-9]+|[0-9.]+e-[0-9]+) deg.*depth: set-point 1 m, rise time [0-9.]+ s, overshoot [-+.0-9e]+ %, settling time \\(2 %\\) [0-9.]+ s, final error -?(0\\.0[0-9]*|[0-9.]+e-[0-9]+) m"
                     CSV ${tmp}/ap_lag.csv HEADER "${cl_header}")
  lumbricus_cli_test("autopilot propeller heading settles" 0 CMD ${ap} --model planar --heading -45
                     --speed 0.2 --actuators propeller --duration 150
                     OUT "actuators propeller.*speed: set-point 0\\.2 m/s, rise time [0-9.]+ s, overshoot [-+.0-9e]+ %, settling time \\(2 %\\) [0-9.]+ s, final error [-+.0-9e]+ m/s.*heading: set-point -45 deg, rise time [0-9.]+ s, overshoot [-+.0-9e]+ %, settling time \\(2 %\\) [0-9.]+ s, final error -?(0\\.[0-9]+|[0-9.]+e-[0-9]+) deg")
  lumbricus_cli_test("autopilot propeller depth settles" 0 CMD ${ap} --model vertical --depth 2
                     --speed 0.2 --actuators propeller --time-constant 0.2 --duration 150
                     OUT "actuators propeller.*depth: set-point 2 m, rise time [0-9.]+ s, overshoot [-+.0-9e]+ %, settling time \\(2 %\\) [0-9.]+ s, final error -?(0\\.0[0-9]*|[0-9.]+e-[0-9]+) m")
  # Nothing controls roll, and the propellers' reaction torques roll the six-DOF robot: said.
  lumbricus_cli_test("autopilot propeller roll warning" 0 CMD ${ap} --model six-dof --heading 20
                     --actuators propeller --duration 60 OUT "warning: the robot rolled to [0-9.]+ deg")
  lumbricus_cli_test("mission propeller actuators" 0 CMD ${ms} --waypoints "8,4,1" --model planar
                     --actuators propeller
                     --time-constant 0.2 --duration 200 OUT "actuators propeller.*all 1 waypoints reached")
  foreach(check IN ITEMS same-vehicle wide-vehicle no-heave any-count lag-limit propeller-limit)
    add_test(NAME "cli: autopilot and mission ${check}"
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/closed_loop_checks.sh
                     $<TARGET_FILE_DIR:autopilot> ${PROJECT_SOURCE_DIR} ${check})
  endforeach()
  lumbricus_cli_test("autopilot remus100 refused" 2 CMD ${ap} --heading 10
                     --vehicle ${PROJECT_SOURCE_DIR}/data/vehicles/remus100.json
                     OUT "--vehicle: .*cannot produce the pitch channel")
  lumbricus_cli_test("autopilot vehicle with lag refused" 2 CMD ${ap} --heading 10 --actuators lag
                     --vehicle ${PROJECT_SOURCE_DIR}/data/vehicles/fang2021.json
                     OUT "--actuators: lag and propeller model the paper's robot: not with --vehicle")
  # REMUS 100 (3 inputs: propeller, rudder force, stern-plane force): the planar mission
  # allocates speed and heading to its propeller and rudder, whose heading loop holds its
  # directionally unstable straight line.
  lumbricus_cli_test("mission remus100 planar" 0 CMD ${ms} --waypoints "20,20,0" --model planar
                     --speed 1 --vehicle ${PROJECT_SOURCE_DIR}/data/vehicles/remus100.json
                     --csv ${tmp}/ms_remus.csv OUT "all 1 waypoints reached"
                     CSV ${tmp}/ms_remus.csv
                     HEADER "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,F_0,F_1,F_2,psi_ref,z_ref,u_ref,wp")
  lumbricus_cli_test("autopilot bad noise seed" 2 CMD ${ap} --heading 10 --noise -3 OUT "--noise")
  lumbricus_cli_test("autopilot bad rate" 2 CMD ${ap} --heading 10 --rate 0 OUT "--rate")
  lumbricus_cli_test("autopilot unknown flag" 2 CMD ${ap} --heading 10 --gain 3 OUT "--gain")
  # A ';' inside a run_cli.cmake command would split it: the multi-waypoint runs are plain tests.
  add_test(NAME "cli: mission square reached" COMMAND ${ms} --waypoints "10,0,1;10,10,1;0,10,1"
           --current 0,0.05,0 --duration 300 --png ${tmp}/ms.png)
  set_tests_properties("cli: mission square reached" PROPERTIES PASS_REGULAR_EXPRESSION
                       "waypoint 3 \\(0, 10, 1\\): reached at [0-9.]+ s.*all 3 waypoints reached")
  add_test(NAME "cli: mission malformed waypoints" COMMAND ${ms} --waypoints "1,2;3,4,5")
  set_tests_properties("cli: mission malformed waypoints" PROPERTIES PASS_REGULAR_EXPRESSION
                       "mission: --waypoints: waypoint 1 needs X,Y,Z")
  lumbricus_cli_test("mission one waypoint with CSV" 0 CMD ${ms} --waypoints "5,5,0.5" --duration 120
                     --csv ${tmp}/ms.csv OUT "all 1 waypoints reached"
                     CSV ${tmp}/ms.csv HEADER "${cl_header},wp")
  lumbricus_cli_test("mission duration runs out" 1 CMD ${ms} --waypoints "50,0,0" --duration 20
                     OUT "ran out before waypoint 1")
  lumbricus_cli_test("mission missing waypoints" 2 CMD ${ms} --speed 0.3 OUT "--waypoints")
  lumbricus_cli_test("mission bad guidance" 2 CMD ${ms} --waypoints "1,2,3" --guidance pid OUT "--guidance")
  lumbricus_cli_test("mission vertical refused" 2 CMD ${ms} --waypoints "1,2,3" --model vertical OUT "--model")
endif()

# The API reference builds with every Doxygen warning an error: no undocumented public symbol
# (docs/Doxyfile.in; scripts/install-deps.sh installs doxygen).
if(DOXYGEN_FOUND AND NOT LUMBRICUS_SANITIZE)
  add_test(NAME "docs: the API reference has no undocumented public symbol"
           COMMAND Doxygen::doxygen ${PROJECT_BINARY_DIR}/docs/Doxyfile.check
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("docs: the API reference has no undocumented public symbol" PROPERTIES
                       FAIL_REGULAR_EXPRESSION "warning:|error:")
endif()

# README.md and docs/performance.md show the generated performance tables (peers, instruction
# counts, the targets of #16) exactly as scripts/update-performance-docs.py writes them from the
# stored results of the last benchmark run (docs/performance-data/); and that check fails on an
# edited table, a lost marker, a changed or incomplete stored result (performance_docs_check.py).
find_program(LUMBRICUS_PYTHON3 NAMES python3)
if(LUMBRICUS_PYTHON3)
  add_test(NAME "docs: the generated performance tables are what docs/performance-data gives"
           COMMAND ${LUMBRICUS_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/update-performance-docs.py
                   --check ${PROJECT_SOURCE_DIR})
  if(NOT LUMBRICUS_SANITIZE)  # Python only: the sanitizer pass adds nothing to it
    add_test(NAME "docs: the performance-table check fails on an edited table or result"
             COMMAND ${LUMBRICUS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/cli/performance_docs_check.py
                     ${PROJECT_SOURCE_DIR})
  endif()
endif()

# The floors of the house: every header includes only its own floor or below (layering.sh).
add_test(NAME "layering: every header includes only its own floor or below"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/layering.sh ${PROJECT_SOURCE_DIR}/include)
