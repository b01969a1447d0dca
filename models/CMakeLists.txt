add_library(geo_models STATIC
  tensor.cpp parameter.cpp model.cpp registry.cpp material.cpp objective_rate.cpp
  analytic_shear.cpp linear_elastic.cpp sys_cam_clay.cpp drucker_prager.cpp)
target_include_directories(geo_models PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(geo_models PUBLIC geo_common Eigen3::Eigen)
