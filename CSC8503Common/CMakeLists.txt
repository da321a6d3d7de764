# The engine, one library per tier folder; arrows point one way (tools/check_layers.py checks it):
#   Maths <- Collision <- World,   Maths <- Input,   Maths <- Debug.
# No GL, no assets, no script anywhere here: the renderer and the game depend on these, never the
# reverse. Each library exports its own folder, so includes use the tutorial's short names
# (#include "GameWorld.h").
add_subdirectory(Maths)
add_subdirectory(Collision)
add_subdirectory(Input)
add_subdirectory(Debug)
add_subdirectory(World)

# Everything above, for code that uses the whole engine (the game, tests, tools).
add_library(CSC8503Common INTERFACE)
target_link_libraries(CSC8503Common INTERFACE CSC8503Maths CSC8503Collision CSC8503Input CSC8503Debug
    CSC8503World)
