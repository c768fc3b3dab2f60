#include "base/text_quote.h"

#include <algorithm>
#include <cstdint>

#include "base/error.h"

namespace squashpose {

namespace {

void appendEscaped(std::string& out, unsigned char c) {
  static constexpr char kHex[] = "0123456789abcdef";
  switch (c) {
    case '\n':
      out += "\\n";
      return;
    case '\t':
      out += "\\t";
      return;
    case '\r':
      out += "\\r";
      return;
    case '\\':
      out += "\\\\";
      return;
    default:
      break;
  }
  if (c >= 0x20 && c < 0x7f) {
    out += static_cast<char>(c);
    return;
  }
  out += "\\x";
  out += kHex[c >> 4];
  out += kHex[c & 15];
}

}  // namespace

std::string quotedToken(std::string_view token) {
  std::string out = "'";
  const std::size_t shown = std::min(token.size(), kMaxQuotedChars);
  for (std::size_t i = 0; i < shown; ++i) appendEscaped(out, static_cast<unsigned char>(token[i]));
  if (shown == token.size()) return out + "'";
  return out + "...' (" + std::to_string(token.size()) + " bytes)";
}

bool looksLikeText(std::string_view bytes) {
  const std::string_view head = bytes.substr(0, 4096);
  int control = 0;
  for (const char ch : head) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == 0) return false;
    if (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') ++control;
  }
  // A stray control byte is a damaged text file; many are another kind of file.
  return control <= 4;
}

bool isValidUtf8(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size()) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    // The length the lead byte announces, and the least code point of that
    // length (shorter forms are overlong).
    const int length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (length == 0 || i + static_cast<std::size_t>(length) > bytes.size()) return false;
    std::uint32_t code = length == 1 ? c : c & (0x7F >> length);
    for (int k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(bytes[i + static_cast<std::size_t>(k)]);
      if ((next >> 6) != 0x2) return false;
      code = (code << 6) | (next & 0x3F);
    }
    static constexpr std::uint32_t kLeast[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < kLeast[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    i += static_cast<std::size_t>(length);
  }
  return true;
}

bool looksLikeKeyword(std::string_view token) {
  if (token.empty() || token.size() > 32) return false;
  for (const char c : token)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-'))
      return false;
  return true;
}

void requireText(std::string_view bytes, const std::string& path, std::string_view what) {
  if (!looksLikeText(bytes)) throw InputError(path + ": is not a text file (" + std::string(what) + " is text)");
}

}  // namespace squashpose
