# Exact algebraic checks of the engine (tests/check), the command line
# (tests/cli), and the benchmarks (tests/bench, target `benchmark`).
# Tests read the model and robot files of the source tree.
add_compile_definitions(BRISTLEBOT_DERIVATIONS_DIR="${PROJECT_SOURCE_DIR}/derivations")
# Every test target: the project's warnings (-Werror in CI), doctest
# (doctest-dev, the C++ test framework), and tests/support/ (shared checks).
find_package(doctest REQUIRED)
link_libraries(bristlebot_warnings doctest::doctest)
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
# One ctest case per doctest case. doctest exits 0 when -tc= matches no case,
# so a renamed or misspelt case would pass without running anything; its
# summary line "test cases: 0 |" fails the test instead.
# A test's time limit, given in seconds of the Release build: the sanitizer
# job, several times slower, scales every limit by BRISTLEBOT_TIMEOUT_SCALE
# (ctest cannot scale TIMEOUT properties itself).
function(bristlebot_timeout seconds)  # test names follow
  math(EXPR scaled "${seconds} * ${BRISTLEBOT_TIMEOUT_SCALE}")
  set_tests_properties(${ARGN} PROPERTIES TIMEOUT ${scaled})
endfunction()
function(bristlebot_doctest_case test_name executable doctest_case)
  add_test(NAME ${test_name} COMMAND ${executable} -tc=${doctest_case})
  set_tests_properties(${test_name} PROPERTIES FAIL_REGULAR_EXPRESSION "test cases: +0 [|]")
endfunction()

add_test(NAME architecture.layers COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_executable(check_paper check/check_paper.cpp)
target_link_libraries(check_paper PRIVATE bristlebot_check bristlebot_emit)
foreach(case zero_order first_order second_order mean_velocity tuning_matrix forcing_first_order reversal self_check_symbolic)
  bristlebot_doctest_case(paper.${case} check_paper ${case})
endforeach()

add_executable(check_residual check/check_residual.cpp)
target_link_libraries(check_residual PRIVATE bristlebot_check bristlebot_emit)
foreach(case residual_point_a residual_point_b exact_values rings_agree parity reversion numeric_rings)
  bristlebot_doctest_case(engine.${case} check_residual ${case})
endforeach()

add_executable(check_harmonic_growth check/check_harmonic_growth.cpp)
target_link_libraries(check_harmonic_growth PRIVATE bristlebot_check bristlebot_emit)
foreach(case growth_rates bound_holds means_only_agree)
  bristlebot_doctest_case(engine.${case} check_harmonic_growth ${case})
endforeach()

add_test(NAME cli.errors_help_determinism COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_errors.sh $<TARGET_FILE:bristlebot>)
# verify --model, derive --numeric and radius of every gallery model, BRISTLEBOT_DETERMINISM_RUNS runs each (ten; the sanitizer job sets 2), byte for byte.
add_test(NAME cli.model_determinism COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/model_determinism.sh $<TARGET_FILE:bristlebot> ${BRISTLEBOT_DETERMINISM_RUNS})
bristlebot_timeout(600 cli.model_determinism)
# A constant irrational at the point (sqrt(a) at a = 2): exact rings refuse in one line, --numeric and verify work.
add_test(NAME cli.irrational_constants COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/irrational_constants.sh $<TARGET_FILE:bristlebot>)
add_test(NAME cli.output_files COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_output.sh $<TARGET_FILE:bristlebot>
                                  ${PROJECT_SOURCE_DIR}/derivations/robots)
bristlebot_timeout(600 cli.output_files)

# `cmake --build build --target benchmark` runs the engine benchmark (tests/bench).
add_executable(bench_engine EXCLUDE_FROM_ALL bench/bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE bristlebot_check bristlebot_emit)
add_custom_target(benchmark COMMAND bench_engine 6 32 DEPENDS bench_engine USES_TERMINAL
  COMMENT "Engine benchmark (see docs/benchmarks.md)")
# Numeric rings against K (issue 6): time, peak memory, growth exponents.
# The exact rings against the code before FLINT (issue 13): set BRISTLEBOT_BASELINE to that binary
# to run both side by side (tests/bench/bench_rings.sh, docs/benchmarks.md).
add_dependencies(benchmark bristlebot)
add_custom_command(TARGET benchmark POST_BUILD
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_rings.sh $<TARGET_FILE:bristlebot> $ENV{BRISTLEBOT_BASELINE})

add_executable(bench_radius EXCLUDE_FROM_ALL bench/bench_radius.cpp)
target_link_libraries(bench_radius PRIVATE bristlebot_check bristlebot_emit)
add_dependencies(benchmark bench_radius)
add_custom_command(TARGET benchmark POST_BUILD COMMAND bench_radius)
# Resonant models against issue 22's speed targets (docs/benchmarks.md, "Resonance").
add_executable(bench_resonance EXCLUDE_FROM_ALL bench/bench_resonance.cpp)
target_link_libraries(bench_resonance PRIVATE bristlebot_check bristlebot_emit)
add_dependencies(benchmark bench_resonance)
add_custom_command(TARGET benchmark POST_BUILD COMMAND bench_resonance)
add_subdirectory(numerics)
add_subdirectory(emit)
add_subdirectory(verify)
add_subdirectory(radius)
add_subdirectory(physical)
add_subdirectory(model)
add_subdirectory(rings)
add_subdirectory(gallery)
add_subdirectory(resonance)
add_subdirectory(reliability)
add_subdirectory(docs)

add_executable(check_forced check/check_forced.cpp)
target_link_libraries(check_forced PRIVATE bristlebot_check bristlebot_emit)
foreach(case residual routes_agree)
  bristlebot_doctest_case(forced.${case} check_forced ${case})
endforeach()

add_executable(check_routes check/check_routes.cpp)
target_link_libraries(check_routes PRIVATE bristlebot_check bristlebot_app)
foreach(case eps_fixed_symbolic eps_fixed_point time_shift_symbolic time_shift_point reversal_amplitudes)
  bristlebot_doctest_case(routes.${case} check_routes ${case})
endforeach()

add_executable(check_appendix check/check_appendix.cpp)
target_link_libraries(check_appendix PRIVATE bristlebot_check bristlebot_emit)
foreach(case equilibrium jacobian characteristic_polynomial routh_hurwitz engine_operator)
  bristlebot_doctest_case(appendix.${case} check_appendix ${case})
endforeach()

# Issue 4's ratio: one periodic orbit against one evaluation of the generated series.
add_executable(bench_orbit_vs_series EXCLUDE_FROM_ALL bench/bench_orbit_vs_series.cpp)
target_link_libraries(bench_orbit_vs_series PRIVATE bristlebot_generated bristlebot_app)
add_dependencies(benchmark bench_orbit_vs_series)
add_custom_command(TARGET benchmark POST_BUILD COMMAND bench_orbit_vs_series)
# The emitter benchmark (tests/emit): generated code speed, emission times.
add_dependencies(benchmark bench_emit)
add_custom_command(TARGET benchmark POST_BUILD COMMAND bench_emit)

# The installed library and CMake package, used by examples/cpp (issue 15).
add_test(NAME install.consumer_project
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:bristlebot>)
bristlebot_timeout(300 install.consumer_project)
