if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/Script/CMakeLists.txt)
    add_subdirectory(Script)
endif()

# The tutorial's game logic, without GL: world set-up, camera, selection, sight rays, layers.
add_library(CSC8503Game STATIC
    Game/TutorialGame.cpp
)
target_include_directories(CSC8503Game PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Game)
target_compile_definitions(CSC8503Game PUBLIC NCL_ASSET_DIR="${PROJECT_SOURCE_DIR}/Assets/")
target_link_libraries(CSC8503Game PUBLIC CSC8503Common PRIVATE ncl_warnings)

# Until the demo exists: a small example that builds a world and prints what a few rays hit.
add_executable(world-query-example WorldQueryExample.cpp)
target_link_libraries(world-query-example PRIVATE CSC8503Common ncl_warnings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/Renderer/CMakeLists.txt)
    add_subdirectory(Renderer)
endif()

# The demo: TutorialGame driven by a script, rendered headless to PNGs, with an event log.
if(TARGET GameTechRenderer AND TARGET CSC8503Script)
    find_package(CLI11 REQUIRED)
    find_package(nlohmann_json REQUIRED)
    add_library(CSC8503Demo STATIC
        Demo/DemoOptions.cpp
        Demo/DemoRun.cpp
        Demo/EventLog.cpp
        Demo/Expectations.cpp
        Demo/SceneJson.cpp
    )
    target_include_directories(CSC8503Demo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/Demo)
    target_link_libraries(CSC8503Demo PUBLIC CSC8503Game CSC8503Script GameTechRenderer OpenGLRendering
        nlohmann_json::nlohmann_json CLI11::CLI11 PRIVATE ncl_warnings)

    add_executable(csc8503-demo main.cpp)
    target_link_libraries(csc8503-demo PRIVATE CSC8503Demo ncl_warnings)
endif()
