#include "render/renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/angles.hpp"
#include "core/error.hpp"
#include "render/font.hpp"

namespace navbed::render {
namespace {

// OSMesa is loaded (dlopen, by its soname) when the first Renderer is made, not linked: linked,
// it and the LLVM behind it cost every navbed process about 14 ms of start-up, rendering or
// not (an empty program starts in 0.8 ms, linked with OSMesa in 14.8 ms; navbed's paper
// episode takes about 45 ms). The library stays loaded for the rest of the process. Only
// these functions are called, each through the table (calling one directly would not link).
struct GlApi {
  decltype(&::OSMesaCreateContextExt) OSMesaCreateContextExt = nullptr;
  decltype(&::OSMesaDestroyContext) OSMesaDestroyContext = nullptr;
  decltype(&::OSMesaMakeCurrent) OSMesaMakeCurrent = nullptr;
  decltype(&::OSMesaPixelStore) OSMesaPixelStore = nullptr;
  decltype(&::glBegin) glBegin = nullptr;
  decltype(&::glBlendFunc) glBlendFunc = nullptr;
  decltype(&::glClear) glClear = nullptr;
  decltype(&::glClearColor) glClearColor = nullptr;
  decltype(&::glColor4ub) glColor4ub = nullptr;
  decltype(&::glDepthFunc) glDepthFunc = nullptr;
  decltype(&::glDisable) glDisable = nullptr;
  decltype(&::glEnable) glEnable = nullptr;
  decltype(&::glEnd) glEnd = nullptr;
  decltype(&::glFinish) glFinish = nullptr;
  decltype(&::glGetString) glGetString = nullptr;
  decltype(&::glLineStipple) glLineStipple = nullptr;
  decltype(&::glLineWidth) glLineWidth = nullptr;
  decltype(&::glLoadIdentity) glLoadIdentity = nullptr;
  decltype(&::glLoadMatrixd) glLoadMatrixd = nullptr;
  decltype(&::glMatrixMode) glMatrixMode = nullptr;
  decltype(&::glOrtho) glOrtho = nullptr;
  decltype(&::glVertex2i) glVertex2i = nullptr;
  decltype(&::glVertex3d) glVertex3d = nullptr;
  decltype(&::glViewport) glViewport = nullptr;
};

template <typename Function>
void Bind(void* library, const char* name, Function& function) {
  void* symbol = dlsym(library, name);
  if (!symbol) {
    throw InputError(Problem{SourceLocation{NAVBED_OSMESA_SONAME, 0, 0}, "", "",
                             std::string("has no function ") + name});
  }
  function = reinterpret_cast<Function>(symbol);
}

GlApi LoadGl() {
  void* library = dlopen(NAVBED_OSMESA_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (!library) {
    const char* why = dlerror();
    throw InputError(
        Problem{SourceLocation{NAVBED_OSMESA_SONAME, 0, 0}, "", "",
                std::string("cannot be loaded for rendering: ") + (why ? why : "unknown error")});
  }
  GlApi api;
  Bind(library, "OSMesaCreateContextExt", api.OSMesaCreateContextExt);
  Bind(library, "OSMesaDestroyContext", api.OSMesaDestroyContext);
  Bind(library, "OSMesaMakeCurrent", api.OSMesaMakeCurrent);
  Bind(library, "OSMesaPixelStore", api.OSMesaPixelStore);
  Bind(library, "glBegin", api.glBegin);
  Bind(library, "glBlendFunc", api.glBlendFunc);
  Bind(library, "glClear", api.glClear);
  Bind(library, "glClearColor", api.glClearColor);
  Bind(library, "glColor4ub", api.glColor4ub);
  Bind(library, "glDepthFunc", api.glDepthFunc);
  Bind(library, "glDisable", api.glDisable);
  Bind(library, "glEnable", api.glEnable);
  Bind(library, "glEnd", api.glEnd);
  Bind(library, "glFinish", api.glFinish);
  Bind(library, "glGetString", api.glGetString);
  Bind(library, "glLineStipple", api.glLineStipple);
  Bind(library, "glLineWidth", api.glLineWidth);
  Bind(library, "glLoadIdentity", api.glLoadIdentity);
  Bind(library, "glLoadMatrixd", api.glLoadMatrixd);
  Bind(library, "glMatrixMode", api.glMatrixMode);
  Bind(library, "glOrtho", api.glOrtho);
  Bind(library, "glVertex2i", api.glVertex2i);
  Bind(library, "glVertex3d", api.glVertex3d);
  Bind(library, "glViewport", api.glViewport);
  return api;
}

/// The table, loaded by the first call (a failed load throws, and the next call tries again).
const GlApi& Gl() {
  static const GlApi api = LoadGl();
  return api;
}

/// Drawing order (back to front) by what an item shows.
int LayerOf(Kind kind) {
  switch (kind) {
    case Kind::kGridLine: return 0;
    case Kind::kBorder: return 1;
    case Kind::kStatic: return 1;
    case Kind::kUnknownSensed: return 2;
    case Kind::kUnknownHidden: return 2;
    case Kind::kWindow: return 3;
    case Kind::kBeam: return 4;
    case Kind::kGlobalPath: return 5;
    case Kind::kCandidate: return 6;
    case Kind::kExecuted: return 7;
    case Kind::kChosen: return 8;
    case Kind::kPredicted:
      return 9;
    case Kind::kMoving:
      return 10;
    case Kind::kAgent:
      return 10;
    case Kind::kVelocity:
      return 11;
    case Kind::kTrack:
      return 12;
    case Kind::kHit:
      return 13;
    case Kind::kKeyPoint:
      return 14;
    case Kind::kStart:
      return 15;
    case Kind::kGoal:
      return 15;
    case Kind::kRobot:
      return 16;
    case Kind::kRobotHeading:
      return 17;
  }
  return 0;
}
constexpr int kLayers = 18;

void Colour(const Rgba& c, double shade = 1.0) {
  Gl().glColor4ub(static_cast<GLubyte>(std::lround(c.r * shade)),
                  static_cast<GLubyte>(std::lround(c.g * shade)),
                  static_cast<GLubyte>(std::lround(c.b * shade)), c.a);
}

/// Column-major 4x4 matrices for glLoadMatrixd.
using Matrix = std::array<double, 16>;

Matrix Perspective(double fov_y_rad, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(0.5 * fov_y_rad);
  Matrix m{};
  m[0] = f / aspect;
  m[5] = f;
  m[10] = (far + near) / (near - far);
  m[11] = -1.0;
  m[14] = 2.0 * far * near / (near - far);
  return m;
}

Matrix LookAt(const std::array<double, 3>& eye, const std::array<double, 3>& at) {
  std::array<double, 3> f{at[0] - eye[0], at[1] - eye[1], at[2] - eye[2]};
  const double fn = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  for (double& v : f) v /= fn;
  const std::array<double, 3> up{0, 0, 1};
  std::array<double, 3> s{f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]};
  const double sn = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  for (double& v : s) v /= sn;
  const std::array<double, 3> u{s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]};
  Matrix m{};
  m[0] = s[0], m[4] = s[1], m[8] = s[2];
  m[1] = u[0], m[5] = u[1], m[9] = u[2];
  m[2] = -f[0], m[6] = -f[1], m[10] = -f[2];
  m[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
  m[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
  m[14] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2];
  m[15] = 1.0;
  return m;
}

// Flat shading from a fixed sun: a face's colour is scaled by 0.55 + 0.45 max(0, n . sun).
double Shade(double nx, double ny, double nz) {
  const double sx = 0.4, sy = 0.3, sz = 0.87;  // unit length
  return 0.55 + 0.45 * std::max(0.0, nx * sx + ny * sy + nz * sz);
}

std::array<Vec2, 4> Corners(const Box& b) {
  const Vec2 ax(std::cos(b.yaw_rad), std::sin(b.yaw_rad)), ay(-ax.y(), ax.x());
  const Vec2 hx = b.half_extents_m.x() * ax, hy = b.half_extents_m.y() * ay;
  return {b.centre_m - hx - hy, b.centre_m + hx - hy, b.centre_m + hx + hy, b.centre_m - hx + hy};
}

std::vector<Vec2> CircleRim(const Vec2& c, double r, int segments) {
  std::vector<Vec2> rim;
  for (int k = 0; k <= segments; ++k) {
    const double a = 2.0 * kPi * k / segments;
    rim.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  return rim;
}

// A prism over `rim` (closed: first == last) from z = 0 to `height`, lit per face.
/// A line strip through `points` at height z.
void Strip(const std::vector<Vec2>& points, const Rgba& c, double width_px, double z) {
  Colour(c);
  Gl().glLineWidth(static_cast<GLfloat>(width_px));
  Gl().glBegin(GL_LINE_STRIP);
  for (const Vec2& p : points) Gl().glVertex3d(p.x(), p.y(), z);
  Gl().glEnd();
}

/// A filled fan from `centre` over `rim` at height z.
void FilledFan(const Vec2& centre, const std::vector<Vec2>& rim, const Rgba& c, double z) {
  Colour(c);
  Gl().glBegin(GL_TRIANGLE_FAN);
  Gl().glVertex3d(centre.x(), centre.y(), z);
  for (const Vec2& p : rim) Gl().glVertex3d(p.x(), p.y(), z);
  Gl().glEnd();
}

void Prism(const std::vector<Vec2>& rim, double height, const Rgba& c) {
  Gl().glBegin(GL_QUADS);
  for (std::size_t k = 0; k + 1 < rim.size(); ++k) {
    const Vec2 e = rim[k + 1] - rim[k];
    const double n = e.norm();
    if (n <= 0) continue;
    Colour(c, Shade(e.y() / n, -e.x() / n, 0.0));
    Gl().glVertex3d(rim[k].x(), rim[k].y(), 0.0);
    Gl().glVertex3d(rim[k + 1].x(), rim[k + 1].y(), 0.0);
    Gl().glVertex3d(rim[k + 1].x(), rim[k + 1].y(), height);
    Gl().glVertex3d(rim[k].x(), rim[k].y(), height);
  }
  Gl().glEnd();
  Colour(c, Shade(0, 0, 1));
  Gl().glBegin(GL_POLYGON);
  for (std::size_t k = 0; k + 1 < rim.size(); ++k) Gl().glVertex3d(rim[k].x(), rim[k].y(), height);
  Gl().glEnd();
}

/// The chase camera behind the robot, the floor drawn; metres per pixel for the discs' detail.
double SetUpChaseView(const Scene& scene, int width, int height) {
  const Matrix projection = Perspective(60.0 * kPi / 180.0, double(width) / height, 0.1, 500.0);
  Gl().glMatrixMode(GL_PROJECTION);
  Gl().glLoadMatrixd(projection.data());
  const Vec2 f(std::cos(scene.robot.yaw_rad), std::sin(scene.robot.yaw_rad));
  const Vec2 eye = scene.robot.p_m - 4.0 * f, at = scene.robot.p_m + 2.5 * f;
  const Matrix look = LookAt({eye.x(), eye.y(), 3.0}, {at.x(), at.y(), 0.0});
  Gl().glMatrixMode(GL_MODELVIEW);
  Gl().glLoadMatrixd(look.data());
  Gl().glEnable(GL_DEPTH_TEST);
  Gl().glDepthFunc(GL_LEQUAL);
  // The floor: the map's extent, white, with the background beyond it pale grey.
  Gl().glClearColor(0.85f, 0.87f, 0.9f, 1.0f);
  Gl().glClear(GL_COLOR_BUFFER_BIT);
  Colour(colours::kFloor);
  Gl().glBegin(GL_QUADS);
  Gl().glVertex3d(scene.world_lo_m.x(), scene.world_lo_m.y(), 0);
  Gl().glVertex3d(scene.world_hi_m.x(), scene.world_lo_m.y(), 0);
  Gl().glVertex3d(scene.world_hi_m.x(), scene.world_hi_m.y(), 0);
  Gl().glVertex3d(scene.world_lo_m.x(), scene.world_hi_m.y(), 0);
  Gl().glEnd();
  return 0.01;
}

/// The top view fitting the map; metres per pixel.
double SetUpTopView(const Scene& scene, int width, int height) {
  // Fit the map with a 2 % margin, keeping its aspect.
  const Vec2 size = scene.world_hi_m - scene.world_lo_m;
  const double scale = std::min(width / size.x(), height / size.y()) / 1.04;
  const Vec2 centre = 0.5 * (scene.world_lo_m + scene.world_hi_m);
  const double half_w = 0.5 * width / scale, half_h = 0.5 * height / scale;
  Gl().glMatrixMode(GL_PROJECTION);
  Gl().glOrtho(centre.x() - half_w, centre.x() + half_w, centre.y() - half_h, centre.y() + half_h,
               -10, 10);
  Gl().glMatrixMode(GL_MODELVIEW);
  Gl().glDisable(GL_DEPTH_TEST);
  return 1.0 / scale;
}

/// The items of one layer. Ground items are drawn at a small height per layer so that the
/// chase view's depth test keeps their order; lines are never thinner than a pixel.
void DrawLayer(const Scene& scene, int layer, bool chase, double metres_per_pixel) {
  const auto ground = [chase](Kind kind) { return chase ? 0.002 * (1 + LayerOf(kind)) : 0.0; };
  for (const Box& b : scene.boxes) {
    if (LayerOf(b.kind) != layer) continue;
    const auto c = Corners(b);
    std::vector<Vec2> rim(c.begin(), c.end());
    rim.push_back(c[0]);
    if (b.outline) {
      Strip(rim, b.colour, 2.0, ground(b.kind));
    } else if (chase && b.height_m > 0) {
      Prism(rim, b.height_m, b.kind == Kind::kStatic ? colours::kStaticChase : b.colour);
    } else {
      Colour(b.colour);
      Gl().glBegin(GL_QUADS);
      for (int k = 0; k < 4; ++k) Gl().glVertex3d(c[k].x(), c[k].y(), ground(b.kind));
      Gl().glEnd();
    }
  }
  for (const Line& l : scene.lines) {
    if (LayerOf(l.kind) != layer || l.points_m.size() < 2) continue;
    if (l.dashed) {
      Gl().glEnable(GL_LINE_STIPPLE);
      Gl().glLineStipple(3, 0x0F0F);
    }
    Strip(l.points_m, l.colour, std::max(1.0, l.width_px), ground(l.kind));
    if (l.dashed) Gl().glDisable(GL_LINE_STIPPLE);
  }
  for (const Disc& d : scene.discs) {
    if (LayerOf(d.kind) != layer) continue;
    const int segments = std::clamp(static_cast<int>(d.radius_m / metres_per_pixel), 8, 48);
    const std::vector<Vec2> rim = CircleRim(d.centre_m, d.radius_m, segments);
    if (d.outline) {
      Strip(rim, d.colour, d.kind == Kind::kPredicted ? 1.5 : 3.0, ground(d.kind));
    } else if (chase && d.height_m > 0) {
      Prism(rim, d.height_m, d.colour);
    } else {
      FilledFan(d.centre_m, rim, d.colour, ground(d.kind));
    }
  }
  for (const Fan& f : scene.fans) {
    if (LayerOf(f.kind) != layer) continue;
    FilledFan(f.centre_m, f.rim_m, f.colour, ground(f.kind));
  }
}

/// The text overlay: pixel coordinates from the top-left, each font pixel a dot x dot square.
void DrawOverlay(const std::vector<std::string>& overlay, int width, int height) {
  Gl().glDisable(GL_DEPTH_TEST);
  Gl().glMatrixMode(GL_PROJECTION);
  Gl().glLoadIdentity();
  Gl().glOrtho(0, width, height, 0, -1, 1);
  Gl().glMatrixMode(GL_MODELVIEW);
  Gl().glLoadIdentity();
  const int dot = std::max(1, height / 360);
  int y0 = 3 * dot;
  for (const std::string& text : overlay) {
    const int w = static_cast<int>(text.size()) * (kGlyphWidth + 1) * dot + 4 * dot;
    Gl().glColor4ub(255, 255, 255, 200);
    Gl().glBegin(GL_QUADS);
    Gl().glVertex2i(dot, y0 - 2 * dot);
    Gl().glVertex2i(dot + w, y0 - 2 * dot);
    Gl().glVertex2i(dot + w, y0 + (kGlyphHeight + 2) * dot);
    Gl().glVertex2i(dot, y0 + (kGlyphHeight + 2) * dot);
    Gl().glEnd();
    Colour(colours::kText);
    Gl().glBegin(GL_QUADS);
    int x0 = 3 * dot;
    for (char ch : text) {
      const auto& rows = Glyph(ch);
      for (int r = 0; r < kGlyphHeight; ++r) {
        for (int col = 0; col < kGlyphWidth; ++col) {
          if (!(rows[static_cast<std::size_t>(r)] >> (kGlyphWidth - 1 - col) & 1)) continue;
          const int x = x0 + col * dot, y = y0 + r * dot;
          Gl().glVertex2i(x, y);
          Gl().glVertex2i(x + dot, y);
          Gl().glVertex2i(x + dot, y + dot);
          Gl().glVertex2i(x, y + dot);
        }
      }
      x0 += (kGlyphWidth + 1) * dot;
    }
    Gl().glEnd();
    y0 += (kGlyphHeight + 5) * dot;
  }
}

}  // namespace

ViewMode ParseViewMode(const std::string& text, const std::string& flag) {
  if (text == "top") return ViewMode::kTop;
  if (text == "chase") return ViewMode::kChase;
  throw InputError(Problem{SourceLocation{flag, 0, 0}, "", text, "must be top or chase"});
}

struct Renderer::Context {
  OSMesaContext handle = nullptr;
  ~Context() {
    if (handle) Gl().OSMesaDestroyContext(handle);
  }
};

Renderer::Renderer(int width, int height)
    : context_(std::make_unique<Context>()), width_(width), height_(height),
      pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
  const auto fail = [](const std::string& why) {
    throw InputError(Problem{SourceLocation{"OSMesa", 0, 0}, "", "", why});
  };
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) fail("the image size must be 1..16384 pixels a side");
  context_->handle = Gl().OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context_->handle) fail("could not create an offscreen GL context");
  if (!Gl().OSMesaMakeCurrent(context_->handle, pixels_.data(), GL_UNSIGNED_BYTE, width, height)) {
    fail("could not bind the offscreen frame buffer");
  }
  Gl().OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top of the image
  const GLubyte* renderer = Gl().glGetString(GL_RENDERER);
  if (!renderer) fail("GL answers nothing");
  gl_renderer_ = reinterpret_cast<const char*>(renderer);
}

Renderer::~Renderer() = default;

const std::vector<std::uint8_t>& Renderer::Draw(const Scene& scene, ViewMode view) {
  Gl().OSMesaMakeCurrent(context_->handle, pixels_.data(), GL_UNSIGNED_BYTE, width_, height_);
  Gl().glViewport(0, 0, width_, height_);
  Gl().glClearColor(colours::kFloor.r / 255.0f, colours::kFloor.g / 255.0f,
                    colours::kFloor.b / 255.0f, 1.0f);
  Gl().glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  Gl().glEnable(GL_BLEND);
  Gl().glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const bool chase = view == ViewMode::kChase;
  Gl().glMatrixMode(GL_PROJECTION);
  Gl().glLoadIdentity();
  Gl().glMatrixMode(GL_MODELVIEW);
  Gl().glLoadIdentity();
  const double metres_per_pixel =
      chase ? SetUpChaseView(scene, width_, height_) : SetUpTopView(scene, width_, height_);
  for (int layer = 0; layer < kLayers; ++layer) DrawLayer(scene, layer, chase, metres_per_pixel);
  DrawOverlay(scene.overlay, width_, height_);
  Gl().glFinish();
  return pixels_;
}

}  // namespace navbed::render
