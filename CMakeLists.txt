cmake_minimum_required(VERSION 3.25)
project(CSC8503Raycasting VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(NCL_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI)" OFF)
option(NCL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(NCL_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang; preset \"fuzz\")" OFF)

# One place for the project's warning flags; every target links this.
add_library(ncl_warnings INTERFACE)
target_compile_options(ncl_warnings INTERFACE -Wall -Wextra -Wpedantic
    $<$<BOOL:${NCL_WARNINGS_AS_ERRORS}>:-Werror>)

add_subdirectory(CSC8503Common)
add_subdirectory(Plugins)
add_subdirectory(CSC8503)

if(NCL_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
elseif(NCL_BUILD_FUZZERS)
    add_subdirectory(tests/fuzz)
endif()
