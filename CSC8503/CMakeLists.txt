# The asset folder every default path starts from, DefaultAssetDir() (Assets/AssetDir.h).
# NCL_ASSET_DIR is defined here and nowhere else; the targets that link this see it too.
add_library(ncl_assets STATIC Assets/AssetDir.cpp)
target_include_directories(ncl_assets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Assets)
target_compile_definitions(ncl_assets PUBLIC NCL_ASSET_DIR="${PROJECT_SOURCE_DIR}/Assets/")
target_link_libraries(ncl_assets PRIVATE ncl_warnings)

add_subdirectory(Text)
add_subdirectory(Script)
add_subdirectory(Records)
add_subdirectory(Exercise)  # ncl_add_student_library; with NCL_EXERCISE_DIR the exercise build
add_subdirectory(Grader)    # the grader library, ncl_add_grader; csc8503-grade in the exercise build

# The tutorial's game logic, without GL: world set-up, camera, selection, sight rays, layers,
# and GameLoop, the one owner of a frame.
add_library(CSC8503Game STATIC
    Game/CameraControl.cpp
    Game/GameLoop.cpp
    Game/TutorialGame.cpp
)
target_include_directories(CSC8503Game PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Game)
target_link_libraries(CSC8503Game PUBLIC CSC8503Records CSC8503Common ncl_assets PRIVATE ncl_warnings)

# A small example without GL: builds a world and prints what a few rays hit.
add_executable(world-query-example WorldQueryExample.cpp)
target_link_libraries(world-query-example PRIVATE CSC8503Common ncl_warnings)

add_subdirectory(Renderer)

if(TARGET GameTechRenderer)
    # render-scene: the default TutorialGame world (optionally clicked) rendered to a PNG.
    add_executable(render-scene RenderTool.cpp)
    set_target_properties(render-scene PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/Renderer)
    target_link_libraries(render-scene PRIVATE GameTechRenderer CSC8503Game ncl_warnings)
endif()

# The demo: TutorialGame driven by a script, rendered headless to PNGs, with an event log.
if(TARGET GameTechRenderer AND TARGET CSC8503Script)
    find_package(CLI11 REQUIRED)
    find_package(pugixml REQUIRED)   # --junit (Debian: libpugixml-dev)
    add_library(CSC8503Demo STATIC
        Demo/DemoMessages.cpp
        Demo/DemoOptions.cpp
        Demo/DemoScene.cpp
        Demo/EventLog.cpp
        Demo/Expectations.cpp
        Demo/OutputPlan.cpp
        Demo/JUnitReport.cpp
        Demo/PictureChecks.cpp
        Demo/ProgressLine.cpp
        Demo/ReportPage.cpp
        Demo/RunRecord.cpp
        Demo/RunWriters.cpp
        Demo/Session/RunDemo.cpp
        Demo/Session/SessionObserve.cpp
        Demo/Session/SessionPlay.cpp
        Demo/Session/SessionRecords.cpp
        Demo/Session/SessionSetup.cpp
    )
    # Demo/Session (DemoSession, the run's internals) is private: users see DemoRun.h.
    target_include_directories(CSC8503Demo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Demo
                               PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/Demo/Session)
    target_link_libraries(CSC8503Demo PUBLIC CSC8503Game CSC8503Records CSC8503Script GameTechRenderer OpenGLRendering
        NCLVideo CLI11::CLI11 PRIVATE CSC8503Text pugixml ncl_warnings)

    add_executable(csc8503-demo main.cpp)
    target_link_libraries(csc8503-demo PRIVATE CSC8503Demo ncl_warnings)
endif()
