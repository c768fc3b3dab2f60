#pragma once
// OpenSubdiv's own regression shapes (tests/data/opensubdiv-shapes/, release
// 3.6.0, see its README.md), with the scheme each is meant for, for tests that
// load them or cross-check refinement against OpenSubdiv.
//
// Note for cross-checks: OpenSubdiv's regression harness refines a shape that
// has no `t interpolateboundary` tag with edge-only boundaries, while a cage
// without the tag means EdgeAndCorner here (Cage::boundaryOrDefault()).
#include <ostream>
#include <string>
#include <vector>

#include "cage/cage.h"

namespace squashpose::test {

struct RegressionShape {
  std::string path;     ///< absolute path of the OBJ file
  std::string name;     ///< file name without .obj, e.g. "catmark_cube"
  cage::Scheme scheme;  ///< from the name's prefix: catmark_, loop_, bilinear_
  bool loadable;        ///< false: loadCage refuses it, see `refusal`
  std::string refusal;  ///< when not loadable, a part of loadCage's message
};

/// For GoogleTest's messages about parameterised tests.
inline void PrintTo(const RegressionShape& shape, std::ostream* out) { *out << shape.name; }

inline std::string regressionShapesDir() {
  return std::string(SQUASHPOSE_SOURCE_DIR) + "/tests/data/opensubdiv-shapes";
}

/// All 122 shapes, sorted by name.
inline std::vector<RegressionShape> regressionShapes() {
  using cage::Scheme;
  struct Entry {
    const char* name;
    Scheme scheme;
    bool loadable;
  };
  // The square_hedit shapes use hierarchical edits, which OpenSubdiv 3 cannot
  // do. catmark_nonman_edges has a face visiting one vertex twice apart
  // (`f 95 96 95 97`); OpenSubdiv refines it, but such a figure-eight face is
  // refused here as a modelling error (collapsed edges, `f 4 3 5 5`, are not).
  static const Entry entries[] = {
      {"bilinear_cube", Scheme::Bilinear, true},
      {"bilinear_nonplanar", Scheme::Bilinear, true},
      {"bilinear_nonquads0", Scheme::Bilinear, true},
      {"bilinear_nonquads1", Scheme::Bilinear, true},
      {"catmark_bishop", Scheme::CatmullClark, true},
      {"catmark_car", Scheme::CatmullClark, true},
      {"catmark_chaikin0", Scheme::CatmullClark, true},
      {"catmark_chaikin1", Scheme::CatmullClark, true},
      {"catmark_chaikin2", Scheme::CatmullClark, true},
      {"catmark_cube", Scheme::CatmullClark, true},
      {"catmark_cube_corner0", Scheme::CatmullClark, true},
      {"catmark_cube_corner1", Scheme::CatmullClark, true},
      {"catmark_cube_corner2", Scheme::CatmullClark, true},
      {"catmark_cube_corner3", Scheme::CatmullClark, true},
      {"catmark_cube_corner4", Scheme::CatmullClark, true},
      {"catmark_cube_creases0", Scheme::CatmullClark, true},
      {"catmark_cube_creases1", Scheme::CatmullClark, true},
      {"catmark_cube_creases2", Scheme::CatmullClark, true},
      {"catmark_cubes_infsharp", Scheme::CatmullClark, true},
      {"catmark_cubes_semisharp", Scheme::CatmullClark, true},
      {"catmark_dart_edgecorner", Scheme::CatmullClark, true},
      {"catmark_dart_edgeonly", Scheme::CatmullClark, true},
      {"catmark_edgecorner", Scheme::CatmullClark, true},
      {"catmark_edgenone", Scheme::CatmullClark, true},
      {"catmark_edgeonly", Scheme::CatmullClark, true},
      {"catmark_fan", Scheme::CatmullClark, true},
      {"catmark_flap", Scheme::CatmullClark, true},
      {"catmark_flap2", Scheme::CatmullClark, true},
      {"catmark_fvar_bound0", Scheme::CatmullClark, true},
      {"catmark_fvar_bound1", Scheme::CatmullClark, true},
      {"catmark_fvar_bound2", Scheme::CatmullClark, true},
      {"catmark_fvar_bound3", Scheme::CatmullClark, true},
      {"catmark_fvar_bound4", Scheme::CatmullClark, true},
      {"catmark_fvar_project0", Scheme::CatmullClark, true},
      {"catmark_gregory_test0", Scheme::CatmullClark, true},
      {"catmark_gregory_test1", Scheme::CatmullClark, true},
      {"catmark_gregory_test2", Scheme::CatmullClark, true},
      {"catmark_gregory_test3", Scheme::CatmullClark, true},
      {"catmark_gregory_test4", Scheme::CatmullClark, true},
      {"catmark_gregory_test5", Scheme::CatmullClark, true},
      {"catmark_gregory_test6", Scheme::CatmullClark, true},
      {"catmark_gregory_test7", Scheme::CatmullClark, true},
      {"catmark_gregory_test8", Scheme::CatmullClark, true},
      {"catmark_helmet", Scheme::CatmullClark, true},
      {"catmark_hole_test1", Scheme::CatmullClark, true},
      {"catmark_hole_test2", Scheme::CatmullClark, true},
      {"catmark_hole_test3", Scheme::CatmullClark, true},
      {"catmark_hole_test4", Scheme::CatmullClark, true},
      {"catmark_inf_crease0", Scheme::CatmullClark, true},
      {"catmark_inf_crease1", Scheme::CatmullClark, true},
      {"catmark_lefthanded", Scheme::CatmullClark, true},
      {"catmark_nonman_bareverts", Scheme::CatmullClark, true},
      {"catmark_nonman_edge100", Scheme::CatmullClark, true},
      {"catmark_nonman_edges", Scheme::CatmullClark, false},
      {"catmark_nonman_quadpole360", Scheme::CatmullClark, true},
      {"catmark_nonman_quadpole64", Scheme::CatmullClark, true},
      {"catmark_nonman_quadpole8", Scheme::CatmullClark, true},
      {"catmark_nonman_verts", Scheme::CatmullClark, true},
      {"catmark_nonquads", Scheme::CatmullClark, true},
      {"catmark_pawn", Scheme::CatmullClark, true},
      {"catmark_pole360", Scheme::CatmullClark, true},
      {"catmark_pole64", Scheme::CatmullClark, true},
      {"catmark_pole8", Scheme::CatmullClark, true},
      {"catmark_pyramid", Scheme::CatmullClark, true},
      {"catmark_pyramid_creases0", Scheme::CatmullClark, true},
      {"catmark_pyramid_creases1", Scheme::CatmullClark, true},
      {"catmark_pyramid_creases2", Scheme::CatmullClark, true},
      {"catmark_quadstrips", Scheme::CatmullClark, true},
      {"catmark_righthanded", Scheme::CatmullClark, true},
      {"catmark_rook", Scheme::CatmullClark, true},
      {"catmark_single_crease", Scheme::CatmullClark, true},
      {"catmark_smoothtris0", Scheme::CatmullClark, true},
      {"catmark_smoothtris1", Scheme::CatmullClark, true},
      {"catmark_square_hedit0", Scheme::CatmullClark, false},
      {"catmark_square_hedit1", Scheme::CatmullClark, false},
      {"catmark_square_hedit2", Scheme::CatmullClark, false},
      {"catmark_square_hedit3", Scheme::CatmullClark, false},
      {"catmark_square_hedit4", Scheme::CatmullClark, false},
      {"catmark_tent", Scheme::CatmullClark, true},
      {"catmark_tent_creases0", Scheme::CatmullClark, true},
      {"catmark_tent_creases1", Scheme::CatmullClark, true},
      {"catmark_toroidal_tet", Scheme::CatmullClark, true},
      {"catmark_torus", Scheme::CatmullClark, true},
      {"catmark_torus_creases0", Scheme::CatmullClark, true},
      {"catmark_torus_creases1", Scheme::CatmullClark, true},
      {"catmark_val2_back2back", Scheme::CatmullClark, true},
      {"catmark_val2_foldover", Scheme::CatmullClark, true},
      {"catmark_val2_interior", Scheme::CatmullClark, true},
      {"catmark_val2_nonman", Scheme::CatmullClark, true},
      {"catmark_xord_boundary", Scheme::CatmullClark, true},
      {"catmark_xord_interior", Scheme::CatmullClark, true},
      {"loop_chaikin0", Scheme::Loop, true},
      {"loop_chaikin1", Scheme::Loop, true},
      {"loop_cube", Scheme::Loop, true},
      {"loop_cube_asymmetric", Scheme::Loop, true},
      {"loop_cube_creases0", Scheme::Loop, true},
      {"loop_cube_creases1", Scheme::Loop, true},
      {"loop_cubes_infsharp", Scheme::Loop, true},
      {"loop_cubes_semisharp", Scheme::Loop, true},
      {"loop_fvar_bound0", Scheme::Loop, true},
      {"loop_fvar_bound1", Scheme::Loop, true},
      {"loop_fvar_bound2", Scheme::Loop, true},
      {"loop_fvar_bound3", Scheme::Loop, true},
      {"loop_icos_infsharp", Scheme::Loop, true},
      {"loop_icos_semisharp", Scheme::Loop, true},
      {"loop_icosahedron", Scheme::Loop, true},
      {"loop_nonman_edge100", Scheme::Loop, true},
      {"loop_nonman_edges", Scheme::Loop, true},
      {"loop_nonman_verts", Scheme::Loop, true},
      {"loop_pole360", Scheme::Loop, true},
      {"loop_pole64", Scheme::Loop, true},
      {"loop_pole8", Scheme::Loop, true},
      {"loop_saddle_edgecorner", Scheme::Loop, true},
      {"loop_saddle_edgeonly", Scheme::Loop, true},
      {"loop_tetrahedron", Scheme::Loop, true},
      {"loop_toroidal_tet", Scheme::Loop, true},
      {"loop_triangle_edgecorner", Scheme::Loop, true},
      {"loop_triangle_edgenone", Scheme::Loop, true},
      {"loop_triangle_edgeonly", Scheme::Loop, true},
      {"loop_val2_interior", Scheme::Loop, true},
      {"loop_xord_boundary", Scheme::Loop, true},
      {"loop_xord_interior", Scheme::Loop, true},
  };
  std::vector<RegressionShape> shapes;
  for (const Entry& e : entries)
    shapes.push_back({regressionShapesDir() + "/" + e.name + ".obj", e.name, e.scheme, e.loadable,
                      e.loadable                                               ? ""
                      : std::string(e.name).find("hedit") != std::string::npos ? "OpenSubdiv 3 cannot do"
                                                                               : "twice, not side by side"});
  return shapes;
}

}  // namespace squashpose::test
