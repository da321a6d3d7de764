# The scene renderer: GameTechRenderer (world + Debug lines/text + cursor, pick map) over the
# OGLScene layer (Plugins/OpenGLRendering/Scene). It reads a GameWorld and never the game: the
# game's choices (which layer is the floor) come in as options.
if(NOT TARGET OGLScene)
    return()
endif()

add_library(GameTechRenderer STATIC
    GameTechRenderer.cpp
    GameTechRendererMeshes.cpp
    GameTechRendererPick.cpp
    OverlayGeometry.cpp
)
target_include_directories(GameTechRenderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(GameTechRenderer PUBLIC OGLScene OpenGLRendering CSC8503Common ncl_assets PRIVATE ncl_warnings)
