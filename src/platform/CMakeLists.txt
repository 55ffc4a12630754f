# quatviz::platform: where OpenGL contexts come from: headless EGL contexts, and GLFW windows
# with Dear ImGui for the viewer. Debian's libimgui-dev ships the library and, as sources, its
# GLFW and OpenGL 3 back ends, which are compiled in here.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 REQUIRED)
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(IMGUI_LIBRARY imgui REQUIRED)
# Debian builds ImGui against its packaged stb (libstb-dev, a dependency of libimgui-dev).
find_library(STB_LIBRARY stb REQUIRED)
find_path(IMGUI_BACKENDS_DIR imgui_impl_glfw.cpp
  PATHS /usr/share/doc/libimgui-dev/examples/backends ${IMGUI_INCLUDE_DIR}/backends
  NO_DEFAULT_PATH REQUIRED)

quatviz_add_library(platform
  SOURCES
    headless_context.cpp
    window.cpp
    ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
    ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp
  DEPENDS quatviz::gl
  PRIVATE_LINK OpenGL::EGL OpenGL::OpenGL glfw ${IMGUI_LIBRARY} ${STB_LIBRARY} ${CMAKE_DL_LIBS})
# ImGui's headers are the viewer's (apps/), not part of the installed interface.
target_include_directories(quatviz_platform PUBLIC
  $<BUILD_INTERFACE:${IMGUI_INCLUDE_DIR}> $<BUILD_INTERFACE:${IMGUI_INCLUDE_DIR}/backends>)
# The back ends are third-party sources: build them without the project's warnings.
set_source_files_properties(${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp
  PROPERTIES COMPILE_OPTIONS "-w")
