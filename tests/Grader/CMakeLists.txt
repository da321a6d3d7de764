# Grader.*: the grader graded. A grader is built for the stubs (CSC8503/Exercise/Template), the
# reference solution (Solution), the tutorial's listings as printed (Listings) and each wrong
# solution: solutions/NAME.patch applied over Solution at configure time (one mistake each, the
# patch's header says which). check_grades.py runs each and checks what it must fail; then
# Grader.EveryCheckFails prints, for every check, the wrong solutions that fail it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(NCL_PATCH_EXECUTABLE patch REQUIRED)

set(exercise ${PROJECT_SOURCE_DIR}/CSC8503/Exercise)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_grades.py)
file(GLOB solution_files RELATIVE ${exercise}/Solution CONFIGURE_DEPENDS ${exercise}/Solution/*.cpp)

# Solutions graded as tools/grade.sh --sanitize does (ASan + UBSan): their mistake only shows so.
set(sanitized_solutions overflow)

function(ncl_grader_test name folder)
    if(name IN_LIST sanitized_solutions)
        ncl_add_grader(grade-${name} "${folder}" SANITIZE)
    else()
        ncl_add_grader(grade-${name} "${folder}")
    endif()
    add_test(NAME Grader.${name} COMMAND ${Python3_EXECUTABLE} ${check} grade $<TARGET_FILE:grade-${name}> ${name} ${out}
                                         ${PROJECT_SOURCE_DIR})
    set_tests_properties(Grader.${name} PROPERTIES TIMEOUT 120 FIXTURES_SETUP grader-runs
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endfunction()

ncl_grader_test(template ${exercise}/Template)
ncl_grader_test(solution ${exercise}/Solution)
ncl_grader_test(listings ${exercise}/Listings)

file(GLOB patches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solutions/*.patch)
foreach(patch IN LISTS patches)
    get_filename_component(name ${patch} NAME_WE)
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/solutions/.${name})
    set(folder ${CMAKE_CURRENT_BINARY_DIR}/solutions/${name})
    file(REMOVE_RECURSE ${scratch})
    file(MAKE_DIRECTORY ${folder})
    foreach(f IN LISTS solution_files)
        file(COPY ${exercise}/Solution/${f} DESTINATION ${scratch})
        set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${exercise}/Solution/${f})
    endforeach()
    execute_process(COMMAND ${NCL_PATCH_EXECUTABLE} -p1 -s -d ${scratch} -i ${patch}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE said ERROR_VARIABLE said)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${patch} does not apply to ${exercise}/Solution: ${said}")
    endif()
    # Copied only when changed, so a reconfigure does not rebuild every wrong solution.
    foreach(f IN LISTS solution_files)
        file(COPY_FILE ${scratch}/${f} ${folder}/${f} ONLY_IF_DIFFERENT)
    endforeach()
    file(REMOVE_RECURSE ${scratch})
    ncl_grader_test(${name} ${folder})
endforeach()

add_test(NAME Grader.EveryCheckFails COMMAND ${Python3_EXECUTABLE} ${check} table ${out} ${PROJECT_SOURCE_DIR})
set_tests_properties(Grader.EveryCheckFails PROPERTIES FIXTURES_REQUIRED grader-runs TIMEOUT 60)
