# Until the demo exists: a small example that builds a world and prints what a few rays hit.
add_executable(world-query-example WorldQueryExample.cpp)
target_link_libraries(world-query-example PRIVATE CSC8503Common ncl_warnings)
