# glint_server: scenario schema, simulate pipeline, surveys, job store, HTTP API, CLI.
glint_add_library(glint_server ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_server PUBLIC glint_renderer CLI11::CLI11 opencv_core
  PRIVATE TBB::tbb opencv_imgproc PkgConfig::FFTW3)

add_executable(glint cli/main.cpp)
target_link_libraries(glint PRIVATE glint_server)
set_target_properties(glint PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
