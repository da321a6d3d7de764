# The plugins over the engine: FileIO (GL-free files, images, PNG), then OpenGLRendering (every
# GL call), which links FileIO.
add_subdirectory(FileIO)
add_subdirectory(OpenGLRendering)
