# Physical robots, sweeps and plots (src/physical, `bristlebot sweep`).
add_executable(test_physical test_physical.cpp)
target_link_libraries(test_physical PRIVATE bristlebot_app)
target_compile_definitions(test_physical PRIVATE ROBOTS_DIR="${PROJECT_SOURCE_DIR}/derivations/robots"
                                                 DERIVATIONS_DIR="${PROJECT_SOURCE_DIR}/derivations")
foreach(case mapping speed_toothbrush speed_lab reversal_toothbrush reversal_lab)
  bristlebot_doctest_case(physical.${case} test_physical ${case})
  bristlebot_timeout(60 physical.${case})
endforeach()
add_test(NAME physical.cli_sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_sweep.sh $<TARGET_FILE:bristlebot>
                                         ${PROJECT_SOURCE_DIR}/derivations/robots)
bristlebot_timeout(300 physical.cli_sweep)
add_executable(test_process_map test_process_map.cpp)
target_link_libraries(test_process_map PRIVATE bristlebot_physical)
foreach(case results_in_order smallest_failure dead_worker)
  bristlebot_doctest_case(physical.process_map_${case} test_process_map ${case})
endforeach()
