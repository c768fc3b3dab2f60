#pragma once
// Scene files (JSON, docs/scene-format.md). Loading checks everything and
// reports every problem as one line naming the file and the JSON path
// (`ball.json: layers[0].instances[2].frame: expected an integer, got "12a"`);
// saving writes the same document back in a stable key order, atomically.
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace squashpose::scene {

/// Reads and checks a scene file, then loads what it refers to (paths relative
/// to the scene file): the cage (with the scheme override applied), the
/// per-vertex frames, the sculpt files. Throws InputError whose what() has one
/// line per problem (at most 20 and a count), each "FILE: PATH: what"; JSON
/// syntax errors are "FILE:LINE:COLUMN: JSON syntax error …".
Scene loadScene(const std::string& path);

/// As loadScene, from text; `path` names the scene in messages and is the
/// base of its relative paths (it need not exist). Scene::path is set to it.
Scene parseScene(std::string_view text, const std::string& path);

/// The scene as JSON text, keys in the documented order, numbers in the
/// shortest form that reads back exactly. parseScene(sceneToJson(s)) equals s,
/// and sceneToJson of that is the same bytes. A sculpt instance without a
/// sculptFile is written as a reference to defaultSculptFile() (saveScene
/// writes that file); a Delta instance is written inline.
std::string sceneToJson(const Scene& scene);

/// Writes the scene to `path` and every sculpt file whose contents differ from
/// the instance's shape (edited in memory, or new), all or nothing: they are
/// staged in a folder beside the scene and moved into place together
/// (base/staging_folder.h), so an interrupted save leaves the old files or,
/// once the leftovers are dealt with, the new ones. (A sculpt file outside the
/// scene's folder is written on its own, atomically, before the rest.) When
/// `path` is in another folder than scene.path, the relative paths written are
/// rebased so they still name the same files. Throws InputError naming the
/// final path of a file that cannot be written; nothing is changed then.
void saveScene(const Scene& scene, const std::string& path);

/// The folder relative paths in `scene` are relative to: scene.path's folder,
/// or "." for an unsaved scene.
std::string sceneDirectory(const Scene& scene);

/// Where a sculpt instance that has no sculptFile is saved, relative to the
/// scene: "<scene stem>.<layer>.<instance>.obj", names reduced to [A-Za-z0-9_-].
std::string defaultSculptFile(const Scene& scene, int layer, int instance);

}  // namespace squashpose::scene
