# quatviz::scene: what figures are made of (drawables, cameras, colour maps) and geometry built
# on quatviz::core. No GL.
quatviz_add_library(scene
  SOURCES
    camera.cpp
    colormap.cpp
    gltf.cpp
    json.cpp
    mesh.cpp
    mesh_io.cpp
    output_file.cpp
    s3_view.cpp
    scene.cpp
    shapes.cpp
    sweep.cpp
  DEPENDS quatviz::core)
