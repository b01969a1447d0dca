# Element-test driver: library geo_elementtest (used by the tests and by report/) and the
# executable elementtest (<build>/bin/).
add_library(geo_elementtest STATIC
  loading_path.cpp case_file.cpp point_ode.cpp cvode_stage.cpp driver.cpp run_output.cpp
  stage_control.cpp stage_reader.cpp cycles.cpp)
target_include_directories(geo_elementtest PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(geo_elementtest PUBLIC geo_models geo_common
                      PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
                              SUNDIALS::sunlinsoldense)
# cvode_stage.hpp exposes SUNDIALS types: consumers need the include directories.
target_link_libraries(geo_elementtest INTERFACE SUNDIALS::cvode)

add_executable(elementtest main.cpp)
target_link_libraries(elementtest PRIVATE geo_elementtest)
