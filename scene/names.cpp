#include "scene/names.h"

#include <algorithm>

namespace squashpose::scene {

std::string maskedFeatureList() {
  std::vector<std::string_view> names;
  for (const FeatureKindName& row : kFeatureKindNames)
    if (row.takesMask) names.push_back(row.name);
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " and " : ", ";
    out += names[i];
  }
  return out;
}

std::vector<std::string> outputFormatNames() { return {kOutputFormatNames.begin(), kOutputFormatNames.end()}; }

bool isOutputFormat(std::string_view name) {
  return std::find(kOutputFormatNames.begin(), kOutputFormatNames.end(), name) != kOutputFormatNames.end();
}

}  // namespace squashpose::scene
