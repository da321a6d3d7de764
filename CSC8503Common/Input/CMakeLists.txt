# Keyboard and mouse state for one frame, and the names of keys and buttons.
add_library(CSC8503Input STATIC
    Keyboard.cpp
    KeyNames.cpp
    Mouse.cpp
)
target_include_directories(CSC8503Input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CSC8503Input PUBLIC CSC8503Maths PRIVATE ncl_warnings)
