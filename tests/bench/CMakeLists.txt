# raycast-bench: GameWorld's ray query against the exhaustive loop, Bullet 3 and Embree 3 (issue 5).
# A benchmark, not a test: only the --quick smoke run (agreement, a few seconds) is registered.
# Needs Debian's libbullet-dev and libembree-dev; without them the target is skipped.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
    pkg_check_modules(BULLET QUIET IMPORTED_TARGET bullet)
endif()
find_package(embree 3 CONFIG QUIET)

if(NOT BULLET_FOUND OR NOT embree_FOUND)
    message(STATUS "raycast-bench skipped: needs Bullet 3 (pkg-config bullet: ${BULLET_FOUND}) and "
                   "Embree 3 (find_package embree 3: ${embree_FOUND}); apt-get install libbullet-dev libembree-dev")
    return()
endif()

add_executable(raycast-bench
    RaycastBench.cpp
    BenchOptions.cpp
    BenchScene.cpp
    Agreement.cpp
    AllocationCounter.cpp
    BenchMachine.cpp
    BenchReport.cpp
    BenchSummary.cpp
    BenchCounts.cpp
    OursEngine.cpp
    BulletEngine.cpp
    EmbreeEngine.cpp
    EmbreeSupport.cpp
    EmbreeUserEngine.cpp
    EmbreeMeshEngine.cpp
    MeshBench.cpp
)
target_link_libraries(raycast-bench PRIVATE CSC8503Common ncl_warnings embree ncl_assets)
# The flags the benchmark prints at the start: CMAKE_CXX_FLAGS and the build type's flags (the
# targets' own options, such as the warning set, are not among them).
string(TOUPPER "${CMAKE_BUILD_TYPE}" raycast_bench_build_type)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${raycast_bench_build_type}}" raycast_bench_flags)
set_property(SOURCE BenchMachine.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    "RAYCAST_BENCH_CXX_FLAGS=\"${raycast_bench_flags}\""
    "RAYCAST_BENCH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\""
    "RAYCAST_BENCH_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\"")
# Bullet's headers are not warning-clean: include them as system headers.
target_include_directories(raycast-bench SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(raycast-bench PRIVATE ${BULLET_LINK_LIBRARIES})
target_compile_options(raycast-bench PRIVATE ${BULLET_CFLAGS_OTHER})

add_test(NAME raycast-bench-quick COMMAND raycast-bench --quick)
set_tests_properties(raycast-bench-quick PROPERTIES LABELS bench TIMEOUT 60)
