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

# Solutions graded as tools/grade.sh --sanitize does (ASan + UBSan): their mistake only shows so.
set(sanitized_solutions overflow)

# The whole build sanitized (the asan preset): check_grades.py then allows a crash that the
# sanitizers stop to be named by the function the check called.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    set(sanitized_build 1)
else()
    set(sanitized_build 0)
endif()

function(ncl_grader_test name folder)
    set(grader_args "")
    if(name IN_LIST sanitized_solutions)
        ncl_add_grader(grade-${name} "${folder}" SANITIZE)
        set(grader_args "--wall 30 --cpu 20")  # every check crashes, restarts and symbolizes
    else()
        ncl_add_grader(grade-${name} "${folder}")
    endif()
    add_test(NAME Grader.${name} COMMAND ${Python3_EXECUTABLE} ${check} grade $<TARGET_FILE:grade-${name}> ${name} ${out}
                                         ${PROJECT_SOURCE_DIR})
    set_tests_properties(Grader.${name} PROPERTIES TIMEOUT 120 FIXTURES_SETUP grader-runs
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:verify_asan_link_order=0:allocator_may_return_null=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;NCL_GRADER_SANITIZED_BUILD=${sanitized_build};NCL_GRADER_ARGS=${grader_args}")
endfunction()

# A graded folder made in the build tree: the template's four files (what the student starts with,
# the provided CameraRays.cpp among them), then those of each LAYERS folder over them (Solution and
# Listings hold only the files they write), then PATCH applied. Files are copied only when changed,
# so a reconfigure does not rebuild every grader.
function(ncl_student_folder name)
    cmake_parse_arguments(F "" "PATCH" "LAYERS" ${ARGN})
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/solutions/.${name})
    set(folder ${CMAKE_CURRENT_BINARY_DIR}/solutions/${name})
    file(REMOVE_RECURSE ${scratch})
    file(MAKE_DIRECTORY ${scratch} ${folder})
    foreach(layer IN ITEMS ${exercise}/Template ${F_LAYERS})
        file(GLOB files CONFIGURE_DEPENDS ${layer}/*.cpp)
        # COPY_FILE, not file(COPY): file(COPY) skips a file whose copy has the same timestamp,
        # and a fresh clone gives the template and the solution the same one.
        foreach(f IN LISTS files)
            get_filename_component(leaf ${f} NAME)
            file(COPY_FILE ${f} ${scratch}/${leaf})
        endforeach()
    endforeach()
    if(F_PATCH)
        execute_process(COMMAND ${NCL_PATCH_EXECUTABLE} -p1 -s -d ${scratch} -i ${F_PATCH}
                        RESULT_VARIABLE rc OUTPUT_VARIABLE said ERROR_VARIABLE said)
        if(NOT rc EQUAL 0)
            message(FATAL_ERROR "${F_PATCH} does not apply to ${F_LAYERS}: ${said}")
        endif()
    endif()
    file(GLOB files RELATIVE ${scratch} ${scratch}/*.cpp)
    foreach(f IN LISTS files)
        file(COPY_FILE ${scratch}/${f} ${folder}/${f} ONLY_IF_DIFFERENT)
    endforeach()
    file(REMOVE_RECURSE ${scratch})
    ncl_grader_test(${name} ${folder})
endfunction()

ncl_grader_test(template ${exercise}/Template)
ncl_student_folder(solution LAYERS ${exercise}/Solution)
ncl_student_folder(listings LAYERS ${exercise}/Listings)

file(GLOB patches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solutions/*.patch)
foreach(patch IN LISTS patches)
    get_filename_component(name ${patch} NAME_WE)
    ncl_student_folder(${name} LAYERS ${exercise}/Solution PATCH ${patch})
endforeach()

add_test(NAME Grader.EveryCheckFails COMMAND ${Python3_EXECUTABLE} ${check} table ${out} ${PROJECT_SOURCE_DIR})
set_tests_properties(Grader.EveryCheckFails PROPERTIES FIXTURES_REQUIRED grader-runs TIMEOUT 60)

# Grade pages read back in headless chromium against their grade.json (check_grade_page.py):
# one with a sanitizer report full of '<' and '&', the stubs' and one wrong solution's.
add_test(NAME Grader.PageOpensInBrowser COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_grade_page.py
                                        ${out} ${CMAKE_CURRENT_BINARY_DIR}/browser overflow template first-hit)
set_tests_properties(Grader.PageOpensInBrowser PROPERTIES FIXTURES_REQUIRED grader-runs TIMEOUT 300)
