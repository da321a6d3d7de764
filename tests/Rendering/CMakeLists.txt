ncl_add_test_area(RenderingTests
    AtomicFileTests.cpp
    GLFunctionsTests.cpp
    HeadlessContextTests.cpp
    ImageTests.cpp
    InputFileTests.cpp
    OffscreenFramebufferTests.cpp
    OGLShaderTests.cpp
    OutputFolderTests.cpp
    PNGWriterTests.cpp
)
target_link_libraries(RenderingTests PRIVATE OpenGLRendering NCLFileIO)
target_compile_definitions(RenderingTests PRIVATE NCL_RENDERING_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# GameTechRenderer's skipped passes against fresh renderers (the renderer and the game's world).
if(TARGET GameTechRenderer AND TARGET CSC8503Game)
    ncl_add_test_area(RenderPassTests RenderPassSkipTests.cpp)
    target_link_libraries(RenderPassTests PRIVATE GameTechRenderer CSC8503Game)
endif()
