# Resonant models (issue 22): exact coefficients of van der Pol and Mathieu
# against hand derivations, published tables (DLMF 28.6.1; Andersen & Geer
# 1982) and a second method (DLMF 28.6's continued fraction), and the rings.
add_executable(resonance_tests test_resonance.cpp)
target_link_libraries(resonance_tests PRIVATE bristlebot_check bristlebot_engine doctest::doctest)
foreach(case van_der_pol_frequency mathieu_a1_dlmf mathieu_a1_continued_fraction rings_agree)
  bristlebot_doctest_case(resonance.${case} resonance_tests ${case})
  bristlebot_timeout(60 resonance.${case})
  set_tests_properties(resonance.${case} PROPERTIES LABELS resonance)
endforeach()
# The solved constants in every export (C++ compiled and run, sympy imported,
# MATLAB run in Octave, Wolfram and LaTeX parsed) against the published
# values; --numeric and radius of a constant (Andersen & Geer 1982).
# /usr/bin/python3 (python3-sympy), as tests/emit does.
if(EXISTS /usr/bin/python3)
  add_test(NAME resonance.constant_exports
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_constant_exports.py $<TARGET_FILE:bristlebot>
                   ${CMAKE_CURRENT_BINARY_DIR}/constant_exports)
  add_test(NAME resonance.constant_numeric_radius
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_constant_numeric.py $<TARGET_FILE:bristlebot>)
  foreach(t constant_exports constant_numeric_radius)
    set_tests_properties(resonance.${t} PROPERTIES LABELS resonance)
    bristlebot_timeout(120 resonance.${t})
  endforeach()
endif()
