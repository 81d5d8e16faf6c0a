# glint_dynamics: time, frames, orbits, ephemerides, sites, shadow, attitude. Knows nothing of rendering.
glint_add_library(glint_dynamics ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_dynamics PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE Boost::headers PkgConfig::ERFA TBB::tbb)
