ncl_add_test_area(WorldTests
    CameraRayTests.cpp
    GameWorldTests.cpp
    LayerFilterTests.cpp
    RayCollectorsTests.cpp
    RayQueryPathTests.cpp
    RayTileQueryTests.cpp
    MouseRayPickTests.cpp
    TransformTests.cpp
    TutorialRaycastTests.cpp
    WorldRaycastPropertyTests.cpp
    WorldRaycastTieTests.cpp
    WorldBVHTests.cpp
    WorldBVHUpdateTests.cpp
    WorldBVHFilterTests.cpp
    WorldBVHBuildTests.cpp
)

# The instruction-set files of the world query and of the triangle-mesh query compile only their
# own functions for AVX2 and AVX-512 (tools/check_isa_regions.py reads the libraries' objects with
# objdump and nm). Only where those files have paths to check: GCC or Clang on x86.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|i.86")
    find_package(Python3 REQUIRED COMPONENTS Interpreter)
    add_test(NAME RayQueryPath.SharedFunctionsStayBaseline
        COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_isa_regions.py
                $<TARGET_OBJECTS:CSC8503World> $<TARGET_OBJECTS:CSC8503Collision>
        COMMAND_EXPAND_LISTS)
endif()
