find_package(GTest REQUIRED)
find_package(glm REQUIRED)   # test oracle only; the engine never uses it
include(GoogleTest)

# ncl_add_test_area(<name> <sources...>): one test binary per area, built as a unity build so the
# GoogleTest headers are parsed once per binary. Helpers in a test file must live in a namespace
# named after the file, as unity builds put all of an area's files in one translation unit.
function(ncl_add_test_area name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE CSC8503Common GTest::gtest GTest::gtest_main glm::glm ncl_warnings)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(area Maths Collision World Rendering Text Script Game Scenes Video)
    add_subdirectory(${area})
endforeach()

# Robustness: the fuzz targets' replay test, and the demo's exit codes and hostile inputs run
# through the real executable (tests/robustness/); the include-layering check (tests/layering/);
# the benchmark's smoke run (tests/bench/).
foreach(area fuzz robustness layering report junit bench Grader Exercise)
    add_subdirectory(${area})
endforeach()
