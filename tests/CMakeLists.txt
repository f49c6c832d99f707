add_executable(scratch ${PROJECT_SOURCE_DIR}/src/cli/scratch_main.cpp)
target_link_libraries(scratch PRIVATE bristlebot_engine)
