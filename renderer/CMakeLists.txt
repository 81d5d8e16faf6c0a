# glint_renderer: models, materials, Embree scene, path tracer, film, photometry, raster engine.
glint_add_library(glint_renderer ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_renderer PUBLIC glint_dynamics embree TBB::tbb assimp::assimp
  opencv_core opencv_imgproc opencv_imgcodecs)
# The raster engine (renderer/raster/) needs OSMesa; without it the build has no "raster"
# engine (make_render_engine says so) and everything else works.
if(TARGET PkgConfig::OSMESA)
  target_link_libraries(glint_renderer PRIVATE PkgConfig::OSMESA)
  target_compile_definitions(glint_renderer PUBLIC GLINT_HAVE_RASTER=1)
else()
  get_target_property(glint_renderer_srcs glint_renderer SOURCES)
  list(FILTER glint_renderer_srcs EXCLUDE REGEX ".*/renderer/raster/.*\\.cpp$")
  set_property(TARGET glint_renderer PROPERTY SOURCES ${glint_renderer_srcs})
  message(STATUS "OSMesa not found: building without the raster engine")
endif()
