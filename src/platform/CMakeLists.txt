# quatviz::platform: where OpenGL contexts come from: headless EGL contexts (and, for the
# viewer, GLFW windows).
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
quatviz_add_library(platform
  SOURCES
    headless_context.cpp
  DEPENDS quatviz::gl
  PRIVATE_LINK OpenGL::EGL)
