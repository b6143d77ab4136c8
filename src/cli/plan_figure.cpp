#include "cli/plan_figure.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/file_io.hpp"

namespace navbed::cli {
namespace {

constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                    "#8c564b", "#e377c2", "#17becf"};

}  // namespace

void WritePlanFigure(const std::string& path, const map::OccupancyGrid& grid, Cell start,
                     Cell goal, const std::vector<FigurePath>& paths) {
  const int w = grid.width(), h = grid.height();
  const double scale = std::clamp(960.0 / std::max(w, h), 0.5, 32.0);  // px per cell
  const double res = grid.resolution_m();
  const double legend_width = 170.0;
  const double width_px = w * scale + legend_width, height_px = std::max(h * scale, 30.0 * paths.size() + 40);
  // World metres to SVG pixels (y down).
  auto px = [&](const Vec2& p) {
    const Vec2 cells = (p - grid.origin_m()) / res;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.2f,%.2f", cells.x() * scale, (h - cells.y()) * scale);
    return std::string(buffer);
  };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_px << "\" height=\""
      << height_px << "\" viewBox=\"0 0 " << width_px << " " << height_px << "\">\n";
  svg << "<rect width=\"" << w * scale << "\" height=\"" << h * scale << "\" fill=\"white\" stroke=\"black\"/>\n";
  // Blocked cells as horizontal runs, top row first.
  svg << "<g fill=\"black\">\n";
  for (int j = h - 1; j >= 0; --j) {
    for (int i = 0; i < w;) {
      if (grid.IsFree(Cell{i, j})) {
        ++i;
        continue;
      }
      int end = i;
      while (end < w && grid.IsBlocked(Cell{end, j})) ++end;
      svg << "<rect x=\"" << i * scale << "\" y=\"" << (h - 1 - j) * scale << "\" width=\""
          << (end - i) * scale << "\" height=\"" << scale << "\"/>\n";
      i = end;
    }
  }
  svg << "</g>\n";
  if (std::max(w, h) <= 100) {
    svg << "<g stroke=\"#cccccc\" stroke-width=\"0.5\">\n";
    for (int i = 1; i < w; ++i) {
      svg << "<line x1=\"" << i * scale << "\" y1=\"0\" x2=\"" << i * scale << "\" y2=\"" << h * scale << "\"/>\n";
    }
    for (int j = 1; j < h; ++j) {
      svg << "<line x1=\"0\" y1=\"" << j * scale << "\" x2=\"" << w * scale << "\" y2=\"" << j * scale << "\"/>\n";
    }
    svg << "</g>\n";
  }
  const double stroke = std::max(1.0, scale / 8.0);
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const char* colour = kColours[k % 8];
    svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << stroke / 2
        << "\" stroke-dasharray=\"" << 2 * stroke << "," << 2 * stroke << "\" points=\"";
    for (const Vec2& p : paths[k].raw_m) svg << px(p) << " ";
    svg << "\"/>\n<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << stroke
        << "\" points=\"";
    for (const Vec2& p : paths[k].smoothed.Sample(res / 4)) svg << px(p) << " ";
    svg << "\"/>\n";
    const double y = 24.0 + 30.0 * k, x = w * scale + 12;
    svg << "<line x1=\"" << x << "\" y1=\"" << y << "\" x2=\"" << x + 30 << "\" y2=\"" << y
        << "\" stroke=\"" << colour << "\" stroke-width=\"3\"/>\n<text x=\"" << x + 38
        << "\" y=\"" << y + 5 << "\" font-family=\"sans-serif\" font-size=\"14\">" << paths[k].label
        << "</text>\n";
  }
  // Start triangle and goal circle, as in the paper's figures.
  const Vec2 s = (grid.CellCenter(start) - grid.origin_m()) / res;
  const Vec2 g = (grid.CellCenter(goal) - grid.origin_m()) / res;
  const double r = std::max(4.0, 0.4 * scale);
  svg << "<polygon fill=\"none\" stroke=\"#000\" stroke-width=\"2\" points=\"" << s.x() * scale
      << "," << (h - s.y()) * scale - r << " " << s.x() * scale - r << "," << (h - s.y()) * scale + r
      << " " << s.x() * scale + r << "," << (h - s.y()) * scale + r << "\"/>\n";
  svg << "<circle fill=\"none\" stroke=\"#000\" stroke-width=\"2\" cx=\"" << g.x() * scale
      << "\" cy=\"" << (h - g.y()) * scale << "\" r=\"" << r << "\"/>\n</svg>\n";

  WriteFileAtomically(path, svg.str());
}

}  // namespace navbed::cli
