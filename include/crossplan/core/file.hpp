#pragma once
// Reading whole data files (SUMO nets, route files, configurations), plain or gzip-compressed
// (SUMO reads `.net.xml.gz` and gzipped route files; so do we). zlib detects the gzip header, so
// the file name does not matter.

#include <filesystem>
#include <string>

namespace crossplan::core {

// The file's (decompressed) bytes. Throws core::Error naming the file when it cannot be opened
// or is a corrupt gzip stream.
std::string read_file(const std::filesystem::path& file);

}  // namespace crossplan::core
