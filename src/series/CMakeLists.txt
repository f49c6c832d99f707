# Series algebra: trigonometric polynomials over coefficient rings.
bristlebot_stage(series
  SOURCES denominator_basis.cpp rational_function.cpp rings.cpp sparse_polynomial.cpp scaled_gaussian.cpp power_series.cpp
  DEPENDS model)
