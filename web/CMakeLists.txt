# The page's WebAssembly module: quatviz.js + quatviz.wasm (C entry points in src/web_main.cpp,
# called from site/app.js), written into QUATVIZ_WEB_OUT (scripts/web: build/web).
set(QUATVIZ_WEB_OUT "${CMAKE_BINARY_DIR}/site" CACHE PATH "where the module is written")
add_executable(quatviz_web src/web_main.cpp)
target_link_libraries(quatviz_web PRIVATE quatviz::demos quatviz::gl quatviz_build_flags)
set_target_properties(quatviz_web PROPERTIES OUTPUT_NAME quatviz SUFFIX .js RUNTIME_OUTPUT_DIRECTORY ${QUATVIZ_WEB_OUT})
target_link_options(quatviz_web PRIVATE
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1 -sMODULARIZE=1 -sEXPORT_NAME=createQuatviz
  -sENVIRONMENT=web -sEXPORTED_RUNTIME_METHODS=ccall,cwrap,UTF8ToString,FS -sFILESYSTEM=1)
