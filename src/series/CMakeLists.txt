# Series algebra: trigonometric polynomials over coefficient rings.
bristlebot_stage(series
  SOURCES denominator_basis.cpp rational_function.cpp rings.cpp polynomial.cpp integer_basis.cpp truncated_series.cpp scaled_gaussian.cpp power_series.cpp zero_test.cpp coefficient_text.cpp
  DEPENDS model
  LINK bristlebot_flint)
