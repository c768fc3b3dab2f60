// The cage readers: OBJ with OpenSubdiv tags, OFF, PLY (ASCII and binary),
// chosen from the bytes as a user's file extension would choose them. Oracle:
// a cage that loads writes OBJ text that loads back to the same text.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "base/error.h"
#include "cage/cage_io.h"

namespace {

using squashpose::InputError;
namespace cage = squashpose::cage;

cage::Cage parse(std::string_view bytes, cage::LoadReport& report) {
  if (bytes.starts_with("ply")) return cage::parsePly(bytes, "fuzz.ply", cage::Scheme::CatmullClark, &report);
  const std::string_view first = bytes.substr(0, bytes.find_first_of(" \t\r\n#"));
  if (first.ends_with("OFF")) return cage::parseOff(bytes, "fuzz.off", cage::Scheme::CatmullClark, &report);
  return cage::parseObj(bytes, "fuzz.obj", &report);
}

void checkRoundTrip(const cage::Cage& loaded) {
  const std::string text = cage::writeObjText(loaded);
  const std::string again = cage::writeObjText(cage::parseObj(text, "round-trip.obj", loaded.scheme));
  if (again != text) {
    std::fprintf(stderr, "OBJ round trip changed the text:\n%s\n---\n%s\n", text.c_str(), again.c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    cage::LoadReport report;
    checkRoundTrip(parse(bytes, report));
  } catch (const InputError& e) {
    if (std::string_view(e.what()).find('\n') != std::string_view::npos) {
      std::fprintf(stderr, "multi-line error: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
