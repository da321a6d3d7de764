# The world: GameWorld and the Camera with the rays it makes (the tutorial's CollisionDetection.h)
# here; the objects (GameObject, Transform, layers) in Objects/; the ray query over them, its
# acceleration structure and settings in Query/. One library, three folders, arrows one way:
# World -> Query -> Objects.
add_library(CSC8503World STATIC
    Camera.cpp
    GameWorld.cpp
    ObjectRaycast.cpp
    Objects/GameObject.cpp
    Objects/Transform.cpp
)
target_include_directories(CSC8503World PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/Objects)
add_subdirectory(Query)
# The camera rays and GameWorld's queries, unless the exercise build (NCL_EXERCISE_DIR,
# CSC8503/Exercise) takes them from a student's folder.
if(NOT NCL_EXERCISE_DIR)
    target_sources(CSC8503World PRIVATE CameraRays.cpp GameWorldQuery.cpp)
endif()
find_package(Threads REQUIRED)  # GameWorld::RaycastClosestBatch (std::jthread)
target_link_libraries(CSC8503World PUBLIC CSC8503Collision Threads::Threads PRIVATE ncl_warnings)
