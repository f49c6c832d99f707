# Series vs direct integration (src/verify, `bristlebot verify`). Each case
# takes well under a second (engine in exact arithmetic, one orbit ~0.2-1 ms).
add_executable(verify_test_convergence test_convergence.cpp)
target_link_libraries(verify_test_convergence PRIVATE bristlebot_app)
foreach(K 1 2 3 4 6)
  bristlebot_doctest_case(verify_order_${K} verify_test_convergence order_${K})
  bristlebot_timeout(60 verify_order_${K})
endforeach()
add_test(NAME verify_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_verify.sh $<TARGET_FILE:bristlebot>)
bristlebot_timeout(60 verify_cli)
