# Rays, collision volumes and every ray test: primitives on plain numbers, shape tests on a plain
# Pose, triangle meshes with OBJ loading, and the generic BVH. Knows nothing of GameObject,
# Transform, Camera, GL, assets or the script.
add_library(CSC8503Collision STATIC
    AABBVolume.cpp
    BVH.cpp
    BVHBuild.cpp
    BVHBuildSplit.cpp
    BVHValidate.cpp
    CapsuleVolume.cpp
    CollisionVolume.cpp
    MeshVolume.cpp
    OBBVolume.cpp
    OBJLoader.cpp
    Ray.cpp
    RayPrimitives.cpp
    RayQueryPathChoice.cpp
    RayShapes.cpp
    SphereVolume.cpp
    TriangleMesh.cpp
)
target_include_directories(CSC8503Collision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(tinyobjloader REQUIRED)  # OBJ meshes (Debian: libtinyobjloader-dev)
target_link_libraries(CSC8503Collision PUBLIC CSC8503Maths PRIVATE tinyobjloader::tinyobjloader ncl_warnings)
