if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/Script/CMakeLists.txt)
    add_subdirectory(Script)
endif()

# The tutorial's game logic, without GL: world set-up, camera, selection, sight rays, layers.
add_library(CSC8503Game STATIC
    Game/TutorialGame.cpp
)
target_include_directories(CSC8503Game PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Game)
target_link_libraries(CSC8503Game PUBLIC CSC8503Common PRIVATE ncl_warnings)

# Until the demo exists: a small example that builds a world and prints what a few rays hit.
add_executable(world-query-example WorldQueryExample.cpp)
target_link_libraries(world-query-example PRIVATE CSC8503Common ncl_warnings)
