// `navbed import` end to end: a Gazebo world becomes a scenario that loads with the world's
// shapes on its grid; a BARN world gets the challenge's rules and its reference length; bad
// input is one located line, exit 2, and no output file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/run_navbed.hpp"
#include "cli/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

using navbed::testing_support::RunNavbed;

const std::string kFixtures = std::string(NAVBED_SOURCE_DIR) + "/tests/map/fixtures/";

class ImportCli : public navbed::testing_support::ScratchDirTest {
 protected:
  std::string Read(const fs::path& p) const {
    std::ifstream in(p);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
};

TEST_F(ImportCli, SdfWorldBecomesAScenarioThatRuns) {
  const fs::path out = dir_ / "cut.yaml";
  const auto r =
      RunNavbed("import sdf '" + kFixtures +
                "barn_cut.world' --start -3,1,0 --goal -1,0.5 --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string yaml = Read(out);
  EXPECT_NE(yaml.find("centers_m: [[-0.075, 0.075], [-4.425, 9.525]]"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("- {center_m: [-1, 2], size_m: [0.6, 0.2], yaw_rad: 0.5}"),
            std::string::npos);
  EXPECT_EQ(RunNavbed("validate '" + out.string() + "'").exit_code, 0);
  const auto run = RunNavbed("run '" + out.string() + "' --require-arrival");
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

TEST_F(ImportCli, BarnWorldGetsTheChallengesRules) {
  const fs::path out = dir_ / "barn.yaml";
  const auto r = RunNavbed("import barn '" + kFixtures + "barn_cut.world' --path '" + kFixtures +
                           "barn_path_0.npy' --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string yaml = Read(out);
  for (const char* line : {"start: {x_m: -2, y_m: 3, yaw_rad: 1.5707963267948966}",
                           "goal: {x_m: -2, y_m: 13, tolerance_m: 1}", "  prior: none",
                           "time_limit_s: 100", "beams: 720"}) {
    EXPECT_NE(yaml.find(line), std::string::npos) << line << "\n" << yaml;
  }
  EXPECT_NE(yaml.find("benchmark: {reference_length_m: "), std::string::npos);
}

// Each bad input: exit 2, one line naming where and why, and no file left.
TEST_F(ImportCli, BadInputIsOneLineAndNoFile) {
  const fs::path bad_world = dir_ / "bad.world";
  std::ofstream(bad_world)
      << "<sdf><world>\n<model name='tree'><static>1</static><link name='l'>"
         "<collision name='c'><geometry><mesh/></geometry></collision></link></model>\n"
         "</world></sdf>\n";
  const fs::path out = dir_ / "out.yaml";
  const struct {
    std::string arguments, message;
  } cases[] = {
      {"import sdf '" + bad_world.string() + "' --start 0,0 --goal 1,1",
       "bad.world:2: model 'tree'.collision.geometry = <mesh>: cannot be imported"},
      {"import sdf '" + kFixtures + "barn_cut.world' --start 0,zero --goal 1,1",
       "--start = 0,zero: must be X,Y or X,Y,YAW"},
      {"import barn '" + kFixtures + "barn_cut.world' --path '" + kFixtures + "barn_cut.world'",
       "barn_cut.world: magic: not a NumPy .npy file"},
      {"import sdf '" + kFixtures + "barn_cut.world' --start -1,2 --goal -3,1",
       "out.yaml:14:14: start = (-1, 2): is inside an obstacle (cell 90, 60) (in the scenario it "
       "would write; nothing written)"},
  };
  for (const auto& c : cases) {
    const auto r = RunNavbed(c.arguments + " --out '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << c.arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.message << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  }
}

}  // namespace
