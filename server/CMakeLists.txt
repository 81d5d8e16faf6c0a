# glint_server: scenario schema, simulate pipeline, surveys, CLI commands.
glint_add_library(glint_server ${CMAKE_CURRENT_SOURCE_DIR})
# The HTTP service (server/http, server/service) is its own code, so only it links the HTTP,
# TLS and SQLite libraries; `glint serve`'s flags, its settings and the module loader stay here.
get_target_property(_server_srcs glint_server SOURCES)
list(FILTER _server_srcs EXCLUDE REGEX ".*/server/(http|service|plots)/.*")
set(_serve_cli_srcs ${CMAKE_CURRENT_SOURCE_DIR}/service/cmd_serve.cpp ${CMAKE_CURRENT_SOURCE_DIR}/service/service_config.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/service/serve_module_loader.cpp)
set(_plots_loader_src ${CMAKE_CURRENT_SOURCE_DIR}/plots/plots_module_loader.cpp)
set_target_properties(glint_server PROPERTIES SOURCES "${_server_srcs};${_serve_cli_srcs};${_plots_loader_src}")
target_link_libraries(glint_server PUBLIC glint_renderer CLI11::CLI11
  PRIVATE TBB::tbb PkgConfig::FFTW3)

# Plots and charts (OpenCV) are the module glint_plots.so (server/plots/plots_module.hpp): the
# executable does not load OpenCV and its 14 libraries unless a command draws a picture.
file(GLOB _plots_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plots/*.cpp)
list(REMOVE_ITEM _plots_srcs ${_plots_loader_src})
add_library(glint_plots_objects OBJECT ${_plots_srcs})
set_target_properties(glint_plots_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(glint_plots_objects PRIVATE glint_server opencv_core opencv_imgproc)
add_library(glint_plots_module MODULE $<TARGET_OBJECTS:glint_plots_objects>)
target_link_libraries(glint_plots_module PRIVATE opencv_core opencv_imgproc)
set_target_properties(glint_plots_module PROPERTIES OUTPUT_NAME glint_plots PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# For a test or benchmark binary: the plot code linked in (no module needed).
function(glint_link_plots_objects target)
  target_sources(${target} PRIVATE $<TARGET_OBJECTS:glint_plots_objects>)
  target_link_libraries(${target} PRIVATE opencv_core opencv_imgproc)
endfunction()

# server/openapi.json is compiled in (GET /v1/openapi.json serves exactly the committed file).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json GLINT_OPENAPI_JSON)
configure_file(${PROJECT_SOURCE_DIR}/cmake/openapi_json.hpp.in ${CMAKE_BINARY_DIR}/generated/glint/openapi_json.hpp @ONLY)

# The service is compiled once (position-independent) into the module glint_service.so, which
# `glint serve` loads (docs/architecture.md, "Modules"), and into the static glint_service the
# service tests and bench_http link.
file(GLOB_RECURSE _service_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/http/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/service/*.cpp)
list(REMOVE_ITEM _service_srcs ${_serve_cli_srcs})
add_library(glint_service_objects OBJECT ${_service_srcs})
set_target_properties(glint_service_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(glint_service_objects PRIVATE glint_server cpprestsdk::cpprest OpenSSL::SSL SQLite::SQLite3)
add_library(glint_service STATIC $<TARGET_OBJECTS:glint_service_objects>)
target_link_libraries(glint_service PUBLIC glint_server
  PRIVATE cpprestsdk::cpprest OpenSSL::SSL OpenSSL::Crypto SQLite::SQLite3)
add_library(glint_service_module MODULE $<TARGET_OBJECTS:glint_service_objects>)
target_link_libraries(glint_service_module PRIVATE cpprestsdk::cpprest OpenSSL::SSL OpenSSL::Crypto SQLite::SQLite3 TBB::tbb)
set_target_properties(glint_service_module PROPERTIES OUTPUT_NAME glint_service PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The executable carries every Glint object (whole archives) and exports their symbols, so the
# modules resolve Glint's code and state from it: one copy of every global in the process.
add_executable(glint cli/main.cpp)
target_link_libraries(glint PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,glint_server>"
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,glint_renderer>" "$<LINK_LIBRARY:WHOLE_ARCHIVE,glint_dynamics>")
set_target_properties(glint PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin ENABLE_EXPORTS ON
  LINK_LIBRARY_OVERRIDE_glint_renderer WHOLE_ARCHIVE LINK_LIBRARY_OVERRIDE_glint_dynamics WHOLE_ARCHIVE)
# Building glint builds the modules it loads.
add_dependencies(glint glint_raster_module glint_service_module glint_plots_module)
