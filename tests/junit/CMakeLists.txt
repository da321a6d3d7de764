# JUnit.DemoOutput: the demo's --junit file against the common JUnit schema (junit.xsd, with
# xmllint) and against what the demo reported (check_junit.py). .ci/run validates CTest's own
# JUnit output with the same script and schema.
if(NOT TARGET csc8503-demo)
    return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME JUnit.DemoOutput
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_junit.py $<TARGET_FILE:csc8503-demo>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/demo)
set_tests_properties(JUnit.DemoOutput PROPERTIES TIMEOUT 300)
