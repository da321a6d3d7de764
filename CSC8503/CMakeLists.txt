if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/Script/CMakeLists.txt)
    add_subdirectory(Script)
endif()

# Until the demo exists: a small example that builds a world and prints what a few rays hit.
add_executable(world-query-example WorldQueryExample.cpp)
target_link_libraries(world-query-example PRIVATE CSC8503Common ncl_warnings)
