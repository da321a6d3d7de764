# ncl_add_student_library(<target> <folder>): a static library of a student's folder (the four
# files of CSC8503/Exercise/Template) with what they need: the exercise headers (Include/) and
# CSC8503ExerciseSupport (the framework's capsule and mesh tests, the engine libraries). The
# student's functions live in namespace NCL::CSC8503::Exercise, so a program may link any number
# of these beside the reference engine. Student code gets the usual warnings, never -Werror.
function(ncl_add_student_library target folder)
    # The files of a student folder (CSC8503/Exercise/Template, tools/exercise.sh).
    set(NCL_STUDENT_FILES CollisionDetection.cpp GameWorld.cpp CameraRays.cpp FurtherWork.cpp)
    get_filename_component(dir "${folder}" ABSOLUTE)
    set(sources "")
    foreach(file IN LISTS NCL_STUDENT_FILES)
        if(NOT EXISTS "${dir}/${file}")
            message(FATAL_ERROR "ncl_add_student_library(${target}): ${dir}/${file} is missing "
                "(a student folder holds ${NCL_STUDENT_FILES}; tools/exercise.sh init makes one)")
        endif()
        list(APPEND sources "${dir}/${file}")
    endforeach()
    add_library(${target} STATIC ${sources})
    target_link_libraries(${target} PUBLIC CSC8503ExerciseSupport)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
    # Reconfigure when a file of the folder is replaced (the list itself is fixed).
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${sources})
endfunction()
