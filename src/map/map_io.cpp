#include "map/map_io.hpp"

#include <cmath>
#include <filesystem>

#include "core/file_io.hpp"
#include "core/text.hpp"
#include "map/yaml_document.hpp"

namespace navbed::map {
namespace {

SourceLocation At(const std::string& path, int line, int column = 0) {
  return SourceLocation{path, line, column};
}

std::string Quote(std::string_view text) { return "'" + QuoteForMessage(text) + "'"; }

std::string DescribeChar(char c) { return Quote(std::string_view(&c, 1)); }

}  // namespace

OccupancyGrid ParseRows(const std::vector<TextRow>& rows, double resolution_m) {
  const SourceLocation first = rows.empty() ? SourceLocation{} : rows.front().where;
  if (rows.empty()) throw InputError(Problem{first, "map.rows", "", "must have at least one row"});
  const std::int64_t width = static_cast<std::int64_t>(rows.front().text.size());
  CheckGridSizeOrThrow(width, static_cast<std::int64_t>(rows.size()), first, "map.rows");
  ProblemList problems;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (static_cast<std::int64_t>(rows[r].text.size()) != width) {
      problems.Add(rows[r].where, "map.rows", Quote(rows[r].text),
                   "row " + std::to_string(r + 1) + " has " + std::to_string(rows[r].text.size()) +
                       " cells, the first row has " + std::to_string(width));
    }
  }
  problems.ThrowIfAny();
  OccupancyGrid grid(static_cast<int>(width), static_cast<int>(rows.size()), resolution_m);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int j = static_cast<int>(rows.size() - 1 - r);
    for (int i = 0; i < width; ++i) {
      const char c = rows[r].text[static_cast<std::size_t>(i)];
      if (c == '#' || c == '@') {
        grid.SetBlocked(Cell{i, j}, true);
      } else if (c != '.') {
        SourceLocation where = rows[r].where;
        where.column += i;
        problems.Add(where, "map.rows", DescribeChar(c),
                     "a cell must be '.' (free), '#' or '@' (blocked)");
      }
    }
  }
  problems.ThrowIfAny();
  return grid;
}

namespace {

/// A Moving AI map's size, from its four header lines ('type octile', then 'height H' and
/// 'width W' in either order, then 'map'), each checked.
struct MovingAiSize {
  std::int64_t width = -1, height = -1;
};

MovingAiSize ReadMovingAiHeader(const std::vector<std::string_view>& lines,
                                const std::string& path) {
  auto header = [&](std::size_t index) -> std::vector<std::string_view> {
    return index < lines.size() ? SplitWhitespace(lines[index]) : std::vector<std::string_view>{};
  };
  const std::vector<std::string_view> type = header(0);
  if (type.size() != 2 || type[0] != "type" || type[1] != "octile") {
    throw InputError(Problem{At(path, 1, 1), "header", Quote(lines[0]),
                             "a Moving AI map must start with 'type octile'"});
  }
  MovingAiSize size;
  for (std::size_t index = 1; index <= 2; ++index) {
    const std::vector<std::string_view> field = header(index);
    const int line = static_cast<int>(index) + 1;
    const std::string shown = index < lines.size() ? Quote(lines[index]) : "end of file";
    if (field.size() != 2 || (field[0] != "height" && field[0] != "width")) {
      throw InputError(Problem{At(path, line, 1), "header", shown,
                               "expected 'height H' and 'width W' after 'type octile'"});
    }
    const auto value = ParseInt(field[1]);
    if (!value || *value < 0) {
      throw InputError(Problem{At(path, line, 1), std::string(field[0]), Quote(field[1]),
                               "must be a non-negative integer"});
    }
    std::int64_t& target = field[0] == "height" ? size.height : size.width;
    if (target != -1) {
      throw InputError(Problem{At(path, line, 1), std::string(field[0]), "", "given twice"});
    }
    target = *value;
  }
  const std::vector<std::string_view> map_word = header(3);
  if (map_word.size() != 1 || map_word[0] != "map") {
    throw InputError(Problem{At(path, 4, 1), "header",
                             lines.size() > 3 ? Quote(lines[3]) : "end of file",
                             "expected the line 'map' before the rows"});
  }
  CheckGridSizeOrThrow(size.width, size.height, At(path, 2), "width x height");
  return size;
}

constexpr std::size_t kMovingAiFirstRow = 4;  ///< the line index of the first row

/// Exactly `size.height` rows after the header (blank lines may follow), checked.
void CheckMovingAiRowCount(const std::vector<std::string_view>& lines, const std::string& path,
                           const MovingAiSize& size) {
  const std::size_t rows_present = lines.size() - kMovingAiFirstRow;
  if (rows_present < static_cast<std::size_t>(size.height)) {
    throw InputError(Problem{At(path, static_cast<int>(lines.size())), "rows",
                             std::to_string(rows_present),
                             "the header says height " + std::to_string(size.height)});
  }
  for (std::size_t index = kMovingAiFirstRow + size.height; index < lines.size(); ++index) {
    if (!SplitWhitespace(lines[index]).empty()) {
      throw InputError(
          Problem{At(path, static_cast<int>(index) + 1, 1), "rows", Quote(lines[index]),
                  "more rows than the header's height " + std::to_string(size.height)});
    }
  }
}

/// The rows' cells (the first 20 problems reported at once).
OccupancyGrid ReadMovingAiRows(const std::vector<std::string_view>& lines, const std::string& path,
                               const MovingAiSize& size, double resolution_m) {
  const std::int64_t width = size.width, height = size.height;
  OccupancyGrid grid(static_cast<int>(width), static_cast<int>(height), resolution_m);
  ProblemList problems;
  for (std::int64_t y = 0; y < height && problems.size() < 20; ++y) {
    const std::string_view row = lines[kMovingAiFirstRow + y];
    const int line = static_cast<int>(kMovingAiFirstRow + y) + 1;
    if (static_cast<std::int64_t>(row.size()) != width) {
      problems.Add(At(path, line, 1), "row", std::to_string(row.size()) + " characters",
                   "every row must have the header's width " + std::to_string(width));
      continue;
    }
    for (std::int64_t x = 0; x < width; ++x) {
      const char c = row[static_cast<std::size_t>(x)];
      switch (c) {
        case '.':
        case 'G':
        case 'S':
          break;
        case '@':
        case 'O':
        case 'T':
        case 'W':
          grid.SetBlocked(
              CellFromMovingAi(static_cast<int>(x), static_cast<int>(y), static_cast<int>(height)),
              true);
          break;
        default:
          problems.Add(At(path, line, static_cast<int>(x) + 1), "cell", DescribeChar(c),
                       "must be one of . G S (free) or @ O T W (blocked)");
      }
    }
  }
  problems.ThrowIfAny();
  return grid;
}

}  // namespace

OccupancyGrid ParseMovingAiMap(std::string_view text, const std::string& path,
                               double resolution_m) {
  CheckTextOrThrow(text, path);
  const std::vector<std::string_view> lines = SplitLines(text);
  if (lines.empty()) throw InputError(Problem{At(path, 0), "", "", "file is empty"});
  const MovingAiSize size = ReadMovingAiHeader(lines, path);
  CheckMovingAiRowCount(lines, path, size);
  return ReadMovingAiRows(lines, path, size, resolution_m);
}

OccupancyGrid LoadMovingAiMap(const std::string& path, double resolution_m) {
  return ParseMovingAiMap(ReadFileOrThrow(path), path, resolution_m);
}

namespace {

/// A PGM file's whitespace-separated integers (the header's, and a P2 raster's), '#' comments
/// skipped, with the line each is on.
class PgmTokens {
 public:
  PgmTokens(std::string_view bytes, const std::string& path) : bytes_(bytes), path_(path) {}
  /// The next one, checked non-negative (`name` for the message).
  std::int64_t Next(const char* name) {
    SkipSpaceAndComments();
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_])) &&
           bytes_[pos_] != '#') {
      ++pos_;
    }
    const std::string_view token = bytes_.substr(start, pos_ - start);
    const auto value = ParseInt(token);
    if (!value || *value < 0) {
      throw InputError(Problem{At(path_, line_), name, token.empty() ? "end of file" : Quote(token),
                               "must be a non-negative integer in the PGM header"});
    }
    return *value;
  }
  std::size_t pos() const { return pos_; }
  int line() const { return line_; }

 private:
  void SkipSpaceAndComments() {
    while (pos_ < bytes_.size()) {
      if (bytes_[pos_] == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
        if (bytes_[pos_] == '\n') ++line_;
        ++pos_;
      } else {
        break;
      }
    }
  }

  std::string_view bytes_;
  const std::string& path_;
  std::size_t pos_ = 2;  // after the magic number
  int line_ = 1;
};

/// A P5 raster from `pos` (just after maxval): one whitespace byte, then the pixels, one or two
/// bytes each (big-endian), none above maxval.
void ReadBinaryPixels(std::string_view bytes, std::size_t pos, const std::string& path,
                      PgmImage& image) {
  const SourceLocation whole = At(path, 0);
  const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
  const std::string size = std::to_string(image.width) + "x" + std::to_string(image.height);
  if (pos >= bytes.size()) {
    throw InputError(Problem{whole, "data", "0 bytes", "the header says " + size + " pixels"});
  }
  ++pos;
  const std::size_t bytes_per_pixel = image.max_value > 255 ? 2 : 1;
  const std::size_t needed = count * bytes_per_pixel;
  if (bytes.size() - pos < needed) {
    throw InputError(
        Problem{whole, "data", std::to_string(bytes.size() - pos) + " bytes",
                "the header says " + size + " pixels, " + std::to_string(needed) + " bytes"});
  }
  image.pixels.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const auto hi = static_cast<unsigned char>(bytes[pos + k * bytes_per_pixel]);
    image.pixels[k] = bytes_per_pixel == 1
                          ? hi
                          : static_cast<std::uint16_t>(
                                (hi << 8) | static_cast<unsigned char>(bytes[pos + k * 2 + 1]));
    if (image.pixels[k] > image.max_value) {
      throw InputError(Problem{whole, "pixel " + std::to_string(k), std::to_string(image.pixels[k]),
                               "exceeds maxval " + std::to_string(image.max_value)});
    }
  }
}

/// A P2 raster: the pixels as further tokens, none above maxval.
void ReadTextPixels(PgmTokens& tokens, const std::string& path, PgmImage& image) {
  const std::size_t count = static_cast<std::size_t>(image.width) * image.height;
  image.pixels.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const std::int64_t value = tokens.Next("pixel");
    if (value > image.max_value) {
      throw InputError(Problem{At(path, tokens.line()), "pixel " + std::to_string(k),
                               std::to_string(value),
                               "exceeds maxval " + std::to_string(image.max_value)});
    }
    image.pixels.push_back(static_cast<std::uint16_t>(value));
  }
}

}  // namespace

PgmImage ParsePgm(std::string_view bytes, const std::string& path) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    throw InputError(Problem{At(path, 0), "magic", Quote(bytes.substr(0, 2)),
                             "a PGM image must start with P5 (binary) or P2 (text)"});
  }
  // Header: width, height, maxval, each separated by whitespace and '#' comments.
  PgmTokens tokens(bytes, path);
  const std::int64_t width = tokens.Next("width");
  const int size_line = tokens.line();
  const std::int64_t height = tokens.Next("height");
  const std::int64_t max_value = tokens.Next("maxval");
  CheckGridSizeOrThrow(width, height, At(path, size_line), "width x height");
  if (max_value < 1 || max_value > 65535) {
    throw InputError(Problem{At(path, tokens.line()), "maxval", std::to_string(max_value),
                             "must be in 1..65535"});
  }
  PgmImage image;
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.max_value = static_cast<int>(max_value);
  if (bytes[1] == '5') {
    ReadBinaryPixels(bytes, tokens.pos(), path, image);
  } else {
    ReadTextPixels(tokens, path, image);
  }
  return image;
}

namespace {

struct RosMapSpec {
  std::string image;
  double resolution_m = 0.0;
  Vec2 origin_m = Vec2::Zero();
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
};

std::optional<double> ReadRosNumber(const YamlDocument& document, const YAML::Node& node,
                                    const std::string& field, ProblemList& problems) {
  const auto value = node.IsScalar() ? ParseYamlNumber(node.Scalar()) : std::optional<double>{};
  if (!value) {
    problems.Add(Locate(document.path, node), field, DescribeValue(node), "must be a number");
    return std::nullopt;
  }
  if (!std::isfinite(*value)) {
    problems.Add(Locate(document.path, node), field, DescribeValue(node), "must be finite");
    return std::nullopt;
  }
  return value;
}

RosMapSpec ReadRosMapSpec(const YamlDocument& document) {
  RosMapSpec spec;
  ProblemList problems;
  bool has_image = false, has_resolution = false, has_origin = false;
  const std::string& path = document.path;
  for (const auto& entry : document.root) {
    const std::string key = entry.first.Scalar();
    const YAML::Node& value = entry.second;
    if (key == "image") {
      has_image = true;
      if (!value.IsScalar() || value.Scalar().empty()) {
        problems.Add(Locate(path, value), key, DescribeValue(value), "must be a file name");
      } else {
        spec.image = value.Scalar();
      }
    } else if (key == "resolution") {
      has_resolution = true;
      const auto resolution = ReadRosNumber(document, value, key, problems);
      if (resolution && *resolution <= 0.0) {
        problems.Add(Locate(path, value), key, DescribeValue(value), "must be > 0");
      }
      spec.resolution_m = resolution.value_or(1.0);
    } else if (key == "origin") {
      has_origin = true;
      if (!value.IsSequence() || value.size() != 3) {
        problems.Add(Locate(path, value), key, DescribeValue(value), "must be [x, y, yaw]");
        continue;
      }
      spec.origin_m.x() = ReadRosNumber(document, value[0], "origin[0]", problems).value_or(0.0);
      spec.origin_m.y() = ReadRosNumber(document, value[1], "origin[1]", problems).value_or(0.0);
      const auto yaw = ReadRosNumber(document, value[2], "origin[2]", problems);
      if (yaw && *yaw != 0.0) {
        problems.Add(Locate(path, value[2]), "origin[2]", DescribeValue(value[2]),
                     "must be 0: rotated maps are not supported");
      }
    } else if (key == "negate") {
      const std::string text = value.IsScalar() ? value.Scalar() : "";
      if (text == "0" || text == "false") {
        spec.negate = false;
      } else if (text == "1" || text == "true") {
        spec.negate = true;
      } else {
        problems.Add(Locate(path, value), key, DescribeValue(value), "must be 0 or 1");
      }
    } else if (key == "occupied_thresh" || key == "free_thresh") {
      const auto threshold = ReadRosNumber(document, value, key, problems);
      if (!threshold) continue;
      (key == "occupied_thresh" ? spec.occupied_thresh : spec.free_thresh) = *threshold;
      if (*threshold < 0.0 || *threshold > 1.0) {
        problems.Add(Locate(path, value), key, DescribeValue(value), "must be in [0, 1]");
      }
    } else if (key == "mode") {
      const std::string text = value.IsScalar() ? value.Scalar() : "";
      if (text != "trinary" && text != "scale") {
        problems.Add(Locate(path, value), key, DescribeValue(value),
                     "must be trinary or scale (raw is not supported)");
      }
    } else {
      problems.Add(Locate(path, entry.first), key, "",
                   "unknown key (expected image, resolution, origin, negate, occupied_thresh, "
                   "free_thresh, mode)");
    }
  }
  const SourceLocation whole{path, 0, 0};
  if (!has_image) problems.Add(whole, "image", "", "is required");
  if (!has_resolution) problems.Add(whole, "resolution", "", "is required");
  if (!has_origin) problems.Add(whole, "origin", "", "is required");
  if (problems.empty() && spec.free_thresh >= spec.occupied_thresh) {
    problems.Add(whole, "free_thresh", std::to_string(spec.free_thresh),
                 "must be below occupied_thresh " + std::to_string(spec.occupied_thresh));
  }
  problems.ThrowIfAny();
  return spec;
}

}  // namespace

namespace {

/// The image file a ROS map's YAML names, relative to the YAML's folder; only PGM is read.
std::string RosImagePath(const YamlDocument& document, const RosMapSpec& spec) {
  namespace fs = std::filesystem;
  const fs::path image_path = fs::path(document.path).parent_path() / spec.image;
  const std::string extension = image_path.extension().string();
  if (extension != ".pgm" && extension != ".PGM") {
    throw InputError(Problem{Locate(document.path, document.root["image"]), "image", spec.image,
                             "only PGM images (P5 or P2) are supported"});
  }
  return image_path.string();
}

OccupancyGrid RosGridFromImage(const RosMapSpec& spec, const PgmImage& image,
                               const RosMapOptions& options) {
  OccupancyGrid grid(image.width, image.height, spec.resolution_m, spec.origin_m);
  // Whether a pixel of each value is blocked, decided once per value (not per pixel).
  const double max_value = image.max_value;
  std::vector<std::uint8_t> blocked_of(static_cast<std::size_t>(image.max_value) + 1);
  for (int value = 0; value <= image.max_value; ++value) {
    const double v = value;
    const double occupancy = spec.negate ? v / max_value : (max_value - v) / max_value;
    bool blocked = options.unknown_is_blocked;
    if (occupancy >= spec.occupied_thresh) {
      blocked = true;
    } else if (occupancy <= spec.free_thresh) {
      blocked = false;
    }
    blocked_of[static_cast<std::size_t>(value)] = blocked ? 1 : 0;
  }
  for (int row = 0; row < image.height; ++row) {
    const int j = image.height - 1 - row;
    const std::uint16_t* pixels = image.pixels.data() + static_cast<std::size_t>(row) * image.width;
    for (int i = 0; i < image.width; ++i) {
      if (blocked_of[pixels[i]]) grid.SetBlocked(Cell{i, j}, true);
    }
  }
  return grid;
}

}  // namespace

OccupancyGrid LoadRosMap(const std::string& yaml_path, const RosMapOptions& options) {
  const YamlDocument document = LoadYamlFile(yaml_path);
  const RosMapSpec spec = ReadRosMapSpec(document);
  const std::string image_file = RosImagePath(document, spec);
  return RosGridFromImage(spec, ParsePgm(ReadFileOrThrow(image_file), image_file), options);
}

OccupancyGrid ParseRosMap(const std::string& yaml_text, std::string_view image_bytes,
                          const std::string& yaml_path, const RosMapOptions& options) {
  const YamlDocument document = ParseYamlText(yaml_text, yaml_path);
  const RosMapSpec spec = ReadRosMapSpec(document);
  return RosGridFromImage(spec, ParsePgm(image_bytes, RosImagePath(document, spec)), options);
}

OccupancyGrid LoadMap(const std::string& path, const MapLoadOptions& options) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".map") return LoadMovingAiMap(path, options.resolution_m);
  if (extension == ".yaml" || extension == ".yml") return LoadRosMap(path, options.ros);
  throw InputError(Problem{SourceLocation{path, 0, 0}, "", "",
                           "unknown map format: expected a Moving AI .map or a ROS .yaml"});
}

}  // namespace navbed::map
