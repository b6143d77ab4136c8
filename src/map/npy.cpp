#include "map/npy.hpp"

#include <charconv>
#include <cstring>
#include <optional>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/file_io.hpp"

namespace navbed::map {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& field, const std::string& value,
                       const std::string& rule) {
  throw InputError(Problem{SourceLocation{path, 0, 0}, field, value, rule});
}

std::uint64_t LittleEndian(std::string_view bytes, std::size_t at, int width) {
  std::uint64_t v = 0;
  for (int k = width - 1; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
  return v;
}

/// The value of `key` in the header's dict literal, as written: a '...' string, a (...) tuple
/// or a bare word.
std::string HeaderValue(const std::string& header, const std::string& key,
                        const std::string& path) {
  const std::size_t at = header.find("'" + key + "'");
  const std::size_t colon =
      at == std::string::npos ? std::string::npos : header.find(':', at + key.size() + 2);
  const std::size_t begin =
      colon == std::string::npos ? std::string::npos : header.find_first_not_of(" \t", colon + 1);
  if (begin == std::string::npos) Fail(path, "header." + key, "", "is required");
  const char open = header[begin];
  const char close = open == '\'' ? '\'' : open == '(' ? ')' : '\0';
  const std::size_t end =
      close ? header.find(close, begin + 1) : header.find_first_of(",} \t", begin);
  if (end == std::string::npos) Fail(path, "header." + key, header.substr(begin), "is not closed");
  return header.substr(begin, end - begin + (close ? 1 : 0));
}

/// The two numbers of "(rows, cols)" or "(rows, cols,)", as written; nullopt for anything else.
std::optional<std::pair<std::string, std::string>> TwoDimensions(const std::string& shape) {
  if (shape.size() < 2 || shape.front() != '(' || shape.back() != ')') return std::nullopt;
  std::vector<std::string> parts{""};
  for (const char c : shape.substr(1, shape.size() - 2)) {
    if (c == ',') {
      parts.emplace_back();
    } else if (c != ' ') {
      if (c < '0' || c > '9') return std::nullopt;
      parts.back() += c;
    }
  }
  if (parts.size() == 3 && parts.back().empty()) parts.pop_back();  // a trailing comma
  if (parts.size() != 2 || parts[0].empty() || parts[1].empty()) return std::nullopt;
  return std::make_pair(parts[0], parts[1]);
}

}  // namespace

Int64Matrix ParseNpyInt64Matrix(std::string_view bytes, const std::string& path) {
  if (bytes.size() < 10 || bytes.substr(0, 6) != std::string_view("\x93NUMPY", 6))
    Fail(path, "magic", "", "not a NumPy .npy file (it must start with \\x93NUMPY)");
  const int major = static_cast<unsigned char>(bytes[6]);
  if (major < 1 || major > 3) Fail(path, "version", std::to_string(major), "must be 1, 2 or 3");
  const int width = major == 1 ? 2 : 4;
  const std::size_t header_len = LittleEndian(bytes, 8, width);
  const std::size_t data_at = 8 + width + header_len;
  if (data_at > bytes.size()) Fail(path, "header", "", "runs past the end of the file");
  const std::string header(bytes.substr(8 + width, header_len));
  const std::string descr = HeaderValue(header, "descr", path);
  if (descr != "'<i8'" && descr != "'=i8'")
    Fail(path, "header.descr", descr, "must be '<i8' (little-endian int64)");
  const bool fortran = HeaderValue(header, "fortran_order", path) == "True";
  const std::string shape = HeaderValue(header, "shape", path);
  const auto dimensions = TwoDimensions(shape);
  if (!dimensions) Fail(path, "header.shape", shape, "must be 2-D (rows, cols)");
  Int64Matrix out;
  const auto dimension = [&](const std::string& text) {
    std::int64_t v = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (error != std::errc() || v > (std::int64_t{1} << 32))
      Fail(path, "header.shape", shape, "is too large (at most 2^32 per dimension)");
    return v;
  };
  out.rows = dimension(dimensions->first);
  out.cols = dimension(dimensions->second);
  const std::uint64_t count =
      static_cast<std::uint64_t>(out.rows) * static_cast<std::uint64_t>(out.cols);
  if (bytes.size() - data_at != 8 * count)
    Fail(path, "data", std::to_string(bytes.size() - data_at) + " bytes",
         "must be exactly rows x cols x 8 bytes (" + std::to_string(8 * count) + ")");
  out.values.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    // Fortran order stores column after column.
    const std::size_t r = fortran ? k % out.rows : k / out.cols,
                      c = fortran ? k / out.rows : k % out.cols;
    out.values[r * out.cols + c] =
        static_cast<std::int64_t>(LittleEndian(bytes, data_at + 8 * k, 8));
  }
  return out;
}

Int64Matrix LoadNpyInt64Matrix(const std::string& path) {
  return ParseNpyInt64Matrix(ReadFileOrThrow(path), path);
}

}  // namespace navbed::map
