# One Catch2 binary per library; each globs its folder so new test files need no CMake edit.
# CATCH_CONFIG_MAIN is compiled once, in its own object library (it is slow to compile).
add_library(glint_catch_main OBJECT catch_main.cpp)
target_link_libraries(glint_catch_main PUBLIC Catch2::Catch2)

include(Catch)

function(glint_add_test_binary name dir lib)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs} $<TARGET_OBJECTS:glint_catch_main>)
  # Tests call some dependencies directly (ERFA, Boost.Math, TBB) to check against them.
  target_link_libraries(${name} PRIVATE ${lib} Catch2::Catch2 Boost::headers PkgConfig::ERFA TBB::tbb)
  target_compile_definitions(${name} PRIVATE GLINT_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    GLINT_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # One CTest entry per Catch2 test case (ctest -R 'name' runs one; -j spreads them).
  catch_discover_tests(${name} TEST_PREFIX "${name}: " WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endfunction()

glint_add_test_binary(test_dynamics dynamics glint_dynamics)
glint_add_test_binary(test_renderer renderer glint_renderer)
glint_add_test_binary(test_server server glint_server)
glint_add_test_binary(test_service service glint_service)
# The raster tests link the raster engine in (the glint binary loads it as glint_raster.so).
glint_link_raster_objects(test_renderer)
glint_link_raster_objects(test_server)  # overlay frames (test_overlay_frames.cpp) draw with the raster engine
# The plots (glint_plots.so for the executable) linked in: pipeline, survey and plot tests draw.
glint_link_plots_objects(test_server)
glint_link_plots_objects(test_service)
# The false-colour table is checked against OpenCV's own colour map.
target_link_libraries(test_renderer PRIVATE opencv_core opencv_imgproc)

# The Python client's tests (clients/python/tests) start real servers on loopback; they run in
# the venv scripts/install-deps.sh creates (.venv-client).
add_test(NAME python_client COMMAND bash ${CMAKE_SOURCE_DIR}/clients/python/run_tests.sh $<TARGET_FILE:glint> ${CMAKE_SOURCE_DIR})
set_tests_properties(python_client PROPERTIES TIMEOUT 1200)

# The plot test reads the PNG back with an independent decoder.
find_package(OpenCV REQUIRED COMPONENTS imgcodecs)
target_link_libraries(test_server PRIVATE opencv_imgcodecs)

# Layering: dynamics/ includes nothing of renderer/ or server/, renderer/ nothing of server/.
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh ${CMAKE_SOURCE_DIR})

# End-to-end tests of the CLI: shell scripts run against the built `glint`.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.sh)
foreach(t ${cli_tests})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME cli_${n} COMMAND bash ${t} $<TARGET_FILE:glint> ${CMAKE_SOURCE_DIR})
endforeach()

# libFuzzer targets build in their own clang tree; the suite replays saved crashes and fuzzes
# each target for a bounded time (docs/fuzzing.md has the long run).
set(GLINT_FUZZ_SECONDS 12 CACHE STRING "Seconds per fuzz target in the test suite (0 = skip)")
if(GLINT_FUZZ_SECONDS GREATER 0)
  add_test(NAME fuzz_short COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh
    ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz ${GLINT_FUZZ_SECONDS})
  set_tests_properties(fuzz_short PROPERTIES TIMEOUT 900)
endif()
