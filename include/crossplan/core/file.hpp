#pragma once
// Reading whole data files (SUMO nets, route files, configurations), plain or gzip-compressed
// (SUMO reads `.net.xml.gz` and gzipped route files; so do we). zlib detects the gzip header, so
// the file name does not matter.

#include <filesystem>
#include <string>

namespace crossplan::core {

// Throws core::Error "<what> '<path>' <why>" unless `path` names a regular file (after following
// symlinks) that this process may read. <why> says what the path is instead: "does not exist",
// "is a directory, not a file", "is a FIFO, not a file", "is a character device, not a file",
// "is a symlink loop", "cannot be read: Permission denied", ...
void require_readable_file(const std::filesystem::path& path, const std::string& what);

// The file's (decompressed) bytes. Throws core::Error naming the file when it is not a readable
// regular file (require_readable_file, what = "file"), or is a corrupt gzip stream.
std::string read_file(const std::filesystem::path& file);

}  // namespace crossplan::core
