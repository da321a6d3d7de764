# Text helpers shared by the script parser, the scene loader and the demo: the "did you mean"
# suggestion (EditDistance) and names escaped for a terminal or XML (TextEscape).
add_library(CSC8503Text STATIC EditDistance.cpp TextEscape.cpp)
target_include_directories(CSC8503Text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CSC8503Text PRIVATE ncl_warnings)
