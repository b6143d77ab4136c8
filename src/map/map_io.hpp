#pragma once
/// Map loaders: inline rows (scenario files), Moving AI `.map`, ROS map_server `.yaml` + PGM.
///
/// Every loader flips the file's top-first rows once, so cell (i, j) has j from the bottom.
/// Every loader checks the size against kMaxGridSide / kMaxGridCells before allocating, and
/// reports bad input as InputError lines "file:line:col: field = value: rule".

#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::map {

/// One row of an inline map as written in a scenario file, top row first.
struct TextRow {
  std::string_view text;  ///< the row's characters
  SourceLocation where;   ///< location of its first character
};

/// Inline rows: '.' free, '#' or '@' blocked, the first row is the top of the map, all rows
/// of equal length. Origin (0, 0).
OccupancyGrid ParseRows(const std::vector<TextRow>& rows, double resolution_m);

/// Moving AI `.map` (movingai.com/benchmarks/formats.html): "type octile", "height H",
/// "width W" (either order), "map", then H rows of W characters. '.', 'G', 'S' are free;
/// '@', 'O', 'T', 'W' blocked. CRLF and a missing final newline are accepted. Origin (0, 0).
OccupancyGrid ParseMovingAiMap(std::string_view text, const std::string& path,
                               double resolution_m = 1.0);
OccupancyGrid LoadMovingAiMap(const std::string& path, double resolution_m = 1.0);

/// Moving AI coordinates (x = column, y = row from the top) to a navbed cell.
inline Cell CellFromMovingAi(int x, int y, int height) { return Cell{x, height - 1 - y}; }

struct RosMapOptions {
  /// What an unknown pixel (between free_thresh and occupied_thresh) becomes. Blocked by
  /// default: a robot should not plan through space nobody has seen.
  bool unknown_is_blocked = true;
};

/// ROS map_server map: a YAML file (image, resolution, origin, negate, occupied_thresh,
/// free_thresh, mode) and the PGM image it names (P5 8- or 16-bit, or P2), relative to the
/// YAML file. Occupancy p = (max - v) / max, or v / max with negate: 1. A pixel is blocked
/// when p >= occupied_thresh, free when p <= free_thresh (Nav2's rule since PR #5071), else
/// unknown. Modes trinary and scale are read alike (scale's intermediate costs become
/// unknown); raw is rejected. The origin's yaw must be 0 (rotated maps are not supported).
OccupancyGrid LoadRosMap(const std::string& yaml_path, const RosMapOptions& options = {});
/// LoadRosMap on bytes in memory: the YAML's text and the bytes of the image it names (the
/// name is still checked; `yaml_path` names the YAML and anchors the image's name in messages).
OccupancyGrid ParseRosMap(const std::string& yaml_text, std::string_view image_bytes,
                          const std::string& yaml_path, const RosMapOptions& options = {});

/// The pixels of a PGM file, top row first, with their maxval.
struct PgmImage {
  int width = 0;
  int height = 0;
  int max_value = 255;
  std::vector<std::uint16_t> pixels;
};
PgmImage ParsePgm(std::string_view bytes, const std::string& path);

struct MapLoadOptions {
  /// Cell size for formats that carry none (Moving AI), m.
  double resolution_m = 1.0;
  RosMapOptions ros;
};

/// Loads by extension: `.map` Moving AI, `.yaml`/`.yml` ROS map_server.
OccupancyGrid LoadMap(const std::string& path, const MapLoadOptions& options = {});

}  // namespace navbed::map
