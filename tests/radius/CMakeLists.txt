# Radius of convergence and Pade resummation (src/resum, `bristlebot radius`).
add_executable(test_radius test_radius.cpp)
target_link_libraries(test_radius PRIVATE bristlebot_resum bristlebot_app)
foreach(case known_radius bristlebot)
  bristlebot_doctest_case(radius.${case} test_radius ${case})
  bristlebot_timeout(60 radius.${case})
endforeach()
add_test(NAME radius.cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_radius.sh $<TARGET_FILE:bristlebot>)
bristlebot_timeout(60 radius.cli)
# Data of the figure in docs/radius.md: `cmake --build B --target radius_figure`.
add_executable(radius_figure EXCLUDE_FROM_ALL radius_figure.cpp)
target_link_libraries(radius_figure PRIVATE bristlebot_resum bristlebot_app)
