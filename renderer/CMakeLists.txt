# glint_renderer: models, materials, Embree scene, path tracer, raster engine (OSMesa), film, photometry.
glint_add_library(glint_renderer ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_renderer PUBLIC glint_dynamics embree
  PRIVATE TBB::tbb assimp::assimp opencv_imgproc OpenEXR::OpenEXR PNG::PNG ZLIB::ZLIB PkgConfig::OSMESA)
# Kept for code that asks; the raster engine is always built (OSMesa is a required package).
target_compile_definitions(glint_renderer PUBLIC GLINT_HAVE_RASTER=1)
