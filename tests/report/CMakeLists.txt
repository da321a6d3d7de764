# Report.OpensInBrowser: the demo's --report page in headless chromium (check_report.py says what
# it checks: every picture, expect line and ray on the page, every image loaded, no network
# request, fits a phone and a 1280 px window).
if(NOT TARGET csc8503-demo)
    return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Report.OpensInBrowser
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py $<TARGET_FILE:csc8503-demo>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(Report.OpensInBrowser PROPERTIES TIMEOUT 600)
