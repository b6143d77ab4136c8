#pragma once
/// Offscreen rendering with OSMesa (software GL on the CPU: no display, no GPU). The only
/// code in navbed that includes GL. One Renderer owns one context and its frame buffer;
/// Draw() turns a Scene (render/scene.hpp) into RGBA pixels, rows from the top.
///
/// Views: `top` is orthographic over the whole map, north up, as in the paper's figures;
/// `chase` is a perspective camera behind and above the robot, obstacles as lit boxes (flat
/// shading from a fixed sun, computed per face), the overlays on the ground. Both draw the
/// text overlay in the top-left corner. Deterministic: llvmpipe renders the same scene to the
/// same bytes.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/scene.hpp"

namespace navbed::render {

enum class ViewMode { kTop, kChase };

/// "top" or "chase"; throws InputError naming `flag` otherwise.
ViewMode ParseViewMode(const std::string& text, const std::string& flag);

class Renderer {
 public:
  /// An OSMesa context with a width x height RGBA buffer and a 24-bit depth buffer. Throws
  /// InputError when the context cannot be made (or GL answers nothing: libGL linked beside
  /// OSMesa turns every call into a no-op).
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  /// "llvmpipe (LLVM 15.0.6, 256 bits)" or the like.
  const std::string& gl_renderer() const { return gl_renderer_; }

  /// Draws the scene; the result stays valid until the next Draw. Row-major from the top row,
  /// 4 bytes (R, G, B, A) per pixel.
  const std::vector<std::uint8_t>& Draw(const Scene& scene, ViewMode view);

 private:
  struct Context;
  std::unique_ptr<Context> context_;
  int width_, height_;
  std::string gl_renderer_;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace navbed::render
