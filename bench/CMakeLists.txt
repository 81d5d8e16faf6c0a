# Benchmarks print their figures; they are never run as tests. Each bench_<name>.cpp is one binary.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(n ${src} NAME_WE)
  add_executable(${n} ${src})
  target_link_libraries(${n} PRIVATE glint_server TBB::tbb)
  target_compile_definitions(${n} PRIVATE GLINT_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
  set_target_properties(${n} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
