# The Python package geomech (python/README.md): the extension module geomech._core (pybind11)
# and the pure-Python modules, all in <build>/python/geomech/, importable with
# PYTHONPATH=<build>/python. Debian's /usr/bin/python3 is used unless Python3_EXECUTABLE (or
# PYTHON_EXECUTABLE) is given: the python3 first in PATH may lack numpy and pybind11.
if(DEFINED PYTHON_EXECUTABLE AND NOT DEFINED Python3_EXECUTABLE)
  set(Python3_EXECUTABLE ${PYTHON_EXECUTABLE})
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _geo_numpy_rc
                OUTPUT_QUIET ERROR_QUIET)
if(NOT _geo_numpy_rc EQUAL 0)
  message(FATAL_ERROR "${Python3_EXECUTABLE} cannot import numpy: install python3-numpy "
                      "(cmake/install-deps.sh) or pass -DGEO_PYTHON=OFF")
endif()

set(GEO_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
# The static libraries linked into the extension module need position-independent code (the
# executables that link them too get it; particles, report, bench and tests are unchanged).
set_target_properties(geo_common geo_models geo_elementtest PROPERTIES
                      POSITION_INDEPENDENT_CODE ON)
pybind11_add_module(_core NO_EXTRAS
  src/module.cpp src/convert.cpp src/bind_models.cpp src/bind_elementtest.cpp)
target_include_directories(_core PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(_core PRIVATE geo_elementtest geo_models geo_common)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GEO_PYTHON_DIR}/geomech
                                       CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# Pure-Python modules: copied at configure time (configure_file re-runs cmake when they change).
file(GLOB _geo_py_sources RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/geomech
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/geomech/*.py)
foreach(f ${_geo_py_sources})
  configure_file(geomech/${f} ${GEO_PYTHON_DIR}/geomech/${f} COPYONLY)
endforeach()
# Where the executables and the repository's data are (geomech.paths).
file(WRITE ${GEO_PYTHON_DIR}/geomech/_build_paths.py
     "# Written by python/CMakeLists.txt.\n"
     "BIN_DIR = r\"${CMAKE_RUNTIME_OUTPUT_DIRECTORY}\"\n"
     "SOURCE_DIR = r\"${CMAKE_SOURCE_DIR}\"\n"
     "PYTHON = r\"${Python3_EXECUTABLE}\"\n")

if(GEO_BUILD_TESTS)
  # pytest with Debian's python; the element-test executable is needed by the comparison tests.
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _geo_pytest_rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(NOT _geo_pytest_rc EQUAL 0)
    message(FATAL_ERROR "${Python3_EXECUTABLE} cannot import pytest: install python3-pytest "
                        "(cmake/install-deps.sh)")
  endif()
  # One ctest test per file (python_elementtest, python_models, ...), so ctest -j runs them side
  # by side and a failure names the file.
  file(GLOB _geo_py_tests ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${_geo_py_tests})
    get_filename_component(name ${t} NAME_WE)
    string(REPLACE "test_" "python_" name ${name})
    add_test(NAME ${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(${name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${GEO_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1"
      TIMEOUT 300)
  endforeach()
endif()
