#pragma once
/// `navbed import sdf WORLD.world --start X,Y[,YAW] --goal X,Y --out SCENARIO.yaml
/// [--resolution M] [--margin M] [--tolerance M]` and `navbed import barn WORLD.world --path
/// path_N.npy --out SCENARIO.yaml [--prior full|none] [--resolution M]`: a Gazebo world's
/// static cylinders and boxes as a scenario (scenario/world_import.hpp). The scenario is
/// validated by the same reader `navbed run` uses before anything is written, and written
/// whole (WriteFileAtomically), so bad input leaves no output; an --out that cannot be
/// written is refused first.

#include <string>

namespace navbed::cli {

struct ImportOptions {
  std::string kind;  ///< sdf or barn
  std::string world_file;
  std::string out;
  double resolution_m = 0.05;
  double margin_m = 1.0;
  std::string start;  ///< sdf: "X,Y[,YAW]"
  std::string goal;   ///< sdf: "X,Y"
  double tolerance_m = 0.3;
  std::string path_file;  ///< barn: the reference path (.npy)
  std::string prior = "none";
  std::string name;  ///< default: the world file's stem
};

int RunImport(const ImportOptions& options);

}  // namespace navbed::cli
