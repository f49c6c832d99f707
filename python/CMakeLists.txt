# The Python module `bristlebot` (pybind11 + numpy, docs/python.md): the
# compiled core bristlebot/_core*.so next to the pure-Python package, both
# in build/python/bristlebot/ (PYTHONPATH=build/python) and installed into
# Debian's python3 site directory. Built against /usr/bin/python3, where the
# Debian packages python3-numpy, -pytest, -sympy, -matplotlib install (an
# earlier python3 on PATH, e.g. pyenv's, has none of them).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built, tested and installed for")
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python module: not built (needs ${Python3_EXECUTABLE} with numpy, python3-dev and pybind11-dev; "
                 "run scripts/install-deps.sh)")
  return()
endif()
message(STATUS "Python module: for ${Python3_EXECUTABLE} (${Python3_VERSION}), numpy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION}")

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/bristlebot)
# NO_EXTRAS: no LTO. Default visibility: with pybind11's usual hidden one, the
# GiNaC template classes and inline functions instantiated here (lst, the
# class registry) would be private copies, distinct from libginac's, and
# pattern matching in the engine then fails (pybind11's own namespace stays hidden).
pybind11_add_module(bristlebot_python NO_EXTRAS src/module.cpp src/adapters.cpp)
set_target_properties(bristlebot_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir}
                      CXX_VISIBILITY_PRESET default VISIBILITY_INLINES_HIDDEN OFF)
target_link_libraries(bristlebot_python PRIVATE bristlebot_app bristlebot_warnings)

set(python_sources __init__.py _ginac_syntax.py)
foreach(f ${python_sources})
  configure_file(bristlebot/${f} ${package_dir}/${f} COPYONLY)
endforeach()

# Installed where Debian's python3 looks: the platlib of its default scheme
# (lib/python3.X/dist-packages under /usr/local), relative to the prefix so
# that `cmake --install build --prefix P` puts it under P.
if(NOT DEFINED BRISTLEBOT_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c [=[
import os, sys, sysconfig
prefix = os.path.abspath(sys.argv[1])
default = sysconfig.get_path("platlib")
if os.path.commonpath([default, prefix]) == prefix:
    print(os.path.relpath(default, prefix))
else:
    print(os.path.relpath(sysconfig.get_path("platlib", "posix_prefix", vars={"platbase": prefix}), prefix))
]=] ${CMAKE_INSTALL_PREFIX}
    OUTPUT_VARIABLE site_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE site_rc)
  if(NOT site_rc EQUAL 0 OR site_dir STREQUAL "")
    set(site_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
  endif()
  set(BRISTLEBOT_PYTHON_INSTALL_DIR ${site_dir} CACHE STRING "Install directory of the Python module, relative to the prefix")
endif()
install(TARGETS bristlebot_python LIBRARY DESTINATION ${BRISTLEBOT_PYTHON_INSTALL_DIR}/bristlebot)
foreach(f ${python_sources})
  install(FILES bristlebot/${f} DESTINATION ${BRISTLEBOT_PYTHON_INSTALL_DIR}/bristlebot)
endforeach()

# pytest (tests/python) and the figure scripts (examples/python), run by
# Debian's interpreter on the module in the build tree.
set(BRISTLEBOT_PYTHON_ENV PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg
    BRISTLEBOT_CLI=$<TARGET_FILE:bristlebot>)
if(BRISTLEBOT_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${CMAKE_CURRENT_BINARY_DIR}/tests)
endif()
