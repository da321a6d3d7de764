# The world: GameWorld and the Camera with the rays it makes (the tutorial's CollisionDetection.h)
# here; the objects (GameObject, Transform, layers) in Objects/; the ray query over them, its
# acceleration structure and settings in Query/. One library, three folders, arrows one way:
# World -> Query -> Objects.
add_library(CSC8503World STATIC
    Camera.cpp
    CameraRays.cpp
    GameWorld.cpp
    ObjectRaycast.cpp
    Objects/GameObject.cpp
    Objects/Transform.cpp
)
target_include_directories(CSC8503World PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/Objects)
add_subdirectory(Query)
find_package(Threads REQUIRED)  # GameWorld::RaycastClosestBatch (std::jthread)
target_link_libraries(CSC8503World PUBLIC CSC8503Collision Threads::Threads PRIVATE ncl_warnings)
