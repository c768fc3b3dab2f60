#pragma once
// The control cage: topology, rest positions and OpenSubdiv's subdivision tags.
// Vertex order is the identity of every degree of freedom downstream (pose
// instances store per-vertex deltas), so nothing in this library reorders it.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace squashpose::cage {

/// #V by 3, row-major, so a row is one vertex's xyz and the data is contiguous.
using Points3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Points3f = Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>;

enum class Scheme { CatmullClark, Loop, Bilinear };

/// Values as in the OBJ tag `t interpolateboundary 1/0/0 n`.
enum class BoundaryInterpolation {
  None = 0,           ///< boundary faces are not part of the limit surface
  EdgeAndCorner = 1,  ///< boundary edges and corners sharp (Blender's "Keep Corners")
  EdgeOnly = 2,       ///< boundary edges sharp, corners smooth
};

enum class CreaseMethod { Uniform, Chaikin };
enum class TriangleSubdivision { CatmullClark, Smooth };

struct EdgeCrease {
  int v0 = 0;              ///< 0-based vertex index
  int v1 = 0;              ///< 0-based vertex index; {v0,v1} must be an edge
  float sharpness = 0.0f;  ///< >= 0; 10 and above is infinitely sharp
};

struct VertexCorner {
  int vertex = 0;          ///< 0-based vertex index
  float sharpness = 0.0f;  ///< >= 0
};

struct Cage {
  Scheme scheme = Scheme::CatmullClark;  ///< default Catmull-Clark
  std::vector<int> faceVertexCounts;     ///< #F, each >= 3
  std::vector<int> faceVertexIndices;    ///< sum(faceVertexCounts), 0-based
  Points3d restPositions;                ///< #V by 3
  std::vector<EdgeCrease> creases;       ///< from `t crease`
  std::vector<VertexCorner> corners;     ///< from `t corner`
  std::vector<int> holes;                ///< 0-based face indices, from `t hole`
  /// From `t interpolateboundary`; absent means EdgeAndCorner, but absence is
  /// kept so that a file written back says what the file read said.
  std::optional<BoundaryInterpolation> boundary;
  std::optional<CreaseMethod> creaseMethod;                ///< from `t creasemethod`; absent = Uniform
  std::optional<TriangleSubdivision> triangleSubdivision;  ///< from `t smoothtriangles`; absent = CatmullClark

  int vertexCount() const { return static_cast<int>(restPositions.rows()); }
  int faceCount() const { return static_cast<int>(faceVertexCounts.size()); }
  BoundaryInterpolation boundaryOrDefault() const { return boundary.value_or(BoundaryInterpolation::EdgeAndCorner); }
};

}  // namespace squashpose::cage
