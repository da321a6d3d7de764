# Text helpers shared by the script parser and the scene loader: the "did you mean" suggestion.
add_library(CSC8503Text STATIC EditDistance.cpp)
target_include_directories(CSC8503Text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CSC8503Text PRIVATE ncl_warnings)
