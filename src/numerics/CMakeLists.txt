# Direct integration (floating point only, no GiNaC): compiled right-hand
# sides of model files, checked integration, periodic orbits, Floquet multipliers.
bristlebot_stage(numerics
  SOURCES periodic_orbit.cpp resonant_orbit.cpp compiled_system.cpp orbit_linear_algebra.cpp
          compiled_orbit_dim1.cpp compiled_orbit_dim2.cpp compiled_orbit_dim3.cpp
          compiled_orbit_dim4.cpp compiled_orbit_dim5.cpp compiled_orbit_dim6.cpp
  DEPENDS base
  LINK Eigen3::Eigen Boost::headers)
# The orbit solvers' units at -O2 rather than the Release -O3: about 20 % less
# compile time (docs/numerics.md). Without -ffast-math neither level
# reassociates floating-point arithmetic, so the results are the same.
set_source_files_properties(orbit_linear_algebra.cpp compiled_orbit_dim1.cpp compiled_orbit_dim2.cpp compiled_orbit_dim3.cpp
                            compiled_orbit_dim4.cpp compiled_orbit_dim5.cpp compiled_orbit_dim6.cpp
                            PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O2>")
