# squashpose::deformer — the evaluation half: a Scene compiled once into an
# immutable Rig (animation, pose features, RBF, lattice, layers), evaluated per
# frame without allocating; shot sampling for the exporters and the viewer.
squashpose_add_library(deformer
  SOURCES
    animation.cpp
    diagnostics.cpp
    gltf_clip.cpp
    lattice.cpp
    layer.cpp
    per_vertex.cpp
    pose_features.cpp
    rbf.cpp
    rig.cpp
    shot_samples.cpp
    skinning.cpp
    weight_mode.cpp
    # private headers
    layer.h
  PUBLIC_HEADERS
    animation.h
    diagnostics.h
    gltf_clip.h
    instance_index.h
    lattice.h
    per_vertex.h
    pose_features.h
    rbf.h
    rig.h
    shot_samples.h
    skinning.h
    weight_mode.h
  PUBLIC_LIBS squashpose::scene squashpose::subdiv Eigen3::Eigen)
