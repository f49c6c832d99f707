# Resonant models (issue 22): exact coefficients of van der Pol and Mathieu
# against hand derivations, published tables (DLMF 28.6.1; Andersen & Geer
# 1982) and a second method (DLMF 28.6's continued fraction), and the rings.
add_executable(resonance_tests test_resonance.cpp)
target_link_libraries(resonance_tests PRIVATE bristlebot_check bristlebot_engine doctest::doctest)
foreach(case van_der_pol_frequency mathieu_a1_dlmf mathieu_a1_continued_fraction rings_agree)
  bristlebot_doctest_case(resonance.${case} resonance_tests ${case})
  bristlebot_timeout(60 resonance.${case})
endforeach()
