#include "map/sdf_world.hpp"

#include <tinyxml2.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/file_io.hpp"

namespace navbed::map {
namespace {

using tinyxml2::XMLElement;

/// x y z roll pitch yaw.
using Pose6 = std::array<double, 6>;

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {}

  [[noreturn]] void Fail(const XMLElement* at, const std::string& field, const std::string& value,
                         const std::string& rule) const {
    throw InputError(
        Problem{SourceLocation{path_, at ? at->GetLineNum() : 0, 0}, field, value, rule});
  }

  /// `count` numbers from the element's text.
  std::vector<double> Numbers(const XMLElement* e, std::size_t count,
                              const std::string& field) const {
    const char* text = e->GetText() ? e->GetText() : "";
    std::istringstream in(text);
    std::vector<double> values;
    std::string word;
    while (in >> word) {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0' || !std::isfinite(v))
        Fail(e, field, text, "must be " + std::to_string(count) + " finite numbers");
      values.push_back(v);
    }
    if (values.size() != count)
      Fail(e, field, text, "must be " + std::to_string(count) + " numbers");
    return values;
  }

  /// The `<pose>` child of `parent` (zero when absent), upright and in the parent's frame.
  Pose6 PoseOf(const XMLElement* parent, const std::string& field) const {
    Pose6 pose{};
    const XMLElement* e = parent->FirstChildElement("pose");
    if (!e) return pose;
    for (const char* attr : {"frame", "relative_to"}) {
      const char* frame = e->Attribute(attr);
      if (frame && *frame)
        Fail(e, field + ".pose", frame, "a pose relative to a named frame cannot be imported");
    }
    const std::vector<double> v = Numbers(e, 6, field + ".pose");
    for (int k = 0; k < 6; ++k) pose[k] = v[k];
    if (std::abs(pose[3]) > 1e-9 || std::abs(pose[4]) > 1e-9)
      Fail(e, field + ".pose", e->GetText(),
           "roll and pitch must be 0 (only upright shapes are imported)");
    return pose;
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// `outer` then `inner` (inner given in outer's frame), both upright.
Pose6 Compose(const Pose6& outer, const Pose6& inner) {
  const double c = std::cos(outer[5]), s = std::sin(outer[5]);
  return {outer[0] + c * inner[0] - s * inner[1],
          outer[1] + s * inner[0] + c * inner[1],
          outer[2] + inner[2],
          0.0,
          0.0,
          outer[5] + inner[5]};
}

bool IsTrue(const XMLElement* e) {
  if (!e || !e->GetText()) return false;
  const std::string t = e->GetText();
  return t == "1" || t == "true";
}

/// The model poses under the world's <state>, by model name.
std::map<std::string, const XMLElement*> StateModels(const XMLElement* world) {
  std::map<std::string, const XMLElement*> models;
  const XMLElement* state = world->FirstChildElement("state");
  if (!state) return models;
  for (const XMLElement* m = state->FirstChildElement("model"); m;
       m = m->NextSiblingElement("model")) {
    if (const char* name = m->Attribute("name")) models[name] = m;
  }
  return models;
}

void ReadGeometry(const Reader& reader, const XMLElement* geometry, const Pose6& pose,
                  const std::string& field, SdfWorld& out, bool& gave) {
  const XMLElement* shape = geometry->FirstChildElement();
  if (!shape) reader.Fail(geometry, field, "", "empty <geometry>");
  const std::string kind = shape->Name();
  const Vec2 at(pose[0], pose[1]);
  if (kind == "cylinder") {
    const XMLElement* r = shape->FirstChildElement("radius");
    if (!r) reader.Fail(shape, field + ".cylinder.radius", "", "is required");
    const double radius = reader.Numbers(r, 1, field + ".cylinder.radius")[0];
    if (!(radius > 0.0)) reader.Fail(r, field + ".cylinder.radius", r->GetText(), "must be > 0");
    out.cylinders.push_back(Disc{at, radius});
    gave = true;
  } else if (kind == "box") {
    const XMLElement* size = shape->FirstChildElement("size");
    if (!size) reader.Fail(shape, field + ".box.size", "", "is required");
    const std::vector<double> s = reader.Numbers(size, 3, field + ".box.size");
    if (!(s[0] > 0.0 && s[1] > 0.0))
      reader.Fail(size, field + ".box.size", size->GetText(), "must be > 0");
    out.boxes.push_back(OrientedBox{at, Vec2(0.5 * s[0], 0.5 * s[1]), pose[5]});
    gave = true;
  } else if (kind == "plane") {
    const XMLElement* normal = shape->FirstChildElement("normal");
    const std::vector<double> n =
        normal ? reader.Numbers(normal, 3, field + ".plane.normal") : std::vector<double>{0, 0, 1};
    if (n[0] != 0.0 || n[1] != 0.0 || !(n[2] > 0.0))
      reader.Fail(shape, field + ".plane.normal", normal ? normal->GetText() : "",
                  "only the ground plane (normal 0 0 1) is imported");
  } else {
    reader.Fail(shape, field, "<" + kind + ">",
                "cannot be imported (cylinder, box and the ground plane only)");
  }
}

void ReadModel(const Reader& reader, const XMLElement* model, const XMLElement* state,
               SdfWorld& out) {
  const std::string name = model->Attribute("name") ? model->Attribute("name") : "";
  const std::string field = "model '" + name + "'";
  if (model->FirstChildElement("model") || model->FirstChildElement("include"))
    reader.Fail(model, field, "", "nested models cannot be imported");
  if (state) {
    if (const XMLElement* scale = state->FirstChildElement("scale")) {
      const std::vector<double> s = reader.Numbers(scale, 3, field + ".scale");
      if (s[0] != 1.0 || s[1] != 1.0 || s[2] != 1.0)
        reader.Fail(scale, field + ".scale", scale->GetText(), "a scaled model cannot be imported");
    }
  }
  const Pose6 model_pose = reader.PoseOf(state ? state : model, field);
  const bool is_static = IsTrue(model->FirstChildElement("static"));
  bool gave = false;
  for (const XMLElement* link = model->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const Pose6 link_pose = Compose(model_pose, reader.PoseOf(link, field + ".link"));
    for (const XMLElement* c = link->FirstChildElement("collision"); c;
         c = c->NextSiblingElement("collision")) {
      const XMLElement* geometry = c->FirstChildElement("geometry");
      if (!geometry) continue;
      if (!is_static)
        reader.Fail(model, field, "", "only static models can be imported (<static>1</static>)");
      ReadGeometry(reader, geometry, Compose(link_pose, reader.PoseOf(c, field + ".collision")),
                   field + ".collision.geometry", out, gave);
    }
  }
  if (gave) out.models.push_back(name);
}

}  // namespace

SdfWorld ParseSdfWorld(std::string_view text, const std::string& path) {
  const Reader reader(path);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError(Problem{SourceLocation{path, doc.ErrorLineNum(), 0}, "", "",
                             std::string("not well-formed XML: ") + doc.ErrorName()});
  }
  const XMLElement* sdf = doc.RootElement();
  if (!sdf || std::string(sdf->Name()) != "sdf")
    reader.Fail(sdf, "sdf", "", "the root element must be <sdf>");
  const XMLElement* world = sdf->FirstChildElement("world");
  if (!world) reader.Fail(sdf, "sdf.world", "", "is required");
  if (const XMLElement* include = world->FirstChildElement("include"))
    reader.Fail(include, "world.include", "",
                "<include> cannot be imported (only models written out in the world)");
  const auto state = StateModels(world);
  SdfWorld out;
  for (const XMLElement* model = world->FirstChildElement("model"); model;
       model = model->NextSiblingElement("model")) {
    const char* name = model->Attribute("name");
    const auto found = name ? state.find(name) : state.end();
    ReadModel(reader, model, found == state.end() ? nullptr : found->second, out);
  }
  return out;
}

SdfWorld LoadSdfWorld(const std::string& path) {
  return ParseSdfWorld(ReadFileOrThrow(path), path);
}

}  // namespace navbed::map
