# The Python module `olfsearch` (docs/python.md): a pybind11 extension over the library,
# olfsearch/_olfsearch*.so, and the pure-Python package around it, laid out in the build
# tree exactly as installed, so that the tests import the build tree's package.
#
# The interpreter is Debian's /usr/bin/python3 unless Python3_EXECUTABLE says otherwise:
# pybind11, numpy, pytest and pandas are Debian packages installed for that interpreter,
# and another python3 found first on PATH (a pyenv shim, a virtualenv) may lack them.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the olfsearch module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()

if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "olfsearch: the Python module is not built (install python3-dev, pybind11-dev and python3-pybind11; "
                 "scripts/install-deps does it)")
  return()
endif()

set(OLFSEARCH_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/olfsearch)
pybind11_add_module(olfsearch_python MODULE
  module.cpp
  conversions.cpp
  worlds.cpp
  policies.cpp
  posterior.cpp
  episode.cpp
  evaluation.cpp
  store.cpp)
target_link_libraries(olfsearch_python PRIVATE olfsearch::tune olfsearch::reproduce)
set_target_properties(olfsearch_python PROPERTIES
  OUTPUT_NAME _olfsearch
  LIBRARY_OUTPUT_DIRECTORY ${OLFSEARCH_PYTHON_PACKAGE_DIR})

# The pure-Python part of the package, copied beside the extension at every build.
set(OLFSEARCH_PYTHON_SOURCES olfsearch/__init__.py)
foreach(file ${OLFSEARCH_PYTHON_SOURCES})
  add_custom_command(TARGET olfsearch_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${file} ${CMAKE_CURRENT_BINARY_DIR}/${file})
endforeach()

# Where `cmake --install` puts the package: the interpreter's site-packages when it lies
# under the install prefix (Debian's /usr/local/lib/python3.X/dist-packages for the
# default prefix /usr/local), else the same relative place under the prefix given.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE olfsearch_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(olfsearch_python_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
if(olfsearch_platlib MATCHES "^/usr/local/(.*)$")
  set(olfsearch_python_dir ${CMAKE_MATCH_1})
endif()
set(OLFSEARCH_PYTHON_INSTALL_DIR ${olfsearch_python_dir} CACHE STRING
    "Where the olfsearch Python package is installed, relative to the install prefix")
install(TARGETS olfsearch_python LIBRARY DESTINATION ${OLFSEARCH_PYTHON_INSTALL_DIR}/olfsearch)
install(FILES ${OLFSEARCH_PYTHON_SOURCES} DESTINATION ${OLFSEARCH_PYTHON_INSTALL_DIR}/olfsearch)

# For tests/python and bench/.
set(OLFSEARCH_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
set(OLFSEARCH_PYTHON_INTERPRETER ${Python3_EXECUTABLE} PARENT_SCOPE)
