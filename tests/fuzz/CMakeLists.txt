# Standalone project for the libFuzzer targets: configured with clang by run_fuzz.sh, so the
# parsers under test are built with coverage instrumentation (the main build uses g++).
cmake_minimum_required(VERSION 3.25)
project(glint_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(GLINT_SRC ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)

# The input-facing code: parsers and what they call. Two static libraries, so a target links
# only what it uses: the scenario/TLE core, and the file readers (all of dynamics, the model
# loader, the light-curve reader) with assimp and TBB.
set(GLINT_FUZZ_MODULES dynamics/core dynamics/util dynamics/time dynamics/orbit server/scenario)
set(fuzz_core_srcs "")
foreach(m ${GLINT_FUZZ_MODULES})
  file(GLOB s ${GLINT_SRC}/${m}/*.cpp)
  list(APPEND fuzz_core_srcs ${s})
endforeach()
# These pull in every layer (checks against the assets, compute budgets).
list(FILTER fuzz_core_srcs EXCLUDE REGEX ".*/(scenario_check|scenario_variant|work_budget)\\.cpp$")

add_library(glint_fuzz_core STATIC ${fuzz_core_srcs})
target_include_directories(glint_fuzz_core PUBLIC ${GLINT_SRC} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(glint_fuzz_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Boost::headers PkgConfig::ERFA)
target_compile_options(glint_fuzz_core PUBLIC -g -O1 -fsanitize=fuzzer-no-link,address,undefined)

find_package(TBB REQUIRED)
find_package(assimp REQUIRED)
file(GLOB_RECURSE fuzz_files_srcs ${GLINT_SRC}/dynamics/*.cpp)
list(FILTER fuzz_files_srcs EXCLUDE REGEX ".*/dynamics/(core|util|time|orbit)/.*")  # in glint_fuzz_core
file(GLOB model_srcs ${GLINT_SRC}/renderer/model/*.cpp)
list(APPEND fuzz_files_srcs ${model_srcs} ${GLINT_SRC}/server/output/read_lightcurve.cpp ${GLINT_SRC}/server/output/csv_table.cpp
     ${GLINT_SRC}/server/output/lightcurve_row.cpp)
add_library(glint_fuzz_files STATIC ${fuzz_files_srcs})
target_link_libraries(glint_fuzz_files PUBLIC glint_fuzz_core TBB::tbb assimp::assimp)

file(WRITE ${CMAKE_BINARY_DIR}/generated/glint/version.hpp
  "#pragma once\nnamespace glint { inline constexpr const char* kVersion = \"fuzz\"; inline constexpr const char* kSourceDir = \"${GLINT_SRC}\"; }\n")

file(GLOB targets ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(t ${targets})
  get_filename_component(n ${t} NAME_WE)
  add_executable(${n} ${t})
  if(n STREQUAL "fuzz_scenario" OR n STREQUAL "fuzz_tle")
    target_link_libraries(${n} PRIVATE glint_fuzz_core)
  else()
    target_link_libraries(${n} PRIVATE glint_fuzz_files)
  endif()
  target_link_options(${n} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
