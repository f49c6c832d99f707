# pytest on the Python module (python/), one ctest case per file; included
# from python/CMakeLists.txt, which defines BRISTLEBOT_PYTHON_ENV.
foreach(name exact broadcasting errors verify_sweep examples install interfaces sympify every_model)
  add_test(NAME python.${name}
    COMMAND ${CMAKE_COMMAND} -E env ${BRISTLEBOT_PYTHON_ENV} BRISTLEBOT_BUILD_DIR=${CMAKE_BINARY_DIR}
            BRISTLEBOT_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples/python BRISTLEBOT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
            ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
endforeach()
# Eight models through derive, four exports with their regenerate lines, and verify (~1 min).
set_tests_properties(python.every_model PROPERTIES LABELS every_model)
math(EXPR every_model_timeout "600 * ${BRISTLEBOT_TIMEOUT_SCALE}")
set_tests_properties(python.every_model PROPERTIES TIMEOUT ${every_model_timeout})
