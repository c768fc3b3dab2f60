#pragma once
// The memory a run may plan to spend. Work whose size follows from its input
// (refinement tables, baked frames, per-vertex sequences, whole-file reads) is
// estimated in closed form before anything is allocated and refused above the
// limit, so a too-big input ends in one line naming the estimate rather than in
// minutes of swapping and an out-of-memory failure. See docs/limits.md.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "base/error.h"

namespace squashpose {

/// An estimate over memoryLimit(). Callers that own a way to raise the limit
/// (the command line) add how; the message says what and how much.
class MemoryLimitError : public InputError {
 public:
  explicit MemoryLimitError(const std::string& message) : InputError(message) {}
};

/// Bytes of memory one run may plan to use. Default: the machine's physical
/// memory (8 GiB when it cannot be read).
std::uint64_t memoryLimit();

/// Sets memoryLimit() for the rest of the process (0 restores the default).
void setMemoryLimit(std::uint64_t bytes);

/// Throws MemoryLimitError "WHAT needs an estimated 9.1 GB of memory, over the
/// limit of 7.8 GB" when bytes > memoryLimit().
void checkMemoryEstimate(std::string_view what, std::uint64_t bytes);

/// "812 bytes", "3.4 MB", "9.1 GB" (decimal units, 2 significant decimals at most).
std::string byteSizeText(std::uint64_t bytes);

/// "2000000", "512M", "8G", "1.5GB", "64 MiB"... → bytes (K/M/G/T are powers of
/// 1000, KiB/MiB/GiB/TiB powers of 1024; a trailing B is optional). Nothing for
/// anything else, zero or a value over 2^63.
std::optional<std::uint64_t> parseByteSize(std::string_view text);

/// a·b + c without wrapping: saturates at UINT64_MAX, so an estimate from huge
/// counts stays over any limit instead of coming back small.
std::uint64_t saturatingMulAdd(std::uint64_t a, std::uint64_t b, std::uint64_t c = 0);

}  // namespace squashpose
