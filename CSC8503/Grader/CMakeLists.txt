# The grader (tools/grade.sh): its oracle, sections, child-process runner and writers, built once
# as CSC8503Grader; a grader executable is that library linked with one student folder's library
# (ncl_add_student_library), whose functions its checks call by name.
find_package(nlohmann_json REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 REQUIRED)

add_library(CSC8503Grader STATIC
    BeyondSection.cpp
    CameraSections.cpp
    CheckFormat.cpp
    DemoPictures.cpp
    GradePage.cpp
    GradeReport.cpp
    Oracle.cpp
    SectionRunner.cpp
    ShapeCases.cpp
    ShapeSections.cpp
    TheorySections.cpp
    WorldSections.cpp
)
target_include_directories(CSC8503Grader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(CSC8503Grader PUBLIC CSC8503ExerciseSupport
    PRIVATE CSC8503Text nlohmann_json::nlohmann_json pugixml ncl_warnings)

# main() and its command line, for every grader; the folder comes from ncl_add_grader.
add_library(CSC8503GraderMain STATIC GraderMain.cpp)
target_link_libraries(CSC8503GraderMain PUBLIC CSC8503Grader PRIVATE CLI11::CLI11 ncl_warnings)

# ncl_add_grader(<target> <folder> [SANITIZE]): a csc8503-grade for a student folder, with its own
# build of the folder (<target>-code): no inlining and no sibling calls, so that a crash or a time
# limit is reported in the student's innermost function; SANITIZE adds ASan and UBSan, whose
# reports name the student's file and line.
function(ncl_add_grader target folder)
    cmake_parse_arguments(G "SANITIZE" "" "" ${ARGN})
    get_filename_component(dir "${folder}" ABSOLUTE)
    ncl_add_student_library(${target}-code "${dir}")
    target_compile_options(${target}-code PRIVATE -fno-inline -fno-optimize-sibling-calls)
    set(flag false)
    if(G_SANITIZE)
        set(flag true)
        target_compile_options(${target}-code PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                               -fno-sanitize-recover=undefined)
    endif()
    set(source ${CMAKE_CURRENT_BINARY_DIR}/${target}-folder.cpp)
    string(CONCAT text "// What ${target} grades (written by ncl_add_grader).\n"
           "extern const char* const NCLGraderStudentDir;\nextern const bool NCLGraderSanitized;\n"
           "const char* const NCLGraderStudentDir = \"${dir}\";\nconst bool NCLGraderSanitized = ${flag};\n")
    file(CONFIGURE OUTPUT ${source} CONTENT "${text}")
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE CSC8503GraderMain CSC8503Grader ${target}-code)
    # -rdynamic: a crash or a time limit names the student's function (dladdr, SectionRunner.cpp).
    target_link_options(${target} PRIVATE -rdynamic)
    if(G_SANITIZE)
        target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    endif()
endfunction()

# In the exercise build (NCL_EXERCISE_DIR, tools/grade.sh): csc8503-grade for that folder.
if(NCL_EXERCISE_DIR)
    option(NCL_GRADE_SANITIZE "csc8503-grade runs the student's code built with ASan + UBSan" OFF)
    if(NCL_GRADE_SANITIZE)
        ncl_add_grader(csc8503-grade "${NCL_EXERCISE_DIR}" SANITIZE)
    else()
        ncl_add_grader(csc8503-grade "${NCL_EXERCISE_DIR}")
    endif()
endif()
