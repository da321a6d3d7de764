# The scene renderer: GameTechRenderer (world + Debug lines/text + cursor, pick map) over the
# OGLScene layer (Plugins/OpenGLRendering/Scene), and render-scene, which renders the default
# TutorialGame world to a PNG.
if(NOT TARGET OpenGLRendering)
    return()
endif()
if(NOT TARGET OGLScene)
    add_subdirectory(${PROJECT_SOURCE_DIR}/Plugins/OpenGLRendering/Scene ${CMAKE_BINARY_DIR}/OGLScene)
endif()

add_library(GameTechRenderer STATIC
    GameTechRenderer.cpp
    OverlayGeometry.cpp
)
target_include_directories(GameTechRenderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(GameTechRenderer PUBLIC OGLScene OpenGLRendering CSC8503Game CSC8503Common PRIVATE ncl_warnings)

add_executable(render-scene ${CMAKE_CURRENT_SOURCE_DIR}/../RenderTool.cpp)
target_link_libraries(render-scene PRIVATE GameTechRenderer ncl_warnings)
