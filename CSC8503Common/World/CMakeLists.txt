# Transform, GameObject, GameWorld and its acceleration structure, layers, query settings, the
# Camera and the rays it makes (the tutorial's CollisionDetection.h).
add_library(CSC8503World STATIC
    Camera.cpp
    CameraControl.cpp
    CameraRays.cpp
    GameObject.cpp
    GameWorld.cpp
    ObjectRaycast.cpp
    RayQueryPath.cpp
    Transform.cpp
    WorldBounds.cpp
    WorldBVH.cpp
    WorldBVHQuery.cpp
    WorldBVHQueryAVX2.cpp
    WorldBVHQueryAVX512.cpp
)
target_include_directories(CSC8503World PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)  # GameWorld::RaycastClosestBatch (std::jthread)
target_link_libraries(CSC8503World PUBLIC CSC8503Collision CSC8503Input CSC8503Debug Threads::Threads
    PRIVATE ncl_warnings)
