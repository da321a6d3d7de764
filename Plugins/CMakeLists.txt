# The plugins over the engine: FileIO (GL-free files, images, PNG), then OpenGLRendering (every
# GL call), which links FileIO, and Video (FFmpeg), which links FileIO and no GL.
add_subdirectory(FileIO)
add_subdirectory(OpenGLRendering)
add_subdirectory(Video)   # FFmpeg encoding of RGBA frames (GL-free)
