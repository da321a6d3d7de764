# Fuzz targets (targets/FuzzTargets.h) and their replay test.
#   FuzzReplayTests   every build: runs each file of corpus/<target>/ and regressions/<target>/
#                     through its target, one CTest test per file (FuzzReplay/File.*), so every
#                     crash ever found stays fixed; FuzzReplay.EveryFolderHasItsFiles counts them.
#   fuzz-<target>     with -DNCL_BUILD_FUZZERS=ON and clang (preset "fuzz"): libFuzzer binaries;
#                     run_all.sh runs each for a while.
if(NOT TARGET CSC8503Script OR NOT TARGET CSC8503Records OR NOT TARGET NCLFileIO)
    return()
endif()
find_package(nlohmann_json REQUIRED)

# Only what the targets exercise: the script library, the image reader (FileIO), the OBJ loader,
# the JSON writer and the scene loader (CSC8503Records), none of them GL, the game or the renderer.
add_library(ncl_fuzz_targets STATIC
    targets/FuzzFailure.cpp
    targets/ScriptFuzzTarget.cpp
    targets/ImageFuzzTarget.cpp
    targets/JsonFuzzTarget.cpp
    targets/ObjFuzzTarget.cpp
    targets/SceneFuzzTarget.cpp)
target_include_directories(ncl_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/targets)
target_link_libraries(ncl_fuzz_targets PUBLIC CSC8503Script CSC8503Records NCLFileIO CSC8503Common
    PRIVATE ncl_warnings)

if(NCL_BUILD_TESTS)
    add_executable(FuzzReplayTests FuzzReplayTests.cpp)
    target_link_libraries(FuzzReplayTests PRIVATE ncl_fuzz_targets GTest::gtest GTest::gtest_main ncl_warnings)
    target_compile_definitions(FuzzReplayTests PRIVATE NCL_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    # NO_PRETTY_VALUES: the per-file tests are named by their file alone, not by a parameter dump.
    gtest_discover_tests(FuzzReplayTests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
endif()

if(NCL_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "NCL_BUILD_FUZZERS needs clang (libFuzzer): use the \"fuzz\" preset")
    endif()
    foreach(target Script Image Json Obj Scene)
        string(TOLOWER ${target} name)
        add_executable(fuzz-${name} targets/FuzzerMain.cpp)
        target_compile_definitions(fuzz-${name} PRIVATE NCL_FUZZ_TARGET=${target}Target)
        target_link_libraries(fuzz-${name} PRIVATE ncl_fuzz_targets ncl_warnings)
        target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer)
    endforeach()
endif()
