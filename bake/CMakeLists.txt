# squashpose::bake — the bake of a compiled Rig into files: the bake plan and
# its writers (GLB with morph targets, OBJ sequence, pose CSV, PNG plot), all
# staged and moved into place together.
# tiny_gltf.h includes stb_image*.h by bare name; Debian puts them under stb/.
find_path(SQUASHPOSE_STB_INCLUDE stb_image.h PATHS /usr/include/stb REQUIRED)
squashpose_add_library(bake
  SOURCES
    bake.cpp
    bake_memory.cpp
    export_csv.cpp
    export_glb.cpp
    export_glb_animation.cpp
    export_glb_mesh.cpp
    export_glb_nodes.cpp
    export_glb_rig.cpp
    export_glb_skin.cpp
    export_glb_stream.cpp
    export_glb_targets.cpp
    export_obj_sequence.cpp
    export_obj_sequence_commits.cpp
    export_plot.cpp
    export_plot_canvas.cpp
    export_plot_font.cpp
    text_fields.cpp
    # private headers
    export_glb_parts.h
    export_glb_stream.h
    export_obj_sequence_commits.h
    export_plot_canvas.h
    export_plot_font.h
    text_fields.h
  PUBLIC_HEADERS
    bake.h
    export_csv.h
    export_glb.h
    export_obj_sequence.h
    export_plot.h
  PUBLIC_LIBS squashpose::deformer
  PRIVATE_LIBS TinyGLTF::TinyGLTF)
target_include_directories(squashpose_bake SYSTEM PRIVATE ${SQUASHPOSE_STB_INCLUDE})
