# Vectors, matrices, quaternions and planes; knows nothing of shapes or objects.
add_library(CSC8503Maths STATIC
    Matrix3.cpp
    Matrix4.cpp
    Plane.cpp
    Quaternion.cpp
)
target_include_directories(CSC8503Maths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CSC8503Maths PRIVATE ncl_warnings)
