// The Gazebo importer's parts: the SDF reader against a fixture whose poses are written out
// by hand, the rasteriser against brute force, the .npy reader against hand-made bytes.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "map/npy.hpp"
#include "map/sdf_world.hpp"
#include "map/shapes.hpp"

namespace navbed::map {
namespace {

const std::string kFixtures = std::string(NAVBED_SOURCE_DIR) + "/tests/map/fixtures/";

// The fixture's shapes are where its <state> puts them (the definitions' poses are decoys),
// a link's offset turns with its model, the box keeps its own pose and yaw, and the ground
// plane gives nothing.
TEST(SdfWorld, ReadsTheFixturesShapesWhereStatePutsThem) {
  const SdfWorld world = LoadSdfWorld(kFixtures + "barn_cut.world");
  ASSERT_EQ(world.cylinders.size(), 3u);
  ASSERT_EQ(world.boxes.size(), 1u);
  EXPECT_EQ(world.models, (std::vector<std::string>{"unit_cylinder_0", "unit_cylinder_1",
                                                    "unit_cylinder_2", "crate"}));
  const auto expect_disc = [](const Disc& d, double x, double y, double r) {
    EXPECT_NEAR(d.center_m.x(), x, 1e-12);
    EXPECT_NEAR(d.center_m.y(), y, 1e-12);
    EXPECT_EQ(d.radius_m, r);
  };
  expect_disc(world.cylinders[0], -0.075, 0.075, 0.075);
  expect_disc(world.cylinders[1], -4.425, 9.525, 0.075);
  expect_disc(world.cylinders[2], -2.0, 1.5, 0.1);  // (0.5, 0) turned by pi/2 from (-2, 1)
  const OrientedBox& box = world.boxes[0];
  EXPECT_EQ(box.center_m, Vec2(-1.0, 2.0));
  EXPECT_EQ(box.half_size_m, Vec2(0.3, 0.1));
  EXPECT_EQ(box.yaw_rad, 0.5);
}

std::string WorldWith(const std::string& model) {
  return "<sdf version='1.6'>\n<world name='w'>\n" + model + "</world>\n</sdf>\n";
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseSdfWorld(text, "w.world");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// What cannot be imported is one line naming the file, the line, the model and the rule.
TEST(SdfWorld, RefusesWhatItCannotImportWithALocatedReason) {
  const std::string cylinder =
      "<geometry><cylinder><radius>0.1</radius><length>1</length></cylinder></geometry>";
  EXPECT_EQ(
      ErrorOf(WorldWith(
          "<model name='m'><static>1</static><link name='l'>\n<collision name='c'>\n"
          "<geometry><mesh><uri>x.dae</uri></mesh></geometry></collision></link></model>\n")),
      "w.world:5: model 'm'.collision.geometry = <mesh>: cannot be imported (cylinder, box and "
      "the ground plane only)");
  EXPECT_EQ(ErrorOf(WorldWith("<model name='m'>\n<link name='l'><collision name='c'>" + cylinder +
                              "</collision></link></model>\n")),
            "w.world:3: model 'm': only static models can be imported (<static>1</static>)");
  EXPECT_EQ(ErrorOf(WorldWith("<include><uri>model://pine</uri></include>\n")),
            "w.world:3: world.include: <include> cannot be imported (only models written out in "
            "the world)");
  EXPECT_EQ(ErrorOf(WorldWith(
                "<model name='m'><static>1</static>\n<pose>0 0 0 0.3 0 0</pose><link name='l'>"
                "<collision name='c'>" +
                cylinder + "</collision></link></model>\n")),
            "w.world:4: model 'm'.pose = 0 0 0 0.3 0 0: roll and pitch must be 0 (only upright "
            "shapes are imported)");
  EXPECT_EQ(ErrorOf(WorldWith(
                "<model name='m'><static>1</static>\n<pose>0 0 zero 0 0 0</pose></model>\n")),
            "w.world:4: model 'm'.pose = 0 0 zero 0 0 0: must be 6 finite numbers");
  EXPECT_EQ(ErrorOf("<sdf><world>\n<model name='m'>\n</world></sdf>"),
            "w.world:2: not well-formed XML: XML_ERROR_MISMATCHED_ELEMENT");  // <model> unclosed
  EXPECT_EQ(ErrorOf("<world/>"), "w.world:1: sdf: the root element must be <sdf>");
}

// A square meets the open disc when the disc's centre is inside it or one of its four edges
// passes closer than the radius: written from the edges, independently of the clamp.
bool BruteSquareMeetsDisc(const Vec2& lo, const Vec2& hi, const Disc& d) {
  if (d.center_m.x() > lo.x() && d.center_m.x() < hi.x() && d.center_m.y() > lo.y() &&
      d.center_m.y() < hi.y())
    return true;
  const Vec2 corners[] = {lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())};
  for (int k = 0; k < 4; ++k) {
    const Vec2 a = corners[k], b = corners[(k + 1) % 4];
    const double t = std::clamp((d.center_m - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    if ((a + t * (b - a) - d.center_m).norm() < d.radius_m - kRasterToleranceM) return true;
  }
  return false;
}

/// The overlap area of the square [lo, hi] and a convex polygon, by clipping the polygon to
/// the square's four half-planes (Sutherland-Hodgman) and the shoelace formula.
double OverlapArea(const Vec2& lo, const Vec2& hi, std::vector<Vec2> poly) {
  const auto clip = [&](auto inside, auto cross) {
    std::vector<Vec2> out;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Vec2 p = poly[k], q = poly[(k + 1) % poly.size()];
      if (inside(p)) out.push_back(p);
      if (inside(p) != inside(q)) out.push_back(cross(p, q));
    }
    poly = out;
  };
  for (int axis = 0; axis < 2; ++axis) {
    for (double bound : {lo[axis], hi[axis]}) {
      const bool keep_above = bound == lo[axis];
      clip([&](const Vec2& p) { return keep_above ? p[axis] >= bound : p[axis] <= bound; },
           [&](const Vec2& p, const Vec2& q) {
             return p + (bound - p[axis]) / (q[axis] - p[axis]) * (q - p);
           });
    }
  }
  double area = 0.0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    area += poly[k].x() * poly[(k + 1) % poly.size()].y() -
            poly[(k + 1) % poly.size()].x() * poly[k].y();
  }
  return 0.5 * std::abs(area);
}

// On random discs and boxes over a 0.05 m grid, every cell's verdict equals the brute force's:
// the edge-distance test for discs, the clipped overlap area for boxes.
TEST(Rasterize, EqualsBruteForce) {
  Rng rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    OccupancyGrid grid(40, 40, 0.05, Vec2(-1.0, -1.0));
    OccupancyGrid boxes = grid;
    const Vec2 c(rng.Uniform(-0.9, 0.9), rng.Uniform(-0.9, 0.9));
    const Disc disc{c, rng.Uniform(0.01, 0.4)};
    const OrientedBox box{c, Vec2(rng.Uniform(0.01, 0.3), rng.Uniform(0.01, 0.3)),
                          rng.Uniform(-3.2, 3.2)};
    Rasterize(grid, disc);
    Rasterize(boxes, box);
    const Vec2 u(std::cos(box.yaw_rad), std::sin(box.yaw_rad)), v(-u.y(), u.x());
    const Vec2 a = box.half_size_m.x() * u, b = box.half_size_m.y() * v;
    const std::vector<Vec2> corners{c - a - b, c + a - b, c + a + b, c - a + b};
    for (std::size_t k = 0; k < grid.cell_count(); ++k) {
      const Cell cell = grid.CellAt(k);
      const Vec2 lo = grid.origin_m() + 0.05 * Vec2(cell.i, cell.j), hi = lo + Vec2(0.05, 0.05);
      ASSERT_EQ(grid.IsBlocked(cell), BruteSquareMeetsDisc(lo, hi, disc)) << trial << " " << k;
      ASSERT_EQ(boxes.IsBlocked(cell), OverlapArea(lo, hi, corners) > 1e-12) << trial << " " << k;
    }
  }
}

// A BARN cylinder (r 0.075 at (-0.075, 0.075)) on 0.05 m cells aligned with its extreme
// points: its bounding square's 3 x 3 cells are all met (a corner cell's nearest point is
// 0.025 sqrt(2) = 0.035 m from the centre), the cells beyond its extreme points are only
// touched along an edge and stay free.
TEST(Rasterize, ABarnCylinderTouchingCellEdgesBlocksOnlyWhatItOverlaps) {
  OccupancyGrid grid(10, 10, 0.05, Vec2(-0.25, -0.1));
  EXPECT_EQ(Rasterize(grid, Disc{Vec2(-0.075, 0.075), 0.075}), 9u);
  // Corner cells: nearest point (0.025, 0.025) from the centre, 0.035 < 0.075: met; the cells
  // beyond the extreme points (x = -0.15 or 0, y = 0 or 0.15) are only touched.
  EXPECT_EQ(grid.BlockedCount(), 9u);
  EXPECT_TRUE(grid.IsBlocked(*grid.CellContaining(Vec2(-0.14, 0.01))));
  EXPECT_FALSE(grid.IsBlocked(*grid.CellContaining(Vec2(0.01, 0.075))));
  EXPECT_FALSE(grid.IsBlocked(*grid.CellContaining(Vec2(-0.075, 0.16))));
}

/// A version-1.0 .npy file of int64 values with `shape_text` ("(2, 2)").
std::string Npy(const std::string& shape_text, const std::vector<std::int64_t>& values,
                const std::string& descr = "<i8") {
  std::string header =
      "{'descr': '" + descr + "', 'fortran_order': False, 'shape': " + shape_text + ", }";
  header.resize(((header.size() + 11) / 64 + 1) * 64 - 11, ' ');
  header += '\n';
  std::string bytes = std::string("\x93NUMPY\x01\x00", 8);
  bytes += static_cast<char>(header.size() & 0xff);
  bytes += static_cast<char>(header.size() >> 8);
  bytes += header;
  for (std::int64_t v : values) {
    for (int k = 0; k < 8; ++k)
      bytes += static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * k)) & 0xff);
  }
  return bytes;
}

TEST(Npy, ReadsInt64MatricesAndRefusesOthers) {
  const Int64Matrix m = ParseNpyInt64Matrix(Npy("(2, 2)", {26, 0, -3, 1ll << 40}), "p.npy");
  EXPECT_EQ(m.rows, 2);
  EXPECT_EQ(m.cols, 2);
  EXPECT_EQ(m.values, (std::vector<std::int64_t>{26, 0, -3, 1ll << 40}));
  const auto error = [](const std::string& bytes) {
    try {
      ParseNpyInt64Matrix(bytes, "p.npy");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(Npy("(2, 2)", {1, 2, 3, 4}, "<f8")),
            "p.npy: header.descr = '<f8': must be '<i8' (little-endian int64)");
  EXPECT_EQ(error(Npy("(3,)", {1, 2, 3})), "p.npy: header.shape = (3,): must be 2-D (rows, cols)");
  EXPECT_EQ(error(Npy("(2, 2)", {1, 2, 3})),
            "p.npy: data = 24 bytes: must be exactly rows x cols x 8 bytes (32)");
  EXPECT_EQ(error("PK\x03\x04 not numpy"),
            "p.npy: magic: not a NumPy .npy file (it must start with \\x93NUMPY)");
  EXPECT_EQ(error(Npy("(99999999999999999999999, 2)", {})),
            "p.npy: header.shape = (99999999999999999999999, 2): is too large (at most 2^32 per "
            "dimension)");
}

// The shipped reference path reads as NumPy wrote it: 43 cells, first (26, 0), last (18, 29).
TEST(Npy, ReadsTheBarnReferencePath) {
  const Int64Matrix path = LoadNpyInt64Matrix(kFixtures + "barn_path_0.npy");
  ASSERT_EQ(path.rows, 43);
  ASSERT_EQ(path.cols, 2);
  EXPECT_EQ(path.at(0, 0), 26);
  EXPECT_EQ(path.at(0, 1), 0);
  EXPECT_EQ(path.at(42, 0), 18);
  EXPECT_EQ(path.at(42, 1), 29);
}

}  // namespace
}  // namespace navbed::map
