# Series against direct integration: observed convergence orders.
bristlebot_stage(verify
  SOURCES convergence.cpp
  DEPENDS check emit numerics)
