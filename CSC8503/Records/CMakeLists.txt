# The records a run leaves, without GL: RayEvent (one ray the game cast) and their JSON, with the
# scene dump (SceneJson). The demo and the fuzzers link it.
find_package(nlohmann_json REQUIRED)
add_library(CSC8503Records STATIC SceneJson.cpp)
target_include_directories(CSC8503Records PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CSC8503Records PUBLIC CSC8503Common nlohmann_json::nlohmann_json PRIVATE ncl_warnings)
