# Text helpers shared by the script parser, the scene loader, the demo and the grader: the "did you
# mean" suggestion (EditDistance), names escaped for a terminal or XML (TextEscape), and the HTML
# pages' escaping and style (HtmlText).
add_library(CSC8503Text STATIC EditDistance.cpp HtmlText.cpp TextEscape.cpp)
target_include_directories(CSC8503Text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CSC8503Text PRIVATE ncl_warnings)
