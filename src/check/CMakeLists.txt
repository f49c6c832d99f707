# Independent substitution of a derivation into the full equations.
bristlebot_stage(check
  SOURCES residual_check.cpp
  DEPENDS engine)
