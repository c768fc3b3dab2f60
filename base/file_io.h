#pragma once
// Every file the project writes goes through here: the bytes go to a temporary
// file beside the destination, are flushed, and the temporary is renamed over
// the destination. An interrupted run never leaves a truncated file under the
// final name, and a failed save never destroys the previous file.
#include <cstdint>
#include <string>
#include <string_view>

namespace squashpose {

/// Writes `bytes` to `path` atomically. Throws InputError naming `path` if the
/// directory is not writable or the disk is full; the temporary is removed.
void writeFileAtomically(const std::string& path, std::string_view bytes);

/// The largest file any reader takes: cages, frames and sculpts index their
/// vertices with 32-bit integers, which no bigger text needs.
inline constexpr std::uint64_t kMaxInputFileBytes = std::uint64_t{2} << 30;

/// Why `path` cannot be read as an input file without reading it: "is a
/// folder, not a file", "is a character device, not a file" (/dev/zero), "is
/// a block device, …", "is a socket, …"; "" for a regular file, a FIFO (read
/// to its end, within the limits) or a path that does not exist.
std::string notAnInputFile(const std::string& path);

/// Reads a whole file into one string allocated once at the file's size (no
/// second copy). The size is checked first: over `maxBytes` (what the caller
/// knows the file can plausibly hold) or over memoryLimit() it is refused
/// before anything is read; a device is refused unread (notAnInputFile), a
/// pipe is read in growing chunks under both limits. Throws InputError
/// "PATH: cannot read: <reason>", "PATH: is a folder, not a file", "PATH: is
/// a character device, not a file", "PATH: 3.00 GB, more than ..." or "PATH:
/// more than 2.15 GB from a pipe, more than ...".
std::string readWholeFile(const std::string& path, std::uint64_t maxBytes = kMaxInputFileBytes);

}  // namespace squashpose
