# prosodb::fitting: the face rig, alignment and solvers (Eigen).
prosodb_layer_sources(fitting_sources .)
if(fitting_sources)
  add_library(prosodb_fitting STATIC ${fitting_sources})
  target_link_libraries(prosodb_fitting PUBLIC prosodb::schema Eigen3::Eigen PRIVATE Boost::headers fmt::fmt prosodb_warnings)
  target_include_directories(prosodb_fitting PUBLIC ${PROJECT_SOURCE_DIR})
else()
  # No sources yet: an interface target keeps the layer's name and rules in place.
  add_library(prosodb_fitting INTERFACE)
  target_link_libraries(prosodb_fitting INTERFACE prosodb::schema Eigen3::Eigen)
endif()
add_library(prosodb::fitting ALIAS prosodb_fitting)
add_subdirectory(rigs)
