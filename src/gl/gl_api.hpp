#pragma once
// The OpenGL 3.3 core API. libglvnd's libOpenGL exports the core entry points, so no loader is
// needed; prototypes come from Khronos's glcorearb.h.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
