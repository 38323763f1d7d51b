#include "crossplan/core/file.hpp"

#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>

#include "crossplan/core/error.hpp"

namespace crossplan::core {
namespace {

// What a path that is not a regular file is, for the message; empty for a regular file.
std::string what_it_is(const std::filesystem::path& path) {
  struct stat info {};
  if (stat(path.c_str(), &info) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) {
      struct stat link {};
      return lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)
                 ? "is a symlink to nothing (dangling)"
                 : "does not exist";
    }
    if (errno == ELOOP) {
      return "is a symlink loop";
    }
    return std::string("cannot be examined: ") + std::strerror(errno);
  }
  if (S_ISREG(info.st_mode)) {
    return "";
  }
  if (S_ISDIR(info.st_mode)) {
    return "is a directory, not a file";
  }
  if (S_ISFIFO(info.st_mode)) {
    return "is a FIFO (named pipe), not a file";
  }
  if (S_ISCHR(info.st_mode)) {
    return "is a character device, not a file";
  }
  if (S_ISBLK(info.st_mode)) {
    return "is a block device, not a file";
  }
  if (S_ISSOCK(info.st_mode)) {
    return "is a socket, not a file";
  }
  return "is not a regular file";
}

}  // namespace

void require_readable_file(const std::filesystem::path& path, const std::string& what) {
  const std::string why = what_it_is(path);
  if (!why.empty()) {
    throw Error(what + " '" + path.string() + "' " + why);
  }
  if (access(path.c_str(), R_OK) != 0) {
    throw Error(what + " '" + path.string() + "' cannot be read: " + std::strerror(errno));
  }
}

std::string read_file(const std::filesystem::path& file) {
  require_readable_file(file, "file");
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
