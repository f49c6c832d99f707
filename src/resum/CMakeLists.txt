# Radius of convergence and Pade resummation.
bristlebot_stage(resum
  SOURCES coefficient_sequence.cpp pade.cpp radius_estimators.cpp radius_report.cpp
  DEPENDS emit numerics)
