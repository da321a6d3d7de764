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
    OursEngine.cpp
    BulletEngine.cpp
    EmbreeEngine.cpp
    EmbreeUserEngine.cpp
)
target_link_libraries(raycast-bench PRIVATE CSC8503Common ncl_warnings embree)
# Bullet's headers are not warning-clean: include them as system headers.
target_include_directories(raycast-bench SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(raycast-bench PRIVATE ${BULLET_LINK_LIBRARIES})
target_compile_options(raycast-bench PRIVATE ${BULLET_CFLAGS_OTHER})

add_test(NAME raycast-bench-quick COMMAND raycast-bench --quick)
set_tests_properties(raycast-bench-quick PROPERTIES LABELS bench TIMEOUT 60)
