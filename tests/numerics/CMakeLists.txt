# Numerics layer: ODE right-hand sides, checked integration, periodic orbits.
# Usable both via add_subdirectory(tests/numerics) from the top level and from
# an out-of-tree scratch project (BRISTLEBOT_ROOT locates the sources).
set(BRISTLEBOT_ROOT "${CMAKE_CURRENT_LIST_DIR}/../.." CACHE PATH "bristlebot source root")

if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()
find_package(Boost REQUIRED)  # header-only Boost.Odeint

file(GLOB BRISTLEBOT_NUMERICS_SOURCES CONFIGURE_DEPENDS "${BRISTLEBOT_ROOT}/src/numerics/*.cpp")
add_library(bristlebot_numerics STATIC ${BRISTLEBOT_NUMERICS_SOURCES})
target_include_directories(bristlebot_numerics PUBLIC "${BRISTLEBOT_ROOT}/src")
target_link_libraries(bristlebot_numerics PUBLIC Eigen3::Eigen Boost::headers)
target_compile_features(bristlebot_numerics PUBLIC cxx_std_17)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # The periodic-orbit timing targets assume optimized code.
  target_compile_options(bristlebot_numerics PUBLIC -O2)
endif()

foreach(t test_linearization test_periodic_orbit test_series_ngiven test_dimensional)
  add_executable(numerics_${t} "${CMAKE_CURRENT_LIST_DIR}/${t}.cpp")
  target_link_libraries(numerics_${t} PRIVATE bristlebot_numerics)
  add_test(NAME numerics_${t} COMMAND numerics_${t})
  set_tests_properties(numerics_${t} PROPERTIES TIMEOUT 120)
endforeach()

# Benchmark (not a test): median time of one periodic orbit to residual < 1e-12.
add_executable(bench_periodic_orbit "${BRISTLEBOT_ROOT}/tests/bench/bench_periodic_orbit.cpp")
target_link_libraries(bench_periodic_orbit PRIVATE bristlebot_numerics)
