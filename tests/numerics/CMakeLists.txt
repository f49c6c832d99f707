# Numerics layer: ODE right-hand sides, checked integration, periodic orbits.
foreach(t test_linearization test_periodic_orbit test_series_ngiven test_dimensional)
  add_executable(numerics_${t} ${t}.cpp)
  target_link_libraries(numerics_${t} PRIVATE bristlebot_app)  # the paper's hand-written systems
  add_test(NAME numerics_${t} COMMAND numerics_${t})
  bristlebot_timeout(120 numerics_${t})
endforeach()

# Benchmark (not a test): median time of one periodic orbit to residual < 1e-12.
add_executable(bench_periodic_orbit ${PROJECT_SOURCE_DIR}/tests/bench/bench_periodic_orbit.cpp)
target_link_libraries(bench_periodic_orbit PRIVATE bristlebot_app)
