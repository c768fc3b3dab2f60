#include "bake/export_csv.h"

#include "bake/text_fields.h"
#include "base/number_text.h"

namespace squashpose::bake {

std::string poseCsvText(const deformer::ShotSamples& samples, int layerIndex) {
  const deformer::LayerSamples& layer = samples.layers.at(layerIndex);
  std::string out = "frame,time";
  auto column = [&out](std::string_view prefix, const std::string& name) {
    std::string field(prefix);
    field += name;
    out += ',';
    out += csvField(field);
  };
  for (const std::string& d : layer.dimensionNames) column("raw:", d);
  for (const std::string& d : layer.dimensionNames) column("normalised:", d);
  for (const std::string& i : layer.instanceNames) column("alpha:", i);
  out += '\n';
  for (int k = 0; k < samples.frameCount(); ++k) {
    const int frame = samples.frames.first + k;
    appendNumber(out, static_cast<long long>(frame));
    out += ',';
    appendNumber(out, samples.time(frame));
    for (Eigen::Index d = 0; d < layer.raw.cols(); ++d) {
      out += ',';
      appendNumber(out, layer.raw(k, d));
    }
    for (Eigen::Index d = 0; d < layer.normalised.cols(); ++d) {
      out += ',';
      appendNumber(out, layer.normalised(k, d));
    }
    for (Eigen::Index i = 0; i < layer.alphas.cols(); ++i) {
      out += ',';
      appendNumber(out, layer.alphas(k, i));
    }
    out += '\n';
  }
  return out;
}

std::string poseCsvFileName(const deformer::ShotSamples& samples, const std::string& name, int layerIndex) {
  const std::string& layerName = samples.layers.at(layerIndex).name;
  bool unique = !layerName.empty();
  for (int l = 0; l < static_cast<int>(samples.layers.size()) && unique; ++l)
    if (l != layerIndex && fileSafe(samples.layers[l].name) == fileSafe(layerName)) unique = false;
  const std::string tag = unique ? fileSafe(layerName) : "layer" + std::to_string(layerIndex);
  return name + "." + tag + ".csv";
}

}  // namespace squashpose::bake
