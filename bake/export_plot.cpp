#include "bake/export_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "base/error.h"
#include "base/png_file.h"
#include "bake/export_plot_canvas.h"
#include "scene/names.h"

namespace squashpose::bake {

namespace {

constexpr Rgb kBackground = {255, 255, 255};
constexpr Rgb kInk = {40, 40, 40};
constexpr Rgb kGrid = {228, 228, 228};
constexpr Rgb kFaint = {120, 120, 120};
constexpr Rgb kPalette[] = {{31, 119, 180}, {255, 127, 14},  {44, 160, 44},   {214, 39, 40},  {148, 103, 189},
                            {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
constexpr int kPaletteSize = sizeof kPalette / sizeof kPalette[0];
constexpr int kText = 2;  // font scale
constexpr int kLeft = 84, kRight = 300, kChartGap = 44, kTitle = 34;

Rgb colour(int i) { return kPalette[i % kPaletteSize]; }

Rgb lighten(Rgb c) {
  return {static_cast<std::uint8_t>((c[0] + 255) / 2), static_cast<std::uint8_t>((c[1] + 255) / 2),
          static_cast<std::uint8_t>((c[2] + 255) / 2)};
}

// 1, 2 or 5 times a power of ten, so that about `target` steps span `range`.
double niceStep(double range, int target) {
  if (!(range > 0)) return 1.0;
  const double raw = range / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / power;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * power;
}

std::string label(double value, double step) {
  char text[32];
  const int decimals = step >= 1 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  if (std::abs(value) < step * 1e-6) value = 0;
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string fit(const std::string& s, int pixels) {
  const int chars = std::max(1, (pixels + kText) / (6 * kText));
  return static_cast<int>(s.size()) <= chars ? s : s.substr(0, std::max(1, chars - 1)) + ".";
}

// One chart's rectangle and value range; maps frames and values to pixels.
struct Chart {
  int x0, y0, x1, y1;
  int firstFrame, lastFrame;
  double lo, hi;
  int px(double frame) const {
    const int span = std::max(1, lastFrame - firstFrame);
    return x0 + static_cast<int>(std::lround((frame - firstFrame) * (x1 - x0) / span));
  }
  int py(double v) const { return y1 - static_cast<int>(std::lround((v - lo) * (y1 - y0) / (hi - lo))); }
};

void valueRange(const Eigen::MatrixXd& m, double& lo, double& hi, bool includeUnit) {
  lo = includeUnit ? 0.0 : std::numeric_limits<double>::infinity();
  hi = includeUnit ? 1.0 : -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < m.size(); ++i)
    if (std::isfinite(m.data()[i])) {
      lo = std::min(lo, m.data()[i]);
      hi = std::max(hi, m.data()[i]);
    }
  if (!(lo <= hi)) lo = 0, hi = 1;
  if (hi - lo < 1e-9) lo -= 1, hi += 1;
  const double pad = 0.06 * (hi - lo);
  lo -= pad;
  hi += pad;
}

void drawAxes(Canvas& c, const Chart& chart, const std::string& yTitle) {
  const double yStep = niceStep(chart.hi - chart.lo, 4);
  for (double v = std::ceil(chart.lo / yStep) * yStep; v <= chart.hi + 1e-12; v += yStep) {
    const int y = chart.py(v);
    c.line(chart.x0, y, chart.x1, y, kGrid);
    const std::string text = label(v, yStep);
    c.text(chart.x0 - 8 - Canvas::textWidth(text, kText), y - Canvas::textHeight(kText) / 2, text, kInk, kText);
  }
  const double xStep = std::max(1.0, niceStep(chart.lastFrame - chart.firstFrame, 10));
  for (double f = std::ceil(chart.firstFrame / xStep) * xStep; f <= chart.lastFrame; f += xStep) {
    const int x = chart.px(f);
    c.line(x, chart.y0, x, chart.y1, kGrid);
    c.line(x, chart.y1, x, chart.y1 + 4, kInk);
    const std::string text = label(f, xStep);
    c.text(x - Canvas::textWidth(text, kText) / 2, chart.y1 + 8, text, kInk, kText);
  }
  if (chart.lo < 0 && chart.hi > 0) c.line(chart.x0, chart.py(0), chart.x1, chart.py(0), kFaint);
  c.rect(chart.x0, chart.y0, chart.x1, chart.y1, kInk);
  c.text(chart.x1 + 24, chart.y0 - Canvas::textHeight(kText) - 6, yTitle, kFaint, kText);
}

void drawCurve(Canvas& c, const Chart& chart, int first, const Eigen::MatrixXd& m, Eigen::Index column, Rgb colour) {
  for (Eigen::Index k = 1; k < m.rows(); ++k)
    c.line(chart.px(first + k - 1), chart.py(m(k - 1, column)), chart.px(first + k), chart.py(m(k, column)), colour, 2);
  if (m.rows() == 1) c.disc(chart.px(first), chart.py(m(0, column)), 2, colour);
}

// "1 squash @12": an instance's legend entry, number, name and frame.
std::vector<std::string> instanceEntries(const deformer::LayerSamples& layer) {
  std::vector<std::string> entries;
  for (std::size_t i = 0; i < layer.instanceNames.size(); ++i)
    entries.push_back(std::to_string(i + 1) + " " + layer.instanceNames[i] + " @" +
                      std::to_string(layer.instanceFrames[i]));
  return entries;
}

// Width right of the charts: the legend's swatch and its longest entry, so
// that names are not cut, but never less than kRight and never so wide that
// the charts get narrower than 200 pixels.
int legendColumn(const deformer::LayerSamples& layer, int imageWidth) {
  std::size_t longest = 0;
  for (const std::string& e : instanceEntries(layer)) longest = std::max(longest, e.size());
  for (const std::string& e : layer.dimensionNames) longest = std::max(longest, e.size());
  const int wanted = 24 + 22 + Canvas::textWidth(std::string(longest, 'M'), kText) + 12;
  return std::clamp(wanted, kRight, std::max(kRight, imageWidth - kLeft - 200));
}

void drawLegend(Canvas& c, int x, int y, int maxY, const std::vector<std::string>& entries,
                const std::vector<Rgb>& colours) {
  const int step = Canvas::textHeight(kText) + 8;
  for (std::size_t i = 0; i < entries.size(); ++i, y += step) {
    if (y + step > maxY && i + 1 < entries.size()) {
      std::string more = "+";
      more += std::to_string(entries.size() - i);
      more += " more";
      c.text(x, y, more, kFaint, kText);
      return;
    }
    c.fillRect(x, y + 3, x + 14, y + 9, colours[i]);
    c.text(x + 22, y, fit(entries[i], c.width() - x - 22 - 12), kInk, kText);
  }
}

void drawPanel(Canvas& c, const deformer::ShotSamples& samples, const deformer::LayerSamples& layer, int top,
               int height) {
  const int first = samples.frames.first, last = samples.frames.last;
  std::string title = "LAYER ";
  title += layer.name;
  title += "  (" + std::to_string(layer.instanceNames.size()) + " INSTANCES, " +
           std::to_string(layer.dimensionNames.size()) + " POSE DIMENSIONS)";
  c.text(12, top + 8, title, kInk, kText);
  const int chartsTop = top + kTitle + 28;
  // Title and instance numbers above, the weight chart's ticks and FRAME below.
  const int chartHeight = (height - (chartsTop - top) - kChartGap - 14 - 52) / 2;
  const int x0 = kLeft, x1 = c.width() - legendColumn(layer, c.width());
  Chart pose{x0, chartsTop, x1, chartsTop + chartHeight, first, last, 0, 1};
  Chart weight{x0, pose.y1 + kChartGap + 14, x1, pose.y1 + kChartGap + 14 + chartHeight, first, last, 0, 1};
  valueRange(layer.normalised, pose.lo, pose.hi, false);
  valueRange(layer.alphas, weight.lo, weight.hi, true);

  drawAxes(c, pose, "POSE (NORMALISED)");
  // The mode the weights are under; short enough for the legend column.
  drawAxes(c, weight, "ALPHA (" + scene::weightModeName(layer.weights) + ")");

  // Instance rules first, so the curves draw over them; their numbers go
  // above the pose chart, on a second row where neighbours would overlap.
  const int n = static_cast<int>(layer.instanceNames.size());
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return layer.instanceFrames[a] < layer.instanceFrames[b]; });
  int rowEnd[2] = {-1 << 20, -1 << 20};
  for (int i : order) {
    const int frame = layer.instanceFrames[i];
    if (frame < first || frame > last) continue;
    const int x = pose.px(frame);
    for (int dx = 0; dx < 2; ++dx) {  // two pixels wide, to read as a rule and not a grid line
      c.dashedVertical(x + dx, pose.y0 + 1, pose.y1 - 1, lighten(colour(i)), 5);
      c.dashedVertical(x + dx, weight.y0 + 1, weight.y1 - 1, lighten(colour(i)), 5);
    }
    const std::string number = std::to_string(i + 1);
    const int w = Canvas::textWidth(number, kText);
    const int row = x - w / 2 > rowEnd[0] + 4 ? 0 : 1;
    rowEnd[row] = x - w / 2 + w;
    const int y = pose.y0 - Canvas::textHeight(kText) - 4 - row * (Canvas::textHeight(kText) + 4);
    c.text(x - w / 2, y, number, colour(i), kText);
  }
  for (Eigen::Index d = 0; d < layer.normalised.cols(); ++d)
    drawCurve(c, pose, first, layer.normalised, d, colour(static_cast<int>(d)));
  for (Eigen::Index i = 0; i < layer.alphas.cols(); ++i)
    drawCurve(c, weight, first, layer.alphas, i, colour(static_cast<int>(i)));
  for (int i = 0; i < n; ++i) {
    const int frame = layer.instanceFrames[i];
    if (frame < first || frame > last) continue;
    const int k = frame - first;
    for (Eigen::Index d = 0; d < layer.normalised.cols(); ++d)
      c.disc(pose.px(frame), pose.py(layer.normalised(k, d)), 4, kInk);
    c.disc(weight.px(frame), weight.py(layer.alphas(k, i)), 5, colour(i));
  }
  if (n == 0) c.text(weight.x0 + 12, weight.y0 + 12, "NO ENABLED INSTANCES", kFaint, kText);

  std::vector<std::string> dims;
  std::vector<Rgb> dimColours;
  for (std::size_t d = 0; d < layer.dimensionNames.size(); ++d) {
    dims.push_back(layer.dimensionNames[d]);
    dimColours.push_back(colour(static_cast<int>(d)));
  }
  drawLegend(c, x1 + 24, pose.y0, pose.y1, dims, dimColours);
  std::vector<Rgb> instanceColours;
  for (int i = 0; i < n; ++i) instanceColours.push_back(colour(i));
  drawLegend(c, x1 + 24, weight.y0, weight.y1 + 30, instanceEntries(layer), instanceColours);
  c.text(x0 + (x1 - x0) / 2 - Canvas::textWidth("FRAME", kText) / 2, weight.y1 + 30, "FRAME", kFaint, kText);
}

}  // namespace

std::string posePlotPng(const deformer::ShotSamples& samples, const PlotOptions& options) {
  const int panels = std::max<int>(1, static_cast<int>(samples.layers.size()));
  const int header = options.title.empty() ? 0 : kTitle;
  const int width = std::max(options.width, kLeft + kRight + 200);
  const int height = header + panels * options.panelHeight;
  Canvas canvas(width, height, kBackground);
  if (!options.title.empty()) canvas.text(12, 10, options.title, kInk, kText);
  for (int l = 0; l < static_cast<int>(samples.layers.size()); ++l) {
    const int top = header + l * options.panelHeight;
    if (l > 0) canvas.line(0, top, width - 1, top, kFaint);
    drawPanel(canvas, samples, samples.layers[l], top, options.panelHeight);
  }
  if (samples.layers.empty()) canvas.text(12, header + 12, "NO LAYERS", kFaint, kText);

  return encodePngRgb(width, height, canvas.pixels());
}

}  // namespace squashpose::bake
