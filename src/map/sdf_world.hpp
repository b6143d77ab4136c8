#pragma once
/// Reads the static obstacles of a Gazebo world (SDF, as the BARN worlds are written) with
/// tinyxml2: every `<model>` of the `<world>` with `<static>` true, its links' collision
/// geometry as cylinders and boxes seen from above. A model's pose is the one under the
/// world's `<state>` when the file has one (Gazebo uses those), else the model's own `<pose>`;
/// links and collisions compose their `<pose>` on it. A ground plane (`<plane>` with normal
/// 0 0 1) is the floor and skipped.
///
/// What cannot be imported is an InputError naming the file, the element's line, the model and
/// the rule: a non-static model with collision geometry, `<include>` (only models written out),
/// nested models, geometry other than cylinder, box and the ground plane, a pose that tilts a
/// shape (roll or pitch), a pose relative to a named frame, a scaled model, a malformed number.

#include <string>
#include <string_view>
#include <vector>

#include "map/shapes.hpp"

namespace navbed::map {

struct SdfWorld {
  std::vector<Disc> cylinders;      ///< in file order
  std::vector<OrientedBox> boxes;   ///< in file order
  std::vector<std::string> models;  ///< the static models that gave shapes, in file order
};

SdfWorld ParseSdfWorld(std::string_view text, const std::string& path);
SdfWorld LoadSdfWorld(const std::string& path);

}  // namespace navbed::map
