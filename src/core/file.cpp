#include "crossplan/core/file.hpp"

#include <zlib.h>

#include <cerrno>
#include <cstring>

#include "crossplan/core/error.hpp"

namespace crossplan::core {

std::string read_file(const std::filesystem::path& file) {
  gzFile in = gzopen(file.c_str(), "rb");  // transparent: plain files are read as they are
  if (in == nullptr) {
    throw Error("cannot open '" + file.string() + "': " + std::strerror(errno));
  }
  std::string text;
  char buffer[1 << 16];
  int n = 0;
  while ((n = gzread(in, buffer, sizeof buffer)) > 0) {
    text.append(buffer, static_cast<std::size_t>(n));
  }
  int code = Z_OK;
  const std::string message = n < 0 ? gzerror(in, &code) : "";
  gzclose(in);
  if (n < 0) {
    throw Error("cannot read '" + file.string() + "': " + message);
  }
  return text;
}

}  // namespace crossplan::core
