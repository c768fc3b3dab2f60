#pragma once
// What the cage readers share: whitespace tokens with their line numbers.
// Numbers are read by base/number_text.h's one grammar and tokens quoted in
// messages by base/text_quote.h, as every reader of the project does.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace squashpose::cage::detail {

/// Splits text into whitespace-separated tokens, one at a time, counting lines.
/// `#` starts a comment to the end of the line when `comments` is set (OFF).
class TokenScanner {
 public:
  TokenScanner(std::string_view text, bool comments) : text_(text), comments_(comments) {}

  /// The next token, or an empty view at the end of the text.
  std::string_view next();
  /// The next token if it is on the current line (after the last one returned).
  std::string_view nextOnLine();
  /// Skips the rest of the current line.
  void skipLine();
  /// The line of the last token returned (1-based).
  int line() const { return tokenLine_; }
  /// Bytes not yet read.
  std::size_t remaining() const { return text_.size() - at_; }

 private:
  void skipBlanks(bool stopAtNewline);
  std::string_view text_;
  bool comments_;
  std::size_t at_ = 0;
  int line_ = 1;
  int tokenLine_ = 1;
};

}  // namespace squashpose::cage::detail
