# The scene-drawing layer over OpenGLRendering (which holds OGLShader): procedural meshes matching the
# collision volumes, textures. Added from Plugins/OpenGLRendering/CMakeLists.txt.
add_library(OGLScene STATIC
    ${CMAKE_CURRENT_LIST_DIR}/MeshGeneration.cpp
    ${CMAKE_CURRENT_LIST_DIR}/OGLMesh.cpp
    ${CMAKE_CURRENT_LIST_DIR}/OGLTexture.cpp
)
target_include_directories(OGLScene PUBLIC ${CMAKE_CURRENT_LIST_DIR})
target_link_libraries(OGLScene PUBLIC OpenGLRendering CSC8503Common PRIVATE ncl_warnings)
