#include "viewer/gl/gl_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace squashpose::viewer::gl {

using namespace sqgl;

namespace {

const char* kMeshVs = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uViewProj;
out vec3 gWorld;
out vec3 gNormal;
void main() {
  gWorld = aPosition;
  gNormal = aNormal;
  gl_Position = uViewProj * vec4(aPosition, 1.0);
})";

// Without the wireframe no geometry stage runs (it is costly on software GL):
// this vertex shader feeds the fragment shader directly.
const char* kMeshPlainVs = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uViewProj;
out vec3 vWorld;
out vec3 vNormal;
out vec3 vBary;
void main() {
  vWorld = aPosition;
  vNormal = aNormal;
  vBary = vec3(1.0);
  gl_Position = uViewProj * vec4(aPosition, 1.0);
})";

// Passes barycentric coordinates on, for the optional wireframe over the shading.
const char* kMeshGs = R"(#version 330 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec3 gWorld[];
in vec3 gNormal[];
out vec3 vWorld;
out vec3 vNormal;
out vec3 vBary;
void main() {
  for (int i = 0; i < 3; ++i) {
    vWorld = gWorld[i];
    vNormal = gNormal[i];
    vBary = vec3(i == 0, i == 1, i == 2);
    gl_Position = gl_in[i].gl_Position;
    EmitVertex();
  }
  EndPrimitive();
})";

const char* kMeshFs = R"(#version 330 core
in vec3 vWorld;
in vec3 vNormal;
in vec3 vBary;
uniform vec3 uEye;
uniform vec4 uColour;
uniform float uWire;
out vec4 fragColour;
void main() {
  vec3 v = normalize(uEye - vWorld);
  vec3 n = vNormal;
  // Degenerate normals (zero from the refiner) fall back to the facet normal.
  if (dot(n, n) < 1e-12) n = cross(dFdx(vWorld), dFdy(vWorld));
  n = normalize(n);
  if (dot(n, v) < 0.0) n = -n;  // two-sided: open cages show their inside lit too
  // Lights fixed to the camera (as a turntable studio): key from the upper
  // left, a dimmer fill from the right, a rim from behind.
  vec3 f = -v;
  vec3 right = normalize(cross(f, vec3(0.0, 1.0, 0.0)) + vec3(1e-6, 0.0, 0.0));
  vec3 up = normalize(cross(right, f));
  vec3 key = normalize(-0.55 * right + 0.75 * up + 0.45 * v);
  vec3 fill = normalize(0.8 * right + 0.1 * up + 0.5 * v);
  float diffuse = 0.78 * max(dot(n, key), 0.0) + 0.22 * max(dot(n, fill), 0.0);
  float hemi = 0.5 + 0.5 * n.y;
  vec3 ambient = mix(vec3(0.20, 0.18, 0.17), vec3(0.34, 0.36, 0.40), hemi);
  vec3 h = normalize(key + v);
  float spec = 0.16 * pow(max(dot(n, h), 0.0), 40.0);
  float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0);
  vec3 base = uColour.rgb;
  vec3 c = base * (ambient + diffuse) + vec3(spec) + 0.16 * rim * vec3(0.8, 0.85, 1.0);
  float alpha = uColour.a;
  if (alpha < 1.0) {
    // Ghosts: an x-ray look, denser at the silhouette, so overlapping ghosts read as shapes.
    alpha = clamp(alpha * (0.45 + 1.6 * rim), 0.0, 0.9);
    c = mix(base, c, 0.5);
  }
  if (uWire > 0.0) {
    vec3 d = fwidth(vBary);
    vec3 a = smoothstep(vec3(0.0), d * 1.2, vBary);
    float edge = 1.0 - min(min(a.x, a.y), a.z);
    c = mix(c, vec3(0.12, 0.10, 0.10), 0.55 * edge);
  }
  fragColour = vec4(pow(c, vec3(1.0 / 1.15)), alpha);
})";

const char* kOverlayVs = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColour;
uniform mat4 uViewProj;
uniform float uPointSize;
out vec4 gColour;
void main() {
  gColour = aColour;
  gl_Position = uViewProj * vec4(aPosition, 1.0);
  gl_PointSize = uPointSize;
})";

// Wide lines as screen-space quads (core profile has no wide lines), with a
// one-pixel soft edge for anti-aliasing.
const char* kLineGs = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
in vec4 gColour[];
uniform vec2 uViewportSize;
uniform float uWidth;
out vec4 vColour;
out float vAcross;
void main() {
  vec4 p0 = gl_in[0].gl_Position, p1 = gl_in[1].gl_Position;
  // Clip against the near plane so segments through the camera stay sane.
  float e = 1e-4;
  if (p0.w < e && p1.w < e) return;
  if (p0.w < e) p0 = mix(p0, p1, (e - p0.w) / (p1.w - p0.w));
  if (p1.w < e) p1 = mix(p1, p0, (e - p1.w) / (p0.w - p1.w));
  vec2 s0 = p0.xy / p0.w * uViewportSize, s1 = p1.xy / p1.w * uViewportSize;
  vec2 d = s1 - s0;
  if (dot(d, d) < 1e-8) d = vec2(1.0, 0.0);
  vec2 n = normalize(vec2(-d.y, d.x));
  float halfWidth = 0.5 * uWidth + 1.0;
  vec2 o0 = n * halfWidth / uViewportSize * p0.w, o1 = n * halfWidth / uViewportSize * p1.w;
  vColour = gColour[0]; vAcross = -halfWidth; gl_Position = vec4(p0.xy - o0, p0.zw); EmitVertex();
  vColour = gColour[0]; vAcross = halfWidth; gl_Position = vec4(p0.xy + o0, p0.zw); EmitVertex();
  vColour = gColour[1]; vAcross = -halfWidth; gl_Position = vec4(p1.xy - o1, p1.zw); EmitVertex();
  vColour = gColour[1]; vAcross = halfWidth; gl_Position = vec4(p1.xy + o1, p1.zw); EmitVertex();
  EndPrimitive();
})";

const char* kLineFs = R"(#version 330 core
in vec4 vColour;
in float vAcross;
uniform float uWidth;
out vec4 fragColour;
void main() {
  float a = clamp(0.5 * uWidth + 0.5 - abs(vAcross), 0.0, 1.0);
  fragColour = vec4(vColour.rgb, vColour.a * a);
})";

// Pass-through for points (the geometry stage of the line program is not used).
const char* kPointVs = kOverlayVs;
const char* kPointFs = R"(#version 330 core
in vec4 gColour;
uniform float uPointSize;
out vec4 fragColour;
void main() {
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  float r = length(p) * 0.5 * uPointSize;  // pixels from the centre
  float outer = 0.5 * uPointSize;
  float a = clamp(outer - r, 0.0, 1.0);
  // A dark ring around a light core, so points read on any background.
  float ring = smoothstep(outer - 2.0, outer - 1.0, r);
  vec3 c = mix(gColour.rgb, gColour.rgb * 0.25, ring);
  if (a <= 0.0) discard;
  fragColour = vec4(c, gColour.a * a);
})";

const char* kBackgroundVs = R"(#version 330 core
out float vY;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  vY = p.y * 0.5 + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
})";

const char* kBackgroundFs = R"(#version 330 core
in float vY;
out vec4 fragColour;
void main() {
  vec3 bottom = vec3(0.105, 0.108, 0.118), top = vec3(0.235, 0.245, 0.265);
  fragColour = vec4(mix(bottom, top, smoothstep(0.0, 1.0, vY)), 1.0);
})";

void toFloat(const Eigen::Matrix4d& m, float* out) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[c * 4 + r] = static_cast<float>(m(r, c));
}

}  // namespace

GlRenderer::GlRenderer() = default;

GlRenderer::~GlRenderer() {
  if (!glDeleteBuffers) return;
  for (auto& [slot, m] : meshes_) {
    GLuint b[3] = {m.positions, m.normals, m.indices};
    glDeleteBuffers(3, b);
    glDeleteVertexArrays(1, &m.vao);
  }
  if (overlayVbo_) glDeleteBuffers(1, &overlayVbo_);
  if (overlayVao_) glDeleteVertexArrays(1, &overlayVao_);
  if (emptyVao_) glDeleteVertexArrays(1, &emptyVao_);
}

std::string GlRenderer::init() {
  std::string err = meshProgram_.build(kMeshPlainVs, nullptr, kMeshFs);
  if (err.empty()) err = meshWireProgram_.build(kMeshVs, kMeshGs, kMeshFs);
  if (err.empty()) err = lineProgram_.build(kOverlayVs, kLineGs, kLineFs);
  if (err.empty()) err = pointProgram_.build(kPointVs, nullptr, kPointFs);
  if (err.empty()) err = backgroundProgram_.build(kBackgroundVs, nullptr, kBackgroundFs);
  if (!err.empty()) return err;
  glGenVertexArrays(1, &overlayVao_);
  glGenBuffers(1, &overlayVbo_);
  glBindVertexArray(overlayVao_);
  glBindBuffer(GL_ARRAY_BUFFER, overlayVbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                        reinterpret_cast<void*>(offsetof(OverlayVertex, colour)));
  glBindVertexArray(0);
  glGenVertexArrays(1, &emptyVao_);
  return {};
}

void GlRenderer::beginFrame(int width, int height) {
  frameHeight_ = height;
  glDisable(GL_SCISSOR_TEST);
  glViewport(0, 0, width, height);
  glClearColor(0.16f, 0.165f, 0.18f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  backgroundProgram_.use();
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

void GlRenderer::setView(const Viewport& viewport, const OrbitCamera& camera) {
  viewport_ = viewport;
  // Window pixels (top-left origin) to GL's bottom-left origin.
  const GLint x = static_cast<GLint>(viewport.x);
  const GLint y = static_cast<GLint>(frameHeight_ - viewport.y - viewport.height);
  const GLsizei w = static_cast<GLsizei>(viewport.width), h = static_cast<GLsizei>(viewport.height);
  glViewport(x, y, w, h);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, w, h);
  glClear(GL_DEPTH_BUFFER_BIT);
  toFloat(camera.projection(viewport.aspect()) * camera.view(), viewProj_);
  toFloat(camera.view(), view_);
  eye_ = camera.eye().cast<float>();
}

GlRenderer::Mesh& GlRenderer::mesh(int slot) {
  Mesh& m = meshes_[slot];
  if (!m.vao) {
    glGenVertexArrays(1, &m.vao);
    GLuint b[3];
    glGenBuffers(3, b);
    m.positions = b[0];
    m.normals = b[1];
    m.indices = b[2];
    glBindVertexArray(m.vao);
    glBindBuffer(GL_ARRAY_BUFFER, m.positions);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, m.normals);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.indices);
    glBindVertexArray(0);
  }
  return m;
}

void GlRenderer::setTopology(int slot, std::span<const std::uint32_t> triangles, std::uint64_t topologyId) {
  Mesh& m = mesh(slot);
  if (m.topologyId == topologyId) return;
  glBindVertexArray(m.vao);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles.size_bytes()), triangles.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  m.indexCount = static_cast<GLsizei>(triangles.size());
  m.topologyId = topologyId;
  m.contentId = ~0ull;  // the vertex count may have changed too
}

bool GlRenderer::upload(int slot, const cage::Points3f& positions, const cage::Points3f& normals,
                        std::uint64_t contentId) {
  Mesh& m = mesh(slot);
  if (m.contentId == contentId && m.hasVertices) return false;
  const GLsizeiptr bytes = static_cast<GLsizeiptr>(positions.size() * sizeof(float));
  // Same size: update in place; the driver can then reuse the storage.
  for (const auto& [buffer, data] : {std::pair{m.positions, positions.data()}, std::pair{m.normals, normals.data()}}) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    if (bytes == m.vertexBytes)
      glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, data);
    else
      glBufferData(GL_ARRAY_BUFFER, bytes, data, GL_DYNAMIC_DRAW);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  m.vertexBytes = bytes;
  m.contentId = contentId;
  m.hasVertices = true;
  return true;
}

void GlRenderer::drawMesh(int slot, const MeshStyle& style) {
  auto it = meshes_.find(slot);
  if (it == meshes_.end() || !it->second.hasVertices || it->second.indexCount == 0) return;
  const bool transparent = style.colour.a < 1.0f;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(transparent ? GL_FALSE : GL_TRUE);
  if (transparent) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  } else {
    glDisable(GL_BLEND);
  }
  const Program& program = style.wireframeOver ? meshWireProgram_ : meshProgram_;
  program.use();
  glUniformMatrix4fv(program.uniform("uViewProj"), 1, GL_FALSE, viewProj_);
  glUniform3f(program.uniform("uEye"), eye_.x(), eye_.y(), eye_.z());
  glUniform4f(program.uniform("uColour"), style.colour.r, style.colour.g, style.colour.b, style.colour.a);
  glUniform1f(program.uniform("uWire"), style.wireframeOver ? 1.0f : 0.0f);
  glBindVertexArray(it->second.vao);
  glDrawElements(GL_TRIANGLES, it->second.indexCount, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void GlRenderer::drawGrid(const Eigen::Vector3d& centre, double spacing, int halfCount) {
  grid_.clear();
  // Snap to the major lines so the grid does not swim while panning.
  const double major = spacing * 10;
  const double cx = std::round(centre.x() / major) * major, cz = std::round(centre.z() / major) * major;
  const double extent = spacing * halfCount;
  for (int i = -halfCount; i <= halfCount; ++i) {
    const double off = i * spacing;
    const bool majorX = std::abs(std::remainder(cx + off, major)) < 1e-6 * spacing;
    const bool majorZ = std::abs(std::remainder(cz + off, major)) < 1e-6 * spacing;
    const float fade = static_cast<float>(1.0 - std::abs(static_cast<double>(i)) / (halfCount + 1));
    auto add = [&](double x0, double z0, double x1, double z1, Rgba c) {
      grid_.push_back({static_cast<float>(x0), 0.0f, static_cast<float>(z0), c});
      grid_.push_back({static_cast<float>(x1), 0.0f, static_cast<float>(z1), c});
    };
    const Rgba minor{0.40f, 0.40f, 0.42f, 0.30f * fade}, majorC{0.50f, 0.50f, 0.53f, 0.55f * fade};
    // Lines of constant x (along z) and of constant z (along x); the axes coloured as Blender's.
    const double x = cx + off, z = cz + off;
    Rgba cxLine = majorX ? majorC : minor;
    if (std::abs(x) < 1e-9 * spacing + 1e-12) cxLine = {0.25f, 0.45f, 0.90f, 0.85f * fade};  // the Z axis
    Rgba czLine = majorZ ? majorC : minor;
    if (std::abs(z) < 1e-9 * spacing + 1e-12) czLine = {0.90f, 0.28f, 0.28f, 0.85f * fade};  // the X axis
    // Long lines are split so the per-vertex fade follows the distance from the centre.
    const int pieces = 12;
    for (int p = 0; p < pieces; ++p) {
      const double a = -extent + 2 * extent * p / pieces, b = -extent + 2 * extent * (p + 1) / pieces;
      const float fa = static_cast<float>(1.0 - std::abs(a + b) / (2 * extent));
      Rgba c1 = cxLine, c2 = czLine;
      c1.a *= fa;
      c2.a *= fa;
      add(x, cz + a, x, cz + b, c1);
      add(cx + a, z, cx + b, z, c2);
    }
  }
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  lineProgram_.use();
  glUniformMatrix4fv(lineProgram_.uniform("uViewProj"), 1, GL_FALSE, viewProj_);
  glUniform2f(lineProgram_.uniform("uViewportSize"), static_cast<float>(viewport_.width),
              static_cast<float>(viewport_.height));
  glUniform1f(lineProgram_.uniform("uWidth"), 1.0f);
  streamOverlay(grid_);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(grid_.size()));
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void GlRenderer::streamOverlay(std::span<const OverlayVertex> vertices) {
  glBindVertexArray(overlayVao_);
  glBindBuffer(GL_ARRAY_BUFFER, overlayVbo_);
  const GLsizeiptr bytes = static_cast<GLsizeiptr>(vertices.size_bytes());
  if (bytes > overlayCapacity_) {
    overlayCapacity_ = std::max<GLsizeiptr>(bytes, 2 * overlayCapacity_);
    glBufferData(GL_ARRAY_BUFFER, overlayCapacity_, nullptr, GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, bytes, vertices.data());
}

void GlRenderer::drawLines(std::span<const OverlayVertex> segments, float width, bool onTop) {
  if (segments.size() < 2) return;
  if (onTop) {
    glDisable(GL_DEPTH_TEST);
  } else {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    // Lines on the surface win the depth test against it.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -4.0f);
  }
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  lineProgram_.use();
  glUniformMatrix4fv(lineProgram_.uniform("uViewProj"), 1, GL_FALSE, viewProj_);
  glUniform2f(lineProgram_.uniform("uViewportSize"), static_cast<float>(viewport_.width),
              static_cast<float>(viewport_.height));
  glUniform1f(lineProgram_.uniform("uWidth"), width);
  streamOverlay(segments);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(segments.size() / 2 * 2));
  glBindVertexArray(0);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void GlRenderer::drawPoints(std::span<const OverlayVertex> points, float size, bool onTop) {
  if (points.empty()) return;
  if (onTop) {
    glDisable(GL_DEPTH_TEST);
  } else {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
  }
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_PROGRAM_POINT_SIZE);
  pointProgram_.use();
  glUniformMatrix4fv(pointProgram_.uniform("uViewProj"), 1, GL_FALSE, viewProj_);
  glUniform1f(pointProgram_.uniform("uPointSize"), size);
  streamOverlay(points);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(points.size()));
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

}  // namespace squashpose::viewer::gl
