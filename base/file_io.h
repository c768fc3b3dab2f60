#pragma once
// Every file the project writes goes through here: the bytes go to a temporary
// file beside the destination, are flushed, and the temporary is renamed over
// the destination. An interrupted run never leaves a truncated file under the
// final name, and a failed save never destroys the previous file.
#include <string>
#include <string_view>

namespace squashpose {

/// Writes `bytes` to `path` atomically. Throws InputError naming `path` if the
/// directory is not writable or the disk is full; the temporary is removed.
void writeFileAtomically(const std::string& path, std::string_view bytes);

/// Reads a whole file. Throws InputError "PATH: cannot read: <reason>".
std::string readWholeFile(const std::string& path);

}  // namespace squashpose
