# quatviz::gl: the OpenGL 3.3 core renderer of scenes. It uses the context that is current;
# it makes none. libglvnd's libOpenGL provides the core entry points, FreeType the labels'
# glyphs, libpng the images.
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
quatviz_add_library(gl
  SOURCES
    font.cpp
    image.cpp
    renderer.cpp
  DEPENDS quatviz::scene
  PRIVATE_LINK OpenGL::OpenGL Freetype::Freetype PNG::PNG)
