# glint_server: scenario schema, simulate pipeline, surveys, CLI commands.
glint_add_library(glint_server ${CMAKE_CURRENT_SOURCE_DIR})
# The HTTP service (server/http, server/service) is its own library, so only it links the
# HTTP, TLS and SQLite libraries.
get_target_property(_server_srcs glint_server SOURCES)
list(FILTER _server_srcs EXCLUDE REGEX ".*/server/(http|service)/.*")
set_target_properties(glint_server PROPERTIES SOURCES "${_server_srcs}")
target_link_libraries(glint_server PUBLIC glint_renderer CLI11::CLI11 opencv_core
  PRIVATE TBB::tbb opencv_imgproc PkgConfig::FFTW3)

# server/openapi.json is compiled in (GET /v1/openapi.json serves exactly the committed file).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json GLINT_OPENAPI_JSON)
configure_file(${PROJECT_SOURCE_DIR}/cmake/openapi_json.hpp.in ${CMAKE_BINARY_DIR}/generated/glint/openapi_json.hpp @ONLY)

file(GLOB_RECURSE _service_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/http/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/service/*.cpp)
add_library(glint_service STATIC ${_service_srcs})
target_link_libraries(glint_service PUBLIC glint_server
  PRIVATE cpprestsdk::cpprest OpenSSL::SSL OpenSSL::Crypto SQLite::SQLite3)

add_executable(glint cli/main.cpp)
target_link_libraries(glint PRIVATE glint_service)
set_target_properties(glint PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
