#pragma once
// OpenGL 3.3 core implementation of the Renderer interface: a studio-lit clay
// surface (key, fill, rim and a sky/ground ambient), transparent ghosts,
// anti-aliased wide lines and round points expanded in a geometry shader, and a
// fading ground grid with coloured X and Z axes over a gradient background.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "viewer/gl/gl_api.h"
#include "viewer/gl/shader.h"
#include "viewer/core/renderer.h"

namespace squashpose::viewer::gl {

class GlRenderer final : public Renderer {
 public:
  GlRenderer();
  ~GlRenderer() override;
  /// Compiles the shaders; call with a current context. Returns "" or an error.
  std::string init();

  void beginFrame(int width, int height) override;
  void setView(const Viewport& viewport, const OrbitCamera& camera) override;
  void setTopology(int slot, std::span<const std::uint32_t> triangles, std::uint64_t topologyId) override;
  bool upload(int slot, const cage::Points3f& positions, const cage::Points3f& normals,
              std::uint64_t contentId) override;
  void drawMesh(int slot, const MeshStyle& style) override;
  void drawGrid(const Eigen::Vector3d& centre, double spacing, int halfCount) override;
  void drawLines(std::span<const OverlayVertex> segments, float width, bool onTop) override;
  void drawPoints(std::span<const OverlayVertex> points, float size, bool onTop) override;

 private:
  struct Mesh {
    GLuint vao = 0, positions = 0, normals = 0, indices = 0;
    GLsizei indexCount = 0;
    GLsizeiptr vertexBytes = 0;
    std::uint64_t topologyId = ~0ull, contentId = ~0ull;
    bool hasVertices = false;
  };
  Mesh& mesh(int slot);
  void streamOverlay(std::span<const OverlayVertex> vertices);

  Program meshProgram_, meshWireProgram_, lineProgram_, pointProgram_, backgroundProgram_;
  std::map<int, Mesh> meshes_;
  GLuint overlayVao_ = 0, overlayVbo_ = 0, emptyVao_ = 0;
  GLsizeiptr overlayCapacity_ = 0;
  float viewProj_[16] = {}, view_[16] = {};
  Viewport viewport_;
  int frameHeight_ = 1;
  Eigen::Vector3f eye_ = Eigen::Vector3f::Zero();
  std::vector<OverlayVertex> grid_;
};

}  // namespace squashpose::viewer::gl
