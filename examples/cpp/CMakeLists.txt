# A project that uses the installed bristlebot library:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-example && ./build-example/mean_velocity
cmake_minimum_required(VERSION 3.16)
project(bristlebot_consumer LANGUAGES CXX)
find_package(bristlebot CONFIG REQUIRED)
add_executable(mean_velocity mean_velocity.cpp)
target_link_libraries(mean_velocity PRIVATE bristlebot::engine)
target_compile_definitions(mean_velocity PRIVATE MODELS_DIR="${bristlebot_DERIVATIONS_DIR}")
