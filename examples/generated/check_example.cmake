# ctest driver for examples/generated: export the C++ as a user would,
# compile robot_speed.cpp with it (standard library only), run it, and hold
# its w* against `derive --json` (mean_velocity[2].value) to 1e-13 relative.
# -DBRISTLEBOT=exe -DCXX=compiler -DSOURCE=dir -DWORK=dir
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/gen")
execute_process(COMMAND "${BRISTLEBOT}" export --model bristlebot --order 4 --cpp "${WORK}/gen" RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bristlebot export failed (${rc})")
endif()
# At the project's warning level, as errors: the exported code compiles cleanly in a user's build.
execute_process(COMMAND "${CXX}" -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wshadow -Werror -I "${WORK}/gen"
                        "${SOURCE}/robot_speed.cpp" "${WORK}/gen/bristlebot_order4.cpp"
                        -o "${WORK}/robot_speed" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "compiling the example against the exported code failed:\n${err}")
endif()
execute_process(COMMAND "${WORK}/robot_speed" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
message(STATUS "robot_speed:\n${out}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "w\\* = ([-0-9.e+]+)")
  message(FATAL_ERROR "robot_speed failed (${rc}) or printed no w*")
endif()
set(program "${CMAKE_MATCH_1}")
execute_process(COMMAND "${BRISTLEBOT}" derive --order 4 --at xi=2,lambda=1/2,tan_alpha=3/4,c=1/3 --json -
                OUTPUT_VARIABLE doc RESULT_VARIABLE rc ERROR_QUIET)
string(JSON expected GET "${doc}" mean_velocity 2 value)
# CMake has no floating-point arithmetic: awk compares |program - expected| <= 1e-13 |expected|.
execute_process(COMMAND awk "BEGIN { d = ${program} - (${expected}); if (d < 0) d = -d; e = ${expected}; if (e < 0) e = -e; exit !(d <= 1e-13 * e) }"
                RESULT_VARIABLE close)
if(NOT close EQUAL 0)
  message(FATAL_ERROR "robot_speed's w* = ${program}, derive --json gives ${expected}")
endif()
message(STATUS "w* from the compiled export ${program} = derive --json ${expected} (to 1e-13)")
