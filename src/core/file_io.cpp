#include "core/file_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/text.hpp"

namespace navbed {

void CheckRegularFileOrThrow(const std::string& path) {
  namespace fs = std::filesystem;
  const SourceLocation where{path, 0, 0};
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error || !fs::exists(status)) {
    throw InputError(Problem{where, "", "", "cannot open: no such file"});
  }
  if (fs::is_directory(status)) {
    throw InputError(Problem{where, "", "", "is a directory, not a file"});
  }
  if (!fs::is_regular_file(status)) {
    throw InputError(Problem{where, "", "", "is not a regular file"});
  }
}

void CheckTextOrThrow(std::string_view bytes, const std::string& path) {
  if (const auto offset = FindBinaryByte(bytes)) {
    throw InputError(Problem{SourceLocation{path, 0, 0}, "", "",
                             "is not a text file (binary data at byte " +
                                 std::to_string(*offset) + ")"});
  }
}

std::string ReadFileOrThrow(const std::string& path, std::size_t max_bytes) {
  namespace fs = std::filesystem;
  const SourceLocation where{path, 0, 0};
  CheckRegularFileOrThrow(path);
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) throw InputError(Problem{where, "", "", "cannot read its size: " + error.message()});
  if (size > max_bytes) {
    throw InputError(Problem{where, "", "",
                             "is " + std::to_string(size) + " bytes, more than the limit of " +
                                 std::to_string(max_bytes)});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(Problem{where, "", "", std::string("cannot open: ") + std::strerror(errno)});
  }
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) {
    throw InputError(Problem{where, "", "", "read failed after " +
                                                std::to_string(in.gcount()) + " bytes"});
  }
  return bytes;
}

std::string TemporaryPathFor(const std::string& path) {
  const std::filesystem::path target(path);
  return (target.parent_path() / ("." + target.filename().string() + ".partial-" +
                                  std::to_string(::getpid())))
      .string();
}

void CheckCanWriteOrThrow(const std::string& path, const std::string& label) {
  namespace fs = std::filesystem;
  const SourceLocation where{label, 0, 0};
  const fs::path folder = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  std::error_code error;
  if (!fs::is_directory(folder, error)) {
    throw InputError(Problem{where, path, "", "its folder does not exist"});
  }
  if (fs::is_directory(path, error)) throw InputError(Problem{where, path, "", "is a directory"});
  // The one sure test: make a file there (under the temporary name the real write will use).
  const std::string probe = TemporaryPathFor(path);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw InputError(Problem{where, path, "", std::string("cannot write in its folder: ") + std::strerror(errno)});
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string temporary = TemporaryPathFor(path);
  const auto fail = [&](const std::string& why) {
    ::unlink(temporary.c_str());
    throw InputError(Problem{SourceLocation{path, 0, 0}, "", "", "cannot write: " + why});
  };
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(std::strerror(errno));
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int saved = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail(std::strerror(saved));
    }
    written += static_cast<std::size_t>(n);
  }
  // A full disk may only show at close (or on a network file system, at fsync).
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int saved = errno;
    ::close(fd);
    fail(std::strerror(saved));
  }
  if (::close(fd) != 0) fail(std::strerror(errno));
  if (::rename(temporary.c_str(), path.c_str()) != 0) fail(std::strerror(errno));
}

}  // namespace navbed
