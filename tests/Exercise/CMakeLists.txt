# The exercise build (CSC8503/Exercise, preset "exercise"): configured and built in a tree of its
# own on the template, then on the solution, and compared with this build's demo (the reference)
# on the default script. One full demo build: run alone, with a long limit.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
if(TARGET csc8503-demo)
    add_test(NAME Exercise.TemplateAndSolutionBuildAndRun
        COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_exercise.py
            --source ${PROJECT_SOURCE_DIR} --tree ${CMAKE_CURRENT_BINARY_DIR}/tree
            --reference-demo $<TARGET_FILE:csc8503-demo>
            --werror $<IF:$<BOOL:${NCL_WARNINGS_AS_ERRORS}>,ON,OFF>)
    set_tests_properties(Exercise.TemplateAndSolutionBuildAndRun PROPERTIES RUN_SERIAL TRUE TIMEOUT 1800)
endif()
