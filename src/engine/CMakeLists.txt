# Order-by-order expansion of a model; the exact Derivation and derived quantities.
bristlebot_stage(engine
  SOURCES expression_graph.cpp harmonic_growth.cpp derivation.cpp derived_quantities.cpp
  DEPENDS solve)
