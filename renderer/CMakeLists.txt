# glint_renderer: models, materials, Embree scene, path tracer, film, photometry.
glint_add_library(glint_renderer ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_renderer PUBLIC glint_dynamics embree
  PRIVATE TBB::tbb assimp::assimp opencv_imgproc OpenEXR::OpenEXR PNG::PNG ZLIB::ZLIB)
