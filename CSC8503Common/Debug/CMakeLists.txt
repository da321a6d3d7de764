# The tutorial's Debug::DrawLine / Debug::Print, recorded as data for a renderer to draw.
add_library(CSC8503Debug STATIC
    Debug.cpp
)
target_include_directories(CSC8503Debug PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CSC8503Debug PUBLIC CSC8503Maths PRIVATE ncl_warnings)
