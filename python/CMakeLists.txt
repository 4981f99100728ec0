# The Python module `trackbed` (docs/python.md): a package python/trackbed/ (__init__.py, the
# reading of results, pandas when importable) around the extension _trackbed built with
# pybind11 from the C++ entry points the command line uses. Built when pybind11 and the
# interpreter's headers are found; otherwise the configure step says so and the Python tests
# are reported as skipped.
#
# The interpreter: TRACKBED_PYTHON, by default Debian's /usr/bin/python3 (scripts/setup.sh
# installs python3-dev, numpy, pandas, pytest and h5py for it), else the python3 on PATH.
if(EXISTS /usr/bin/python3)
  set(_trackbed_python_default /usr/bin/python3)
else()
  find_program(_trackbed_python_default python3)
endif()
set(TRACKBED_PYTHON "${_trackbed_python_default}" CACHE FILEPATH
  "Python interpreter the trackbed module is built for and tested with")

set(TRACKBED_PYTHON_MODULE OFF PARENT_SCOPE)
set(TRACKBED_PYTHON_MISSING "" PARENT_SCOPE)
if(NOT TRACKBED_PYTHON)
  set(TRACKBED_PYTHON_MISSING "no python3 found" PARENT_SCOPE)
  message(STATUS "Python module not built: no python3 found")
  return()
endif()
# pybind11 requires the interpreter's headers and stops the configuration without them:
# look for Python.h first.
execute_process(COMMAND ${TRACKBED_PYTHON} -c "import sysconfig; print(sysconfig.get_paths()['include'])"
  OUTPUT_VARIABLE _trackbed_python_include OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT _trackbed_python_include OR NOT EXISTS "${_trackbed_python_include}/Python.h")
  set(TRACKBED_PYTHON_MISSING "no Python.h for ${TRACKBED_PYTHON} (python3-dev)" PARENT_SCOPE)
  message(STATUS "Python module not built: no Python.h for ${TRACKBED_PYTHON} (install python3-dev)")
  return()
endif()
# pybind11's own interpreter search (classic mode) reads PYTHON_EXECUTABLE, a name the tests'
# find_package(Python3) does not share.
set(PYTHON_EXECUTABLE "${TRACKBED_PYTHON}")
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  set(TRACKBED_PYTHON_MISSING "pybind11 not found (pybind11-dev, python3-dev)" PARENT_SCOPE)
  message(STATUS "Python module not built: pybind11 not found (install pybind11-dev and python3-dev)")
  return()
endif()

pybind11_add_module(_trackbed module.cpp describe_bindings.cpp run_bindings.cpp results_bindings.cpp)
target_link_libraries(_trackbed PRIVATE trackbed_framework trackbed_vehicles trackbed_track trackbed_warnings)
# The package in the build tree: <build>/python/trackbed/{__init__.py, _trackbed*.so}.
set(TRACKBED_PYTHON_PACKAGE_DIR "${CMAKE_CURRENT_BINARY_DIR}/trackbed")
set_target_properties(_trackbed PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${TRACKBED_PYTHON_PACKAGE_DIR}"
  INSTALL_RPATH "$ORIGIN/../../..")
configure_file(trackbed/__init__.py "${TRACKBED_PYTHON_PACKAGE_DIR}/__init__.py" COPYONLY)
# The plugins the module loads are found the way the program finds them (search_paths.h).
add_dependencies(_trackbed track_subgrade heavy_haul_study)

# Installed beside the libraries: <libdir>/trackbed/python/trackbed/ (PYTHONPATH=<libdir>/trackbed/python).
install(TARGETS _trackbed LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/trackbed/python/trackbed")
install(FILES trackbed/__init__.py DESTINATION "${CMAKE_INSTALL_LIBDIR}/trackbed/python/trackbed")

set(TRACKBED_PYTHON_MODULE ON PARENT_SCOPE)
set(TRACKBED_PYTHON_PATH "${CMAKE_CURRENT_BINARY_DIR}" PARENT_SCOPE)
