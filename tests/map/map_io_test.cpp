#include "map/map_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "map/test_grids.hpp"

namespace navbed::map {
namespace {

const std::string kMaps = std::string(NAVBED_SOURCE_DIR) + "/assets/maps/";

std::string ErrorOf(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

struct MapFigures {
  const char* file;
  int width, height;
  std::size_t blocked;
};

// Every Moving AI map in assets/ loads with the width, height and passable-cell count that
// assets/maps/movingai/SOURCES.md gives (blocked = width * height - passable).
TEST(LoadMovingAiMap, AssetMapsMatchSourcesFigures) {
  const MapFigures figures[] = {
      {"random-32-32-10", 32, 32, 1024 - 922},     {"room-32-32-4", 32, 32, 1024 - 682},
      {"maze-32-32-2", 32, 32, 1024 - 666},        {"arena", 49, 49, 2401 - 2054},
      {"den312d", 65, 81, 5265 - 2445},            {"lak303d", 194, 194, 37636 - 14784},
      {"Berlin_0_256", 256, 256, 65536 - 48147},   {"random512-10-0", 512, 512, 262144 - 235900},
      {"maze512-1-0", 512, 512, 262144 - 131071},  {"8room_000", 512, 512, 262144 - 206642}};
  for (const MapFigures& f : figures) {
    const OccupancyGrid grid = LoadMovingAiMap(kMaps + "movingai/" + f.file + ".map");
    EXPECT_EQ(grid.width(), f.width) << f.file;
    EXPECT_EQ(grid.height(), f.height) << f.file;
    EXPECT_EQ(grid.BlockedCount(), f.blocked) << f.file;
  }
}

// Every ROS map loads with its size and resolution, and with unknown pixels blocked, its
// occupied + unknown count; with unknown free, its occupied count. The counts were taken at
// copy time by an independent script (assets/maps/rosmaps/SOURCES.md, "Counts").
TEST(LoadRosMap, AssetMapsMatchSourcesFigures) {
  struct RosFigures {
    const char* file;
    int width, height;
    double resolution;
    std::size_t occupied, unknown;
  };
  const RosFigures figures[] = {{"turtlebot3_world", 384, 384, 0.05, 870, 138683},
                                {"depot", 604, 307, 0.05, 5947, 0},
                                {"warehouse", 1006, 1674, 0.03, 30951, 230801},
                                {"100by100_10", 2000, 2000, 0.05, 413060, 0}};
  for (const RosFigures& f : figures) {
    const std::string path = kMaps + "rosmaps/" + f.file + ".yaml";
    const OccupancyGrid blocked = LoadRosMap(path);
    EXPECT_EQ(blocked.width(), f.width) << f.file;
    EXPECT_EQ(blocked.height(), f.height) << f.file;
    EXPECT_DOUBLE_EQ(blocked.resolution_m(), f.resolution) << f.file;
    EXPECT_EQ(blocked.BlockedCount(), f.occupied + f.unknown) << f.file;
    EXPECT_EQ(LoadRosMap(path, RosMapOptions{false}).BlockedCount(), f.occupied) << f.file;
  }
  EXPECT_EQ(LoadRosMap(kMaps + "rosmaps/turtlebot3_world.yaml").origin_m(), Vec2(-10.0, -10.0));
}

// The file's top row becomes the grid's top row (j = height - 1); CRLF and a missing final
// newline are accepted; every blocked letter is blocked and every free letter free.
TEST(ParseMovingAiMap, FlipsRowsAndAcceptsCrlfAndLetters) {
  const std::string text = "type octile\r\nheight 2\r\nwidth 4\r\nmap\r\n@TOW\r\n.GS.";
  const OccupancyGrid grid = ParseMovingAiMap(text, "x.map");
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(grid.IsBlocked(Cell{i, 1})) << i;
    EXPECT_TRUE(grid.IsFree(Cell{i, 0})) << i;
  }
  EXPECT_EQ(CellFromMovingAi(0, 0, 2), (Cell{0, 1}));
}

// Bad Moving AI files give one message naming the file, the line and the rule.
TEST(ParseMovingAiMap, RejectsBadFilesWithLocatedMessages) {
  auto error = [](const std::string& text) {
    return ErrorOf([&] { ParseMovingAiMap(text, "m.map"); });
  };
  EXPECT_EQ(error("type grid\nheight 1\nwidth 1\nmap\n."),
            "m.map:1:1: header = 'type grid': a Moving AI map must start with 'type octile'");
  EXPECT_EQ(error("type octile\nheight 2\nwidth 3\nmap\n...\n.."),
            "m.map:6:1: row = 2 characters: every row must have the header's width 3");
  EXPECT_EQ(error("type octile\nheight 1\nwidth 3\nmap\n....\n"),
            "m.map:5:1: row = 4 characters: every row must have the header's width 3");
  EXPECT_EQ(error("type octile\nheight 0\nwidth 3\nmap\n"),
            "m.map:2: width x height = 3x0: width and height must be at least 1");
  EXPECT_EQ(error("type octile\nheight 4\nwidth 100000000\nmap\n"),
            "m.map:2: width x height = 100000000x4: width and height must be at most 16384");
  EXPECT_EQ(error("type octile\nheight 2\nwidth 2\nmap\n..\n"),
            "m.map:5: rows = 1: the header says height 2");
  EXPECT_EQ(error("type octile\nheight 1\nwidth 2\nmap\n..\n..\n"),
            "m.map:6:1: rows = '..': more rows than the header's height 1");
  EXPECT_EQ(error("type octile\nheight 1\nwidth 2\nmap\n.x\n"),
            "m.map:5:2: cell = 'x': must be one of . G S (free) or @ O T W (blocked)");
  EXPECT_EQ(error("type octile\nheight x\nwidth 2\nmap\n"),
            "m.map:2:1: height = 'x': must be a non-negative integer");
}

// Inline rows: '#' and '@' blocked, first row on top, unequal rows and bad characters located.
TEST(ParseRows, ReadsAndLocatesProblems) {
  const OccupancyGrid grid = testing::GridFromRows({"#..", "..@"}, 0.5);
  EXPECT_TRUE(grid.IsBlocked(Cell{0, 1}));
  EXPECT_TRUE(grid.IsBlocked(Cell{2, 0}));
  EXPECT_EQ(grid.BlockedCount(), 2u);
  EXPECT_EQ(grid.CellCenter(Cell{1, 1}), Vec2(0.75, 0.75));
  const std::string error = ErrorOf([] {
    ParseRows({TextRow{"...", {"s.yaml", 4, 5}}, TextRow{"..", {"s.yaml", 5, 5}},
               TextRow{".x.", {"s.yaml", 6, 5}}},
              1.0);
  });
  EXPECT_EQ(error, "s.yaml:5:5: map.rows = '..': row 2 has 2 cells, the first row has 3");
}

class PgmFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("navbed_pgm_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& bytes) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  std::filesystem::path dir_;
};

// P2 and 16-bit P5 images read the same occupancy; negate flips it; thresholds follow Nav2.
TEST_F(PgmFiles, TextBinary16BitAndNegateAgree) {
  // Pixels (top row first): white free, black occupied, mid grey unknown.
  Write("a.pgm", "P2\n# comment\n3 1\n255\n255 0 128\n");
  Write("b.pgm", std::string("P5\n3 1\n65535\n") + std::string("\xff\xff\x00\x00\x80\x00", 6));
  const std::string yaml_a = Write("a.yaml", "image: a.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  const std::string yaml_b = Write("b.yaml", "image: b.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  const std::string yaml_n =
      Write("n.yaml", "image: a.pgm\nresolution: 0.1\norigin: [1, 2, 0]\nnegate: 1\n");
  for (const std::string& path : {yaml_a, yaml_b}) {
    const OccupancyGrid grid = LoadRosMap(path);
    EXPECT_FALSE(grid.IsBlocked(Cell{0, 0})) << path;
    EXPECT_TRUE(grid.IsBlocked(Cell{1, 0})) << path;
    EXPECT_TRUE(grid.IsBlocked(Cell{2, 0})) << path;  // unknown -> blocked by default
    EXPECT_FALSE(LoadRosMap(path, RosMapOptions{false}).IsBlocked(Cell{2, 0})) << path;
  }
  const OccupancyGrid negated = LoadRosMap(yaml_n, RosMapOptions{false});
  EXPECT_TRUE(negated.IsBlocked(Cell{0, 0}));
  EXPECT_FALSE(negated.IsBlocked(Cell{1, 0}));
  EXPECT_EQ(negated.origin_m(), Vec2(1.0, 2.0));
}

// Bad PGM and map YAML files give one located message each.
TEST_F(PgmFiles, RejectsBadImagesAndYaml) {
  Write("short.pgm", "P5\n4 4\n255\nabc");
  Write("nonnum.pgm", "P5\nfour 4\n255\n");
  Write("big.pgm", "P5\n100000000 2\n255\n");
  Write("ok.pgm", "P5\n1 1\n255\n\xff");
  auto error = [&](const std::string& yaml) {
    return ErrorOf([&] { LoadRosMap(Write("m.yaml", yaml)); });
  };
  const std::string m = (dir_ / "m.yaml").string();
  const std::string p = dir_.string() + "/";
  EXPECT_EQ(error("image: short.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"),
            p + "short.pgm: data = 3 bytes: the header says 4x4 pixels, 16 bytes");
  EXPECT_EQ(error("image: nonnum.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"),
            p + "nonnum.pgm:2: width = 'four': must be a non-negative integer in the PGM header");
  EXPECT_EQ(error("image: big.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"),
            p + "big.pgm:2: width x height = 100000000x2: width and height must be at most 16384");
  EXPECT_EQ(error("image: ok.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n"),
            m + ":2:13: resolution = -0.05: must be > 0");
  EXPECT_EQ(error("image: ok.pgm\nresolution: .nan\norigin: [0, 0, 0]\n"),
            m + ":2:13: resolution = .nan: must be finite");
  EXPECT_EQ(error("image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0.5]\n"),
            m + ":3:16: origin[2] = 0.5: must be 0: rotated maps are not supported");
  EXPECT_EQ(error("image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nmode: raw\n"),
            m + ":4:7: mode = raw: must be trinary or scale (raw is not supported)");
  EXPECT_EQ(error("image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\ncolour: 1\n"),
            m + ":4:1: colour: unknown key (expected image, resolution, origin, negate, "
                "occupied_thresh, free_thresh, mode)");
  EXPECT_EQ(error("image: ok.pgm\norigin: [0, 0, 0]\n"), m + ": resolution: is required");
  EXPECT_EQ(error("image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"),
            p + "missing.pgm: cannot open: no such file");
}

}  // namespace
}  // namespace navbed::map
