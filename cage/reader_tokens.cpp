#include "cage/reader_tokens.h"

#include <charconv>

namespace squashpose::cage::detail {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// from_chars takes no leading '+', which files do write.
std::string_view withoutPlus(std::string_view token) {
  return token.size() > 1 && token[0] == '+' && token[1] != '-' ? token.substr(1) : token;
}

}  // namespace

void TokenScanner::skipBlanks(bool stopAtNewline) {
  while (at_ < text_.size()) {
    const char c = text_[at_];
    if (c == '\n') {
      if (stopAtNewline) return;
      ++line_;
      ++at_;
    } else if (isBlank(c)) {
      ++at_;
    } else if (c == '#' && comments_) {
      while (at_ < text_.size() && text_[at_] != '\n') ++at_;
    } else {
      return;
    }
  }
}

std::string_view TokenScanner::next() {
  skipBlanks(false);
  tokenLine_ = line_;
  const std::size_t start = at_;
  while (at_ < text_.size() && !isBlank(text_[at_]) && text_[at_] != '\n' && !(comments_ && text_[at_] == '#'))
    ++at_;
  return text_.substr(start, at_ - start);
}

std::string_view TokenScanner::nextOnLine() {
  skipBlanks(true);
  if (at_ >= text_.size() || text_[at_] == '\n') return {};
  return next();
}

void TokenScanner::skipLine() {
  while (at_ < text_.size() && text_[at_] != '\n') ++at_;
}

std::optional<double> parseDouble(std::string_view token) {
  token = withoutPlus(token);
  double value = 0.0;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  if (token.empty() || result.ptr != end) return std::nullopt;
  // Out of range: from_chars leaves value alone; a coordinate of 1e400 is not a coordinate.
  if (result.ec != std::errc()) return std::nullopt;
  return value;
}

std::optional<std::int64_t> parseInteger(std::string_view token) {
  token = withoutPlus(token);
  std::int64_t value = 0;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  if (token.empty() || result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

std::string quoteToken(std::string_view token) {
  constexpr std::size_t kMax = 24;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (token.size() > kMax) out += "...";
  return out + "'";
}

}  // namespace squashpose::cage::detail
