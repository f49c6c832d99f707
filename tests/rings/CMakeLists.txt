# Golden files of the exact rings (tests/rings/golden, written by the code
# before the FLINT rings): same exact values after the rewrite.
add_executable(test_rings_golden test_golden.cpp)
target_link_libraries(test_rings_golden PRIVATE bristlebot_emit)
target_compile_definitions(test_rings_golden PRIVATE GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
foreach(case point1_order8 point1_order16 point1_order32 point2_order8 point2_order24 omega_symbolic_order6
             symbolic_order4 symbolic_order6)
  bristlebot_doctest_case(rings.golden_${case} test_rings_golden ${case})
  bristlebot_timeout(300 rings.golden_${case})
endforeach()

# The reversal series at a rational point against the symbolic route (exact
# equality of every delta_p: detects errors, not only change).
add_executable(test_reversal_paths test_reversal_paths.cpp)
target_link_libraries(test_reversal_paths PRIVATE bristlebot_engine)
target_compile_definitions(test_reversal_paths PRIVATE ODD_ORDERS_MODEL="${CMAKE_CURRENT_SOURCE_DIR}/odd_orders.model")
foreach(case bristlebot_tuned bristlebot_forced shaken_floor odd_orders)
  bristlebot_doctest_case(rings.reversal_two_routes_${case} test_reversal_paths ${case})
  bristlebot_timeout(600 rings.reversal_two_routes_${case})
endforeach()

# The zero test as a proof (src/series/zero_test.h): identities, values a
# hair away from 0, undecidable quantities refused, certified doubles.
add_executable(test_zero_test test_zero_test.cpp)
target_link_libraries(test_zero_test PRIVATE bristlebot_series)
foreach(case identities nonzero_values undecided_refused certified_values)
  bristlebot_doctest_case(rings.zero_test_${case} test_zero_test ${case})
endforeach()

# Issue 25: the symbolic ring's texts written from the FLINT form against the
# GiNaC route (canonical_string), byte for byte, on the gallery's models.
add_executable(test_coefficient_text test_coefficient_text.cpp)
target_link_libraries(test_coefficient_text PRIVATE bristlebot_emit)
foreach(case gallery_symbolic partly_numeric json_document)
  bristlebot_doctest_case(rings.coefficient_text_${case} test_coefficient_text ${case})
  bristlebot_timeout(600 rings.coefficient_text_${case})
endforeach()

# Issue 25: the Cauchy product kernels of TrigPoly (index lists, lattices)
# against the naive loop of their specification, bit for bit, and exactly
# against the convolution.
add_executable(test_trig_poly test_trig_poly.cpp)
target_link_libraries(test_trig_poly PRIVATE bristlebot_series)
foreach(case bit_identical_to_the_specification exact_convolution)
  bristlebot_doctest_case(rings.trig_poly_${case} test_trig_poly ${case})
endforeach()

# Issue 25, session 9: sums of fractions over different denominators (the
# zero decisions, moves, parts and products).
add_executable(test_rational_function test_rational_function.cpp)
target_link_libraries(test_rational_function PRIVATE bristlebot_series)
foreach(case sums_across_denominators fraction_by_fraction)
  bristlebot_doctest_case(rings.rational_function_${case} test_rational_function ${case})
endforeach()

# ScaledGaussian::reduced, the cancellation of each solved coefficient in the
# exact ring at a rational point (ExactRing::reduce).
add_executable(test_scaled_gaussian test_scaled_gaussian.cpp)
target_link_libraries(test_scaled_gaussian PRIVATE bristlebot_series)
bristlebot_doctest_case(rings.scaled_gaussian_reduced test_scaled_gaussian reduced)
