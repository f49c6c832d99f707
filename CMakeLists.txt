cmake_minimum_required(VERSION 3.16)
project(bristlebot VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(BRISTLEBOT_BUILD_PYTHON "Build the Python module (python/, needs pybind11-dev, python3-dev, python3-numpy)" ON)
if(BRISTLEBOT_BUILD_PYTHON)
  # The static libraries are linked into the module, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac cln)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# The engine: model, series algebra, harmonic solve, derivation.
add_library(bristlebot_engine STATIC
  src/model/model.cpp
  src/model/model_library.cpp
  src/model/parameter_point.cpp
  src/series/denominator_basis.cpp
  src/series/rational_function.cpp
  src/series/rings.cpp
  src/series/sparse_polynomial.cpp
  src/series/scaled_gaussian.cpp
  src/series/power_series.cpp
  src/engine/expression_graph.cpp
  src/solve/harmonic_operator.cpp
  src/engine/derivation.cpp
  src/engine/derived_quantities.cpp
  src/engine/route_correspondence.cpp
  src/check/residual_check.cpp
  src/emit/canonical_print.cpp
  src/emit/json_writer.cpp
  src/emit/output_file.cpp
  src/emit/paper_errata.cpp
  src/emit/latex_document.cpp
  src/emit/cpp_code.cpp
)
target_include_directories(bristlebot_engine PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bristlebot_engine PUBLIC PkgConfig::GINAC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(bristlebot_engine PUBLIC
  BRISTLEBOT_DERIVATIONS_DIR="${PROJECT_SOURCE_DIR}/derivations"
  BRISTLEBOT_INSTALLED_DERIVATIONS_DIR="${CMAKE_INSTALL_PREFIX}/share/bristlebot/derivations")

# Radius of convergence and Pade resummation (bristlebot radius, tests/radius).
add_library(bristlebot_resum STATIC src/resum/coefficient_sequence.cpp src/resum/pade.cpp src/resum/radius_estimators.cpp src/resum/radius_report.cpp)
target_link_libraries(bristlebot_resum PUBLIC bristlebot_engine)

add_executable(bristlebot src/cli/main.cpp src/cli/common.cpp src/cli/derive_command.cpp src/cli/export_command.cpp src/cli/verify_command.cpp src/cli/sweep_command.cpp src/cli/radius_command.cpp)
target_link_libraries(bristlebot PRIVATE bristlebot_engine bristlebot_verify bristlebot_numerics bristlebot_physical bristlebot_resum CLI11::CLI11)

# Series vs integration (bristlebot verify); bristlebot_numerics is defined in tests/numerics.
add_library(bristlebot_verify STATIC src/verify/convergence.cpp)
target_link_libraries(bristlebot_verify PUBLIC bristlebot_engine bristlebot_numerics)

# Physical robots (SI units), frequency sweeps, gnuplot figures (`bristlebot sweep`).
find_package(Threads REQUIRED)
add_library(bristlebot_physical STATIC
  src/physical/robot.cpp
  src/physical/robot_file.cpp
  src/physical/physical_series.cpp
  src/physical/progress_bar.cpp
  src/physical/sweep.cpp
  src/physical/sweep_plot.cpp
  src/physical/gnuplot.cpp
)
target_link_libraries(bristlebot_physical PUBLIC bristlebot_engine bristlebot_numerics Threads::Threads)

install(TARGETS bristlebot RUNTIME DESTINATION bin)
install(FILES derivations/bristlebot.model derivations/bristlebot_forced.model derivations/modulated_pole.model DESTINATION share/bristlebot/derivations)
install(DIRECTORY derivations/robots DESTINATION share/bristlebot/derivations)

enable_testing()
add_subdirectory(tests)
if(BRISTLEBOT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
