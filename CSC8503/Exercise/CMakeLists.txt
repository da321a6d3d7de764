# Doing the tutorial yourself: the student's side of the exercise.
#  - CSC8503ExerciseSupport and ncl_add_student_library (StudentLibrary.cmake): a student folder
#    as a library, in any build.
#  - With NCL_EXERCISE_DIR set (preset "exercise"): the engine's world query and camera rays are
#    the student's (Bridge/), so the demo, the renderer, scripts and reports run on that folder.
include(${CMAKE_CURRENT_SOURCE_DIR}/StudentLibrary.cmake)

add_library(CSC8503ExerciseSupport STATIC Support/ProvidedVolumes.cpp)
target_include_directories(CSC8503ExerciseSupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Include)
target_link_libraries(CSC8503ExerciseSupport PUBLIC CSC8503World CSC8503Collision CSC8503Maths CSC8503Debug
    PRIVATE ncl_warnings)

if(NCL_EXERCISE_DIR)
    message(STATUS "Exercise build on ${NCL_EXERCISE_DIR}")
    ncl_add_student_library(ncl_exercise_student "${NCL_EXERCISE_DIR}")
    add_library(CSC8503ExerciseBridge STATIC Bridge/ExerciseWorldQuery.cpp Bridge/ExerciseCameraRays.cpp)
    target_link_libraries(CSC8503ExerciseBridge PUBLIC ncl_exercise_student CSC8503World PRIVATE ncl_warnings)
    # Every user of the whole engine (the game, the demo, the tools) gets the student's query.
    target_link_libraries(CSC8503Common INTERFACE CSC8503ExerciseBridge)
endif()
