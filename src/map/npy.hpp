#pragma once
/// A NumPy `.npy` file of 64-bit integers (the BARN reference paths): the format's magic
/// "\x93NUMPY", version 1.0, 2.0 or 3.0, the header's Python dict literal with 'descr' '<i8'
/// (or '=i8'; the data is read as little-endian), 'fortran_order' and a 2-D 'shape', then
/// exactly rows x cols values. Anything else is one InputError naming the file and the rule.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace navbed::map {

struct Int64Matrix {
  std::int64_t rows = 0, cols = 0;
  std::vector<std::int64_t> values;  ///< row-major
  std::int64_t at(std::int64_t r, std::int64_t c) const { return values[r * cols + c]; }
};

Int64Matrix ParseNpyInt64Matrix(std::string_view bytes, const std::string& path);
Int64Matrix LoadNpyInt64Matrix(const std::string& path);

}  // namespace navbed::map
