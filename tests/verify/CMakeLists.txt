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
# Resonant gallery models (issue 22): `verify --model NAME` with the default
# options (order 2, eta 0.2 .. 0.025): orbit, harmonics and constants against
# the series, and for Mathieu |det(M - I)| at the series' a. Exit 0 = passed.
foreach(m van_der_pol mathieu duffing_resonance duffing_backbone rayleigh)
  add_test(NAME verify_resonant_${m} COMMAND bristlebot verify --model ${m})
  set_tests_properties(verify_resonant_${m} PROPERTIES LABELS resonance)
  bristlebot_timeout(60 verify_resonant_${m})
endforeach()
# Data of the response-curve figure (docs/numerics.md):
# `cmake --build B --target duffing_response_figure`.
add_executable(duffing_response_figure EXCLUDE_FROM_ALL duffing_response_figure.cpp)
target_link_libraries(duffing_response_figure PRIVATE bristlebot_verify)
