# glint_renderer: models, materials, Embree scene, path tracer, raster engine (OSMesa), film, photometry.
glint_add_library(glint_renderer ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_renderer PUBLIC glint_dynamics embree
  PRIVATE TBB::tbb assimp::assimp OpenEXR::OpenEXR PNG::PNG ZLIB::ZLIB ${CMAKE_DL_LIBS})
# Kept for code that asks; the raster engine is always built (OSMesa is a required package).
target_compile_definitions(glint_renderer PUBLIC GLINT_HAVE_RASTER=1)

# The raster engine's OpenGL side is the module glint_raster.so beside the glint binary
# (docs/architecture.md, "Modules"): OSMesa pulls LLVM, ~10 ms of every start-up otherwise.
# Every renderer/raster/*.cpp goes into it except the loader and the view names (parsed by the
# CLI); the debug-view composition draws
# with OpenCV, which the module links itself. Its Glint symbols come from the executable.
file(GLOB _raster_gl_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/raster/*.cpp)
list(FILTER _raster_gl_srcs EXCLUDE REGEX "/raster/(raster_module_loader|debug_view_names)\\.cpp$")
get_target_property(_renderer_srcs glint_renderer SOURCES)
list(REMOVE_ITEM _renderer_srcs ${_raster_gl_srcs})
set_target_properties(glint_renderer PROPERTIES SOURCES "${_renderer_srcs}")
# One compilation (position-independent) for the module and for the tests and benchmarks that
# link the raster engine in directly (glint_link_raster_objects).
add_library(glint_raster_objects OBJECT ${_raster_gl_srcs})
set_target_properties(glint_raster_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(glint_raster_objects PRIVATE glint_renderer TBB::tbb PkgConfig::OSMESA opencv_imgproc)
add_library(glint_raster_module MODULE $<TARGET_OBJECTS:glint_raster_objects>)
target_link_libraries(glint_raster_module PRIVATE PkgConfig::OSMESA TBB::tbb embree opencv_core opencv_imgproc)
set_target_properties(glint_raster_module PROPERTIES OUTPUT_NAME glint_raster PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# For a test or benchmark binary: the raster engine linked in (no module needed).
function(glint_link_raster_objects target)
  target_sources(${target} PRIVATE $<TARGET_OBJECTS:glint_raster_objects>)
  target_link_libraries(${target} PRIVATE PkgConfig::OSMESA opencv_core opencv_imgproc)
endfunction()
