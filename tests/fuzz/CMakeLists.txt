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
    # One binary per seed-corpus folder: corpus/<name>/ is fuzzed by fuzz-<name>, whose entry
    # point is <Name>Target (targets/FuzzTargets.h). run_all.sh walks the same folders, and the
    # "fuzz" build preset builds the aggregate target "fuzzers", so no second list can fall behind.
    file(GLOB corpus_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/corpus
        ${CMAKE_CURRENT_SOURCE_DIR}/corpus/*)
    add_custom_target(fuzzers)
    foreach(name IN LISTS corpus_dirs)
        if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
            continue()
        endif()
        string(SUBSTRING ${name} 0 1 first)
        string(SUBSTRING ${name} 1 -1 rest)
        string(TOUPPER ${first} first)
        add_executable(fuzz-${name} targets/FuzzerMain.cpp)
        target_compile_definitions(fuzz-${name} PRIVATE NCL_FUZZ_TARGET=${first}${rest}Target)
        target_link_libraries(fuzz-${name} PRIVATE ncl_fuzz_targets ncl_warnings)
        target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer)
        add_dependencies(fuzzers fuzz-${name})
    endforeach()
endif()
