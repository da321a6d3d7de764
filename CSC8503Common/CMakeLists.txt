# The engine library: maths, transforms, objects, the world, collision volumes and ray tests.
# No GL, no assets, no script: the renderer and the game depend on this, never the reverse.
add_library(CSC8503Common STATIC
    Maths/Matrix3.cpp
    Maths/Matrix4.cpp
    Maths/Quaternion.cpp
    Maths/Plane.cpp
    Ray.cpp
    CollisionVolume.cpp
    Camera.cpp
    Transform.cpp
    GameObject.cpp
    RayPrimitives.cpp
    RayShapes.cpp
    CameraRays.cpp
    BVH.cpp
    WorldBVH.cpp
    GameWorld.cpp
    Debug.cpp
    CameraControl.cpp
    Input/Keyboard.cpp
    Input/Mouse.cpp
    Input/KeyNames.cpp
    TriangleMesh.cpp
    OBJLoader.cpp
)
target_include_directories(CSC8503Common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(tinyobjloader REQUIRED)  # OBJ meshes (Debian: libtinyobjloader-dev)
target_link_libraries(CSC8503Common PRIVATE tinyobjloader::tinyobjloader ncl_warnings)
find_package(Threads REQUIRED)  # GameWorld::RaycastClosestBatch (std::jthread)
target_link_libraries(CSC8503Common PUBLIC Threads::Threads)
