# quatviz::gl: the OpenGL 3.3 core renderer of scenes. It uses the context that is current;
# it makes none. libglvnd's libOpenGL provides the core entry points, FreeType the labels'
# glyphs, libpng the images.
# The web build draws with WebGL 2 (OpenGL ES 3.0, QUATVIZ_GLES) and reads a baked glyph atlas:
# no FreeType and no libpng there (the page saves PNGs from the canvas).
set(gl_sources font.cpp image.cpp renderer.cpp text_drawing.cpp chart_panel.cpp)
if(EMSCRIPTEN)
  quatviz_add_library(gl SOURCES ${gl_sources} DEPENDS quatviz::scene)
  target_compile_definitions(quatviz_gl PRIVATE QUATVIZ_GLES=1)
  return()
endif()

find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
quatviz_add_library(gl
  SOURCES ${gl_sources} png_io.cpp
  DEPENDS quatviz::scene
  PRIVATE_LINK OpenGL::OpenGL Freetype::Freetype PNG::PNG)
target_compile_definitions(quatviz_gl PRIVATE QUATVIZ_HAVE_FREETYPE=1)

# Bakes the labels' glyph atlas for the builds without FreeType (the web build reads it).
add_executable(quatviz_bake_font EXCLUDE_FROM_ALL bake_font.cpp)
target_link_libraries(quatviz_bake_font PRIVATE quatviz::gl quatviz_build_flags)
