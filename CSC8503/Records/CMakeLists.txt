# The records a run leaves and reads, without GL: RayEvent (one ray the game cast) and their JSON,
# the scene dump (SceneJson) and scene files read back (SceneFile, SceneWorld). The demo and the
# fuzzers link it. Scenes and their meshes (MeshFile) are read through FileIO's ReadInputFile;
# the scene loader's "did you mean" comes from CSC8503Text's EditDistance.
find_package(nlohmann_json REQUIRED)
add_library(CSC8503Records STATIC MeshFile.cpp SceneJson.cpp SceneFile.cpp SceneWorld.cpp)
target_include_directories(CSC8503Records PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CSC8503Records PUBLIC CSC8503Common NCLFileIO nlohmann_json::nlohmann_json
    PRIVATE CSC8503Text ncl_warnings)
