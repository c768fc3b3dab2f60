// The "output" section: level, viewport level, limit, formats and base name.
#include <algorithm>

#include "scene/scene_keys.h"
#include "scene/scene_reader.h"

namespace squashpose::scene {

void SceneReader::readOutput(const Json& v, const std::string& path) {
  if (!r_.object(v, path, sceneKeys("output"))) return;
  OutputSettings& o = scene_.output;
  if (v.contains("level"))
    if (auto l = r_.integer(v["level"], childPath(path, "level"))) {
      if (*l >= 0 && *l <= 6)
        o.level = *l;
      else
        r_.problem(childPath(path, "level"), "expected 0..6, got " + std::to_string(*l));
    }
  if (v.contains("viewportLevel"))
    if (auto l = r_.integer(v["viewportLevel"], childPath(path, "viewportLevel"))) {
      if (*l >= 0 && *l <= 6)
        o.viewportLevel = static_cast<int>(*l);
      else
        r_.problem(childPath(path, "viewportLevel"), "expected 0..6, got " + std::to_string(*l));
    }
  if (v.contains("limit"))
    if (auto l = r_.boolean(v["limit"], childPath(path, "limit"))) o.limit = *l;
  if (v.contains("formats") && r_.array(v["formats"], childPath(path, "formats"))) {
    o.formats.clear();
    const Json& formats = v["formats"];
    for (std::size_t i = 0; i < formats.size(); ++i) {
      const std::string fp = indexPath(childPath(path, "formats"), i);
      const auto f = r_.string(formats[i], fp);
      if (!f) continue;
      if (!isOutputFormat(*f)) {
        r_.unknownChoice(fp, *f, outputFormatNames());
        continue;
      }
      if (std::find(o.formats.begin(), o.formats.end(), *f) != o.formats.end())
        r_.problem(fp, "\"" + *f + "\" is listed twice");
      else
        o.formats.push_back(*f);
    }
  }
  if (v.contains("name"))
    if (auto n = r_.string(v["name"], childPath(path, "name"))) {
      if (n->empty())
        r_.problem(childPath(path, "name"),
                   "a base name must not be empty (leave \"name\" out to use the "
                   "scene file's name)");
      else if (n->find_first_of(std::string("/\\\0", 3)) != std::string::npos || *n == "." || *n == "..")
        r_.problem(childPath(path, "name"),
                   "a file name without folders or NUL characters, got " + describeJson(v["name"]));
      else
        o.name = *n;
    }
}

}  // namespace squashpose::scene
