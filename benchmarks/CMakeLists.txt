# lumbricus benchmarks (Google Benchmark). Not tests: nothing here asserts a timing.
#   lumbricus_benchmarks  the suite (derivatives, rk4 / dopri5 steps, the hand-written baseline,
#                         actuated steps, thrust allocation,
#                         the closed-loop tick (sensors, guidance, autopilots, allocation),
#                         the real-time loop, the circle manoeuvre, sizeof table)
#   lumbricus_circle      the circle manoeuvre as JSON (constants, final states, timings) for the
#                         peer script benchmarks/peers/run_peers.py
#   lumbricus_icount      the suite's loops (common.hpp) a fixed number of times, bracketed by
#                         callgrind client requests: instructions per call, library and
#                         baseline (benchmarks/icount.py runs it under valgrind)
# Run them with scripts/run-benchmarks.sh.
find_package(benchmark REQUIRED)

# -O3 on these targets only (nothing is exported). -march=native is opt-in: it changes Eigen's
# vectorisation and alignment, so numbers taken with it are not comparable to a default build.
option(LUMBRICUS_BENCHMARK_NATIVE "Compile the benchmarks with -march=native" OFF)

add_library(lumbricus_benchmark_options INTERFACE)
target_link_libraries(lumbricus_benchmark_options INTERFACE lumbricus::lumbricus lumbricus_warnings
                      benchmark::benchmark Threads::Threads)
target_compile_options(lumbricus_benchmark_options INTERFACE -O3)
if(LUMBRICUS_BENCHMARK_NATIVE)
  target_compile_options(lumbricus_benchmark_options INTERFACE -march=native)
  target_compile_definitions(lumbricus_benchmark_options INTERFACE LUMBRICUS_BENCHMARK_NATIVE=1)
endif()

add_executable(lumbricus_benchmarks main.cpp bench_models.cpp bench_loop.cpp bench_actuators.cpp
                                   bench_closed_loop.cpp)
target_link_libraries(lumbricus_benchmarks PRIVATE lumbricus_benchmark_options)

add_executable(lumbricus_circle circle.cpp)
target_link_libraries(lumbricus_circle PRIVATE lumbricus_benchmark_options)

add_executable(lumbricus_icount icount.cpp)
target_link_libraries(lumbricus_icount PRIVATE lumbricus_benchmark_options)

# With the tests: the suite's start-up checks (every hand-written baseline agrees with the
# library, rk4 and controlled dopri5; the sizeof table; the circle manoeuvre), no timing.
if(LUMBRICUS_BUILD_TESTS)
  add_test(NAME "benchmarks: start-up checks (baselines agree with the library)"
           COMMAND lumbricus_benchmarks --benchmark_filter=^$)
  set_tests_properties("benchmarks: start-up checks (baselines agree with the library)"
                       PROPERTIES FAIL_REGULAR_EXPRESSION "disagrees")
  # The counted loops agree between library and baseline (no valgrind needed: the client
  # requests are no-ops), and, where valgrind is installed, the counting itself works: every
  # measurement dumped, positive, 2n calls ~ twice n calls (benchmarks/icount.py --check).
  add_test(NAME "benchmarks: icount loops agree with the baselines" COMMAND lumbricus_icount 50)
  set_tests_properties("benchmarks: icount loops agree with the baselines"
                       PROPERTIES FAIL_REGULAR_EXPRESSION "DISAGREES|disagree")
  find_program(LUMBRICUS_VALGRIND NAMES valgrind)
  find_program(LUMBRICUS_ICOUNT_PYTHON3 NAMES python3)
  if(LUMBRICUS_VALGRIND AND LUMBRICUS_ICOUNT_PYTHON3 AND NOT LUMBRICUS_SANITIZE)
    add_test(NAME "benchmarks: callgrind counts every icount loop (positive, linear in n)"
             COMMAND ${LUMBRICUS_ICOUNT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/icount.py
                     $<TARGET_FILE:lumbricus_icount> --calls 50 --check --valgrind
                     ${LUMBRICUS_VALGRIND} --out ${CMAKE_CURRENT_BINARY_DIR}/icount-check)
  endif()
  # ... and the check fails when nothing is counted (the driver run natively: no dumps).
  if(LUMBRICUS_ICOUNT_PYTHON3)
    add_test(NAME "benchmarks: icount.py --check fails without callgrind counts"
             COMMAND ${LUMBRICUS_ICOUNT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/icount.py
                     $<TARGET_FILE:lumbricus_icount> --calls 5 --check --valgrind
                     ${CMAKE_CURRENT_SOURCE_DIR}/icount_no_callgrind.sh --out
                     ${CMAKE_CURRENT_BINARY_DIR}/icount-nocount)
    set_tests_properties("benchmarks: icount.py --check fails without callgrind counts"
                         PROPERTIES PASS_REGULAR_EXPRESSION "no callgrind dump for")
  endif()
endif()
