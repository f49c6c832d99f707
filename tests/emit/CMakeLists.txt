# Emitter tests: LaTeX documents compile cleanly; generated C++ agrees
# with the engine's exact values.

# --- LaTeX ------------------------------------------------------------------
find_program(PDFLATEX pdflatex)
find_program(PDFTOPPM pdftoppm)
add_executable(ppm_nonwhite ppm_nonwhite.cpp)
if(PDFLATEX AND PDFTOPPM)
  foreach(K 2 4)
    add_test(NAME emit_latex_order${K}
             COMMAND ${CMAKE_COMMAND} -DBRISTLEBOT=$<TARGET_FILE:bristlebot> -DORDER=${K}
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/latex_order${K} -DPDFLATEX=${PDFLATEX} -DPDFTOPPM=${PDFTOPPM}
                     -DPPM_NONWHITE=$<TARGET_FILE:ppm_nonwhite> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_latex.cmake)
  endforeach()
else()
  message(STATUS "pdflatex/pdftoppm not found: LaTeX emitter tests disabled")
endif()

# --- committed reference outputs ---------------------------------------------
find_program(DIFF diff)
add_test(NAME emit_references
         COMMAND ${CMAKE_COMMAND} -DBRISTLEBOT=$<TARGET_FILE:bristlebot> -DREFERENCE=${PROJECT_SOURCE_DIR}/derivations/reference
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/references -DDIFF=${DIFF} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_references.cmake)

# --- generated C++ ----------------------------------------------------------
# Orders 2 and 4 symbolic; order 6 at a rational point (order 6 symbolic
# emits 21.6 MB of C++: see docs/benchmarks.md).
set(BRISTLEBOT_ORDER6_AT "xi=2,lambda=1/2,tan_alpha=3/4,c=1/3")
set(generated_sources)
set(generated_dirs)
foreach(K 2 4 6)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/generated/order${K})
  set(at)
  if(K EQUAL 6)
    set(at --at ${BRISTLEBOT_ORDER6_AT})
  endif()
  add_custom_command(
    OUTPUT ${dir}/bristlebot_order${K}.h ${dir}/bristlebot_order${K}.cpp
    COMMAND $<TARGET_FILE:bristlebot> export --order ${K} ${at} --cpp ${dir} --force
    DEPENDS bristlebot
    COMMENT "bristlebot export --order ${K} --cpp"
    VERBATIM)
  list(APPEND generated_sources ${dir}/bristlebot_order${K}.cpp)
  list(APPEND generated_dirs ${dir})
endforeach()
add_library(bristlebot_generated STATIC ${generated_sources})
target_include_directories(bristlebot_generated PUBLIC ${generated_dirs})

add_executable(test_generated test_generated.cpp)
target_link_libraries(test_generated PRIVATE bristlebot_generated bristlebot_emit)
target_compile_definitions(test_generated PRIVATE BRISTLEBOT_ORDER6_AT="${BRISTLEBOT_ORDER6_AT}")
add_test(NAME emit_cpp_generated COMMAND test_generated)

# --- benchmark (not a test) -------------------------------------------------
add_executable(bench_emit EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/../bench/bench_emit.cpp)
target_link_libraries(bench_emit PRIVATE bristlebot_generated bristlebot_emit)
# Run by the `benchmark` target (tests/CMakeLists.txt).
