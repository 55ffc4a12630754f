#pragma once
// The OpenGL 3.3 core API. libglvnd's libOpenGL exports the core entry points, so no loader is
// needed; prototypes come from Khronos's glcorearb.h. The web build (QUATVIZ_GLES, emscripten)
// draws with WebGL 2, whose OpenGL ES 3.0 API has every call the renderer makes.
#ifdef QUATVIZ_GLES
#include <GLES3/gl3.h>
#else
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#endif
