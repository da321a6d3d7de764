if(NOT TARGET GameTechRenderer)
    return()
endif()
ncl_add_test_area(GameTests
    BackendConsistencyTests.cpp
    GoldenImageTests.cpp
    MeshGenerationTests.cpp
    PickMapTests.cpp
    ShaderErrorTests.cpp
)
target_link_libraries(GameTests PRIVATE GameTechRenderer)
target_compile_definitions(GameTests PRIVATE
    NCL_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
    NCL_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
