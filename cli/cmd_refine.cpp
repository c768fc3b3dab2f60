// squashpose refine CAGE: the cage's subdivision surface at one level, as OBJ.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "base/atomic_file.h"
#include "bake/export_obj_sequence.h"
#include "subdiv/refiner.h"
#include "cli/args.h"
#include "cage/scheme_names.h"
#include "cli/cage_options.h"
#include "cli/command.h"

namespace squashpose::cli {
namespace {

ArgParser refineParser() {
  ArgParser p("refine", "CAGE [options]",
              "Refines a cage (OBJ with OpenSubdiv tags, OFF or PLY) uniformly and writes the\n"
              "refined mesh as OBJ: positions (v), normals (vn) and faces (f a//a ...).");
  p.positional("CAGE", "the control cage");
  addSchemeOption(p);
  p.option("--level", "L", "refinement level 0..6 (default 2)");
  p.flag("--limit", "positions and normals on the limit surface (default: level-L vertices)");
  p.flag("--triangulate", "write triangles instead of the scheme's native faces");
  p.option("--output", "OUT.obj", "where to write (default <cage stem>_L<level>.obj in the current folder)", "-o");
  addMemoryOption(p);
  return p;
}

int runRefine(Args args) {
  const ArgParser parser = refineParser();
  const ParsedArgs parsed = parser.parse(args);
  if (parsed.helpRequested) {
    std::cout << parser.help();
    return 0;
  }
  applyMemoryOption(parser, parsed);
  const std::string& cagePath = parsed.positional[0];
  subdiv::RefinerOptions options;
  options.level = parser.intValue(parsed, "--level", 2, 0, 6);
  options.limit = parsed.has("--limit");
  options.triangulate = parsed.has("--triangulate");
  const std::string output =
      parsed.value("--output")
          .value_or(std::filesystem::path(cagePath).stem().string() + "_L" + std::to_string(options.level) + ".obj");

  const auto start = std::chrono::steady_clock::now();
  const cage::Cage cage = loadCageWithScheme(parser, parsed, cagePath);
  const subdiv::Refiner refiner(cage, options);
  cage::Points3f positions(refiner.outputVertexCount(), 3);
  cage::Points3f normals(refiner.outputVertexCount(), 3);
  refiner.evaluate(cage.restPositions, positions, normals);

  const std::string comment = "squashpose refine " + cagePath + " --scheme " +
                              std::string(cage::schemeName(cage.scheme)) + " --level " + std::to_string(options.level) +
                              (options.limit ? " --limit" : "") + (options.triangulate ? " --triangulate" : "");
  // In pieces through one small buffer: the text grows with the output (214 MB
  // at level 6 of the bundled ball), and the memory estimate, the Refiner's,
  // does not count it.
  makeParentFolders(output);
  AtomicFile file(output);
  bake::ObjFrameWriter().write(positions, normals, refiner.outputVerticesPerFace(), refiner.outputFaceIndices(),
                               comment, [&file](std::string_view piece) { file.write(piece); });
  file.commit();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  const size_t faces =
      refiner.outputFaceIndices().size() / static_cast<size_t>(std::max(1, refiner.outputVerticesPerFace()));
  char timing[32];
  std::snprintf(timing, sizeof timing, "%.1f ms", ms);
  std::cout << "refine: wrote " << output << ": " << faces << " faces, " << refiner.outputVertexCount() << " vertices ("
            << cage::schemeName(cage.scheme) << ", level " << options.level << (options.limit ? ", limit" : "")
            << ") in " << timing << "\n";
  return 0;
}

}  // namespace

SQUASHPOSE_COMMAND("refine", "refine a cage into its subdivision surface (OBJ)", runRefine);

}  // namespace squashpose::cli
