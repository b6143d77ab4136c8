// Rendering (issue "Offscreen rendering"): scene building counts, pixels at known places and
// the right way up, PNG determinism, and the MP4 stream read back with ffprobe; the CLI's
// errors for an odd size and a missing ffmpeg.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/run_navbed.hpp"
#include "cli/scratch_dir.hpp"
#include "map/rectangles.hpp"
#include "render/image_io.hpp"
#include "render/renderer.hpp"
#include "render/scene.hpp"

namespace navbed::render {
namespace {

namespace fs = std::filesystem;
using testing_support::RunNavbed;

const std::string kScenarios = std::string(NAVBED_SOURCE_DIR) + "/scenarios/";

// A 10 x 5 map of 1 m cells: blocked cells at the top-left (0, 4) and at (4, 1)-(5, 1).
struct Fixture {
  map::OccupancyGrid grid{10, 5, 1.0};
  std::vector<map::CellRect> rects;
  SceneInput input;
  Fixture() {
    grid.SetBlocked(Cell{0, 4}, true);
    grid.SetBlocked(Cell{4, 1}, true);
    grid.SetBlocked(Cell{5, 1}, true);
    rects = map::MergeBlockedCells(grid);
    input.width = 10;
    input.height = 5;
    input.static_rects = &rects;
    input.robot = Pose2{Vec2(7.5, 1.5), 0.0};
    input.robot_radius_m = 0.3;
    input.start_m = Vec2(1.5, 0.5);
    input.goal_m = Vec2(2.5, 2.5);
  }
};

TEST(BuildScene, CountsEveryKindOfItem) {
  Fixture f;
  SceneInput& in = f.input;
  in.unknown_cells = {Cell{6, 3}, Cell{8, 3}};
  in.unknown_sensed = {true, false};
  in.bodies = {{Vec2(3.5, 3.5), Vec2(0.4, 0.0), 0.3, false},
               {Vec2(8.5, 0.5), Vec2::Zero(), 0.2, true},
               {Vec2(5.5, 3.5), Vec2(0.0, -1.0), 0.3, false, 2, true}};
  in.tracks = {{Vec2(5.5, 3.4),
                Vec2(0.0, -1.0),
                0.3,
                {{1.0, Vec2(5.5, 2.4), 0.4}, {2.0, Vec2(5.5, 1.4), 0.5}}}};
  in.scan_pose = in.robot;
  for (int b = 0; b < 8; ++b) {
    in.beam_angles_rad.push_back(b * 0.785);
    in.beam_ranges_m.push_back(b < 3 ? 1.0 : 6.0);  // three hits
  }
  in.max_range_m = 6.0;
  in.global_path_m = {Vec2(1.5, 0.5), Vec2(2.5, 1.5), Vec2(3.5, 2.5), Vec2(5.5, 2.5), Vec2(7.5, 1.5)};
  in.key_points_m = {Vec2(3.5, 2.5), Vec2(7.5, 1.5)};
  const double inf = std::numeric_limits<double>::infinity();
  in.candidates = {{{Vec2(7, 1), Vec2(7.2, 1)}, 0.3}, {{Vec2(7, 1), Vec2(7.2, 1.1)}, 0.1},
                   {{Vec2(7, 1), Vec2(7.2, 0.9)}, inf}, {{Vec2(7, 1), Vec2(7.1, 1)}, 0.9}};
  in.chosen = 1;
  in.window_lo_m = Vec2(4.5, 0);
  in.window_hi_m = Vec2(10, 4.5);
  in.executed_m = {Vec2(1.5, 0.5), Vec2(2, 1), Vec2(3, 1.5)};
  const Scene scene = BuildScene(in);
  EXPECT_EQ(scene.Count(Kind::kGridLine), 11u + 6u);
  EXPECT_EQ(scene.Count(Kind::kBorder), 1u);
  EXPECT_EQ(scene.Count(Kind::kStatic), f.rects.size());
  EXPECT_EQ(f.rects.size(), 2u);
  EXPECT_EQ(scene.Count(Kind::kUnknownSensed), 1u);
  EXPECT_EQ(scene.Count(Kind::kUnknownHidden), 1u);
  EXPECT_EQ(scene.Count(Kind::kMoving), 2u);
  EXPECT_EQ(scene.Count(Kind::kAgent), 1u);
  EXPECT_EQ(scene.Count(Kind::kVelocity), 4u);  // the moving ones' shafts and heads
  EXPECT_EQ(scene.Count(Kind::kTrack), 1u);
  EXPECT_EQ(scene.Count(Kind::kPredicted), 2u);
  EXPECT_EQ(scene.Count(Kind::kBeam), 2u);      // every fourth beam is drawn
  EXPECT_EQ(scene.Count(Kind::kHit), 3u);
  EXPECT_EQ(scene.Count(Kind::kGlobalPath), 1u);
  EXPECT_EQ(scene.Count(Kind::kKeyPoint), 2u);
  EXPECT_EQ(scene.Count(Kind::kCandidate), 2u);  // neither the dropped one nor the chosen one
  EXPECT_EQ(scene.Count(Kind::kChosen), 1u);
  EXPECT_EQ(scene.Count(Kind::kExecuted), 1u);
  EXPECT_EQ(scene.Count(Kind::kWindow), 1u);
  EXPECT_EQ(scene.Count(Kind::kStart), 1u);
  EXPECT_EQ(scene.Count(Kind::kGoal), 1u);
  EXPECT_EQ(scene.Count(Kind::kRobot), 1u);
  const Scene lean = BuildScene(in, SceneOptions{false, false, false});
  EXPECT_EQ(lean.Count(Kind::kGridLine) + lean.Count(Kind::kBeam) + lean.Count(Kind::kCandidate), 0u);
}

TEST(BuildScene, DrawsGridLinesAtEveryCellEveryMetreOrNotAtAll) {
  const std::vector<map::CellRect> none;
  SceneInput in;
  in.static_rects = &none;
  const auto lines = [&](int cells, double resolution_m) {
    in.width = in.height = cells;
    in.resolution_m = resolution_m;
    return BuildScene(in).Count(Kind::kGridLine);
  };
  EXPECT_EQ(lines(100, 0.1), 2u * 101u);  // at most 100 cells a side: every cell
  EXPECT_EQ(lines(120, 0.1), 2u * 13u);   // 12 m at 0.1 m: every metre
  EXPECT_EQ(lines(2400, 0.05), 0u);       // 120 m: neither
}

// The pixel of a world point in a top view of `size` over the fixture's 10 x 5 map: the map is
// fitted with a 2 % margin and centred, north up.
std::array<int, 2> PixelOf(const Vec2& p, int w, int h) {
  const double scale = std::min(w / 10.0, h / 5.0) / 1.04;
  return {static_cast<int>(std::floor(0.5 * w + (p.x() - 5.0) * scale)),
          static_cast<int>(std::floor(0.5 * h - (p.y() - 2.5) * scale))};
}

Rgba At(const std::vector<std::uint8_t>& px, int w, std::array<int, 2> xy) {
  const std::size_t k = (static_cast<std::size_t>(xy[1]) * w + xy[0]) * 4;
  return Rgba{px[k], px[k + 1], px[k + 2], px[k + 3]};
}

TEST(Renderer, TopViewPutsEachThingWhereItIsTheRightWayUp) {
  Fixture f;
  Scene scene = BuildScene(f.input);
  scene.overlay.clear();
  const int w = 400, h = 240;
  Renderer renderer(w, h);
  EXPECT_FALSE(renderer.gl_renderer().empty());
  const std::vector<std::uint8_t> px = renderer.Draw(scene, ViewMode::kTop);
  EXPECT_EQ(At(px, w, PixelOf(Vec2(0.5, 4.5), w, h)), colours::kStatic);   // top-left cell
  EXPECT_EQ(At(px, w, PixelOf(Vec2(4.5, 1.5), w, h)), colours::kStatic);
  EXPECT_EQ(At(px, w, PixelOf(Vec2(5.5, 1.5), w, h)), colours::kStatic);
  EXPECT_EQ(At(px, w, PixelOf(Vec2(0.5, 0.5), w, h)), colours::kFloor);    // bottom-left: free
  EXPECT_EQ(At(px, w, PixelOf(Vec2(9.5, 4.5), w, h)), colours::kFloor);    // top-right: free
  EXPECT_EQ(At(px, w, PixelOf(Vec2(7.5, 1.4), w, h)), colours::kRobot);
  EXPECT_EQ(At(px, w, PixelOf(Vec2(2.5 + 0.35, 2.5), w, h)), colours::kGoal);  // the goal's ring
  EXPECT_EQ(At(px, w, PixelOf(Vec2(2.5, 2.5), w, h)), colours::kFloor);        // hollow
  // The top-left blocked cell is in the image's top-left quarter (rows are from the top).
  const auto top_left = PixelOf(Vec2(0.5, 4.5), w, h);
  EXPECT_LT(top_left[0], w / 2);
  EXPECT_LT(top_left[1], h / 2);
  // Same scene, same bytes.
  const std::vector<std::uint8_t> again = renderer.Draw(scene, ViewMode::kTop);
  EXPECT_EQ(EncodePng(px, w, h), EncodePng(again, w, h));
  EXPECT_EQ(renderer.Draw(scene, ViewMode::kChase).size(), px.size());
}

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class RenderCli : public testing_support::ScratchDirTest {};

TEST_F(RenderCli, SameSeedSamePngBytes) {
  const std::string scenario = kScenarios + "paper/fusion_unknown_obstacles.yaml";
  for (const char* name : {"a.png", "b.png"}) {
    const auto r = RunNavbed("run '" + scenario + "' --seed 3 --set sim.time_limit_s=4 --size 320x240 --snapshot '" +
                             (dir_ / name).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const std::string a = ReadAll(dir_ / "a.png"), b = ReadAll(dir_ / "b.png");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.substr(1, 3), "PNG");
}

TEST_F(RenderCli, ThreeSecondsAt30FpsIs90H264Frames) {
  const fs::path video = dir_ / "v.mp4";
  const auto r = RunNavbed("run '" + kScenarios + "paper/fusion_unknown_obstacles.yaml' --set sim.time_limit_s=3 "
                           "--size 320x240 --fps 30 --video '" + video.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(video));
  FILE* probe = popen(("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                       "stream=codec_name,pix_fmt,width,height,nb_read_frames -of csv=p=0 '" + video.string() + "'").c_str(), "r");
  ASSERT_NE(probe, nullptr);
  char line[256] = {0};
  ASSERT_NE(fgets(line, sizeof line, probe), nullptr);
  pclose(probe);
  char codec[32] = {0}, pix[32] = {0};
  int width = 0, height = 0, frames = 0;
  ASSERT_EQ(std::sscanf(line, "%31[^,],%d,%d,%31[^,],%d", codec, &width, &height, pix, &frames), 5) << line;
  EXPECT_STREQ(codec, "h264");
  EXPECT_STREQ(pix, "yuv420p");
  EXPECT_EQ(width, 320);
  EXPECT_EQ(height, 240);
  EXPECT_NEAR(frames, 90, 1);
  for (const auto& entry : fs::directory_iterator(dir_)) EXPECT_EQ(entry.path(), video) << "left behind";
}

TEST_F(RenderCli, OddSizeAndMissingFfmpegAreExit2WithNoFile) {
  const std::string scenario = kScenarios + "paper/fusion_unknown_obstacles.yaml";
  const fs::path video = dir_ / "v.mp4";
  const auto odd = RunNavbed("run '" + scenario + "' --size 321x240 --video '" + video.string() + "'");
  EXPECT_EQ(odd.exit_code, 2) << odd.output;
  EXPECT_NE(odd.output.find("--size: 321x240: width and height must be positive and even"), std::string::npos) << odd.output;
  const auto missing = RunNavbed("run '" + scenario + "' --video '" + video.string() + "'", "env PATH=" + dir_.string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("the ffmpeg program is not on PATH"), std::string::npos) << missing.output;
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace navbed::render
