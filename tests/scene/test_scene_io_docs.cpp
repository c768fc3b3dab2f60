// The scene documentation and JSON Schema cannot drift from the loader: every
// key the loader accepts is a row of docs/scene-format.md and a property of
// docs/scene.schema.json, and the schema has no property the loader refuses.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <functional>
#include <set>

#include "base/file_io.h"
#include "scene/scene_keys.h"

namespace squashpose::scene {
namespace {

const std::string kDocs = std::string(SQUASHPOSE_SOURCE_DIR) + "/docs/";

void collectProperties(const nlohmann::json& node, std::set<std::string>& out) {
  if (node.is_object()) {
    if (node.contains("properties") && node["properties"].is_object())
      for (const auto& [key, value] : node["properties"].items()) out.insert(key);
    for (const auto& [key, value] : node.items()) collectProperties(value, out);
  } else if (node.is_array()) {
    for (const auto& value : node) collectProperties(value, out);
  }
}

std::set<std::string> loaderKeys() {
  std::set<std::string> keys;
  for (const SceneKeyPlace& p : sceneKeyPlaces()) keys.insert(p.keys.begin(), p.keys.end());
  return keys;
}

TEST(SceneDocs, EveryAcceptedKeyIsATableRowOfTheFormatPage) {
  const std::string doc = readWholeFile(kDocs + "scene-format.md");
  for (const SceneKeyPlace& p : sceneKeyPlaces())
    for (const std::string& key : p.keys)
      EXPECT_NE(doc.find("| `" + key + "` |"), std::string::npos)
          << "docs/scene-format.md has no row for `" << key << "` (at \"" << p.place << "\")";
}

TEST(SceneDocs, SchemaPropertiesAreExactlyTheAcceptedKeys) {
  const auto schema = nlohmann::json::parse(readWholeFile(kDocs + "scene.schema.json"));
  EXPECT_EQ(schema.value("$schema", ""), "https://json-schema.org/draft/2020-12/schema");
  std::set<std::string> properties;
  collectProperties(schema, properties);
  const std::set<std::string> keys = loaderKeys();
  for (const std::string& key : keys) EXPECT_TRUE(properties.count(key)) << "scene.schema.json lacks \"" << key << "\"";
  for (const std::string& p : properties)
    EXPECT_TRUE(keys.count(p)) << "scene.schema.json has \"" << p << "\", which the loader refuses";
}

TEST(SceneDocs, SchemaObjectsAreClosedLikeTheLoader) {
  // The loader refuses unknown keys; a schema object that allowed them would
  // call a broken scene valid.
  const auto schema = nlohmann::json::parse(readWholeFile(kDocs + "scene.schema.json"));
  std::function<void(const nlohmann::json&, const std::string&)> check = [&](const nlohmann::json& node,
                                                                             const std::string& where) {
    if (node.is_object()) {
      if (node.contains("properties")) {
        EXPECT_EQ(node.value("additionalProperties", true), false) << where;
      }
      for (const auto& [key, value] : node.items())
        if (key != "if") check(value, where + "/" + key);  // a condition, not a document shape
    } else if (node.is_array()) {
      for (std::size_t i = 0; i < node.size(); ++i) check(node[i], where + "/" + std::to_string(i));
    }
  };
  check(schema, "#");
}

}  // namespace
}  // namespace squashpose::scene
