# Direct integration (floating point only, no GiNaC): compiled right-hand
# sides of model files, checked integration, periodic orbits, Floquet multipliers.
bristlebot_stage(numerics
  SOURCES periodic_orbit.cpp resonant_orbit.cpp compiled_system.cpp
          compiled_orbit_dim1.cpp compiled_orbit_dim2.cpp compiled_orbit_dim3.cpp
          compiled_orbit_dim4.cpp compiled_orbit_dim5.cpp compiled_orbit_dim6.cpp
  DEPENDS base
  LINK Eigen3::Eigen Boost::headers)
# The six orbit-solver units are the costliest of a cold build (45-50 CPU-s each at
# the Release -O3, 37 s at -O2; docs/numerics.md): -O2 for them. Without -ffast-math
# neither level reassociates floating-point arithmetic, so the results are the same.
set_source_files_properties(compiled_orbit_dim1.cpp compiled_orbit_dim2.cpp compiled_orbit_dim3.cpp
                            compiled_orbit_dim4.cpp compiled_orbit_dim5.cpp compiled_orbit_dim6.cpp
                            PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O2>")
