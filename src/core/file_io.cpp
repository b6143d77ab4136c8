#include "core/file_io.hpp"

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

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      std::filesystem::remove(temporary);
      throw InputError(Problem{SourceLocation{path, 0, 0}, "", "", "cannot write this file"});
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary);
    throw InputError(Problem{SourceLocation{path, 0, 0}, "", "", "cannot write: " + error.message()});
  }
}

}  // namespace navbed
