#include "cage/reader_tokens.h"

namespace squashpose::cage::detail {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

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
  while (at_ < text_.size() && !isBlank(text_[at_]) && text_[at_] != '\n' && !(comments_ && text_[at_] == '#')) ++at_;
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

}  // namespace squashpose::cage::detail
