# The linear operator of each order, per harmonic, and its closed-form inverse.
bristlebot_stage(solve
  SOURCES harmonic_operator.cpp
  DEPENDS series)
