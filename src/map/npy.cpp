#include "map/npy.hpp"

#include <charconv>
#include <cstring>
#include <regex>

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

/// The value of `key` in the header's dict literal, as written ('...' quoted, (...) or a word).
std::string HeaderValue(const std::string& header, const std::string& key,
                        const std::string& path) {
  const std::regex pattern("'" + key + "'\\s*:\\s*('[^']*'|\\([^)]*\\)|\\w+)");
  std::smatch m;
  if (!std::regex_search(header, m, pattern)) Fail(path, "header." + key, "", "is required");
  return m[1].str();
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
  std::smatch m;
  const std::regex two_d("\\(\\s*(\\d+)\\s*,\\s*(\\d+)\\s*,?\\s*\\)");
  if (!std::regex_match(shape, m, two_d))
    Fail(path, "header.shape", shape, "must be 2-D (rows, cols)");
  Int64Matrix out;
  const auto dimension = [&](const std::string& text) {
    std::int64_t v = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (error != std::errc() || v > (std::int64_t{1} << 32))
      Fail(path, "header.shape", shape, "is too large (at most 2^32 per dimension)");
    return v;
  };
  out.rows = dimension(m[1].str());
  out.cols = dimension(m[2].str());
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
