cmake_minimum_required(VERSION 3.18)
project(ssph_geomech VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(GEO_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(GEO_BUILD_TESTS "Build the Catch2 test suite" ON)
option(GEO_PYTHON "Build the Python package geomech into <build>/python (python/README.md)" ON)
# An ASan-instrumented extension module cannot be loaded into an uninstrumented python without
# LD_PRELOAD of the sanitizer runtimes: the sanitizer build skips the Python package.
if(GEO_PYTHON AND GEO_SANITIZE)
  message(STATUS "GEO_SANITIZE=ON: the Python package (python/) and its tests are not built")
  set(GEO_PYTHON OFF)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict positives inside std::string assignment at -O2/-O3
# (GCC bug 105651); they are not in this project's code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(GEO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)

# Version and git revision for meta.json files.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE GEO_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GEO_GIT_REVISION)
  set(GEO_GIT_REVISION "unknown")
endif()

add_subdirectory(common)
add_subdirectory(models)
foreach(dir elementtest particles report bench)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(GEO_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()

if(GEO_PYTHON)
  add_subdirectory(python)
endif()
