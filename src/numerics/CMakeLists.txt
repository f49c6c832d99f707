# Direct integration of the full models (floating point only, no GiNaC):
# right-hand sides, checked integration, periodic orbits, Floquet multipliers.
bristlebot_stage(numerics
  SOURCES ode_systems.cpp periodic_orbit.cpp physical_map.cpp compiled_system.cpp
  DEPENDS base
  LINK Eigen3::Eigen Boost::headers)
