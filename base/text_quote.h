#pragma once
// The one way a message quotes text it read (a token of a file, an argument, a
// JSON key): short, on one line, and without the bytes that are not printable,
// so an error never echoes a file's contents nor breaks a terminal's line.
#include <string>
#include <string_view>

namespace squashpose {

/// At most this many characters of a token appear in a message.
inline constexpr std::size_t kMaxQuotedChars = 40;

/// "'token'": printable ASCII as it is, `\n`, `\t`, `\r` and `\\` escaped as in
/// C, any other byte as \xNN (so bytes of UTF-8 too: a message stays ASCII);
/// past kMaxQuotedChars characters the rest is cut to "...' (N bytes)".
std::string quotedToken(std::string_view token);

/// Whether `bytes` look like text: no NUL byte, and at most a few control
/// bytes other than tab, CR, LF, FF and VT in the first 4 kB. A reader that
/// finds a file is not text says so instead of quoting what it found.
bool looksLikeText(std::string_view bytes);

/// Whether `token` could be a keyword of a format: 1 to 32 ASCII letters,
/// digits, '_' or '-'. A reader quotes an unknown keyword only then; anything
/// else at a keyword's place (a line of another kind of file) is described,
/// not echoed.
bool looksLikeKeyword(std::string_view token);

/// Whether `bytes` are well-formed UTF-8 (what a JSON file can name).
bool isValidUtf8(std::string_view bytes);

/// "PATH: is not a text file (WHAT is text)" when `bytes` do not look like
/// text, for the readers of text formats to throw before they quote anything.
void requireText(std::string_view bytes, const std::string& path, std::string_view what);

}  // namespace squashpose
