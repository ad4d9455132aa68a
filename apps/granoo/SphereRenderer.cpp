#include "SphereRenderer.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

namespace App {
namespace {

using Rgb = PngImage::Rgb;
const Rgb White{255, 255, 255}, Black{0, 0, 0};

// A perceptually ordered map (dark blue -> teal -> green -> yellow), 5 stops, linear between.
Eigen::Vector3d ColourMap(double t) {
  static const std::array<Eigen::Vector3d, 5> stops{
      Eigen::Vector3d(0.267, 0.005, 0.329), Eigen::Vector3d(0.230, 0.322, 0.546),
      Eigen::Vector3d(0.128, 0.567, 0.551), Eigen::Vector3d(0.369, 0.789, 0.383),
      Eigen::Vector3d(0.993, 0.906, 0.144)};
  t = std::clamp(std::isfinite(t) ? t : 0., 0., 1.) * (stops.size() - 1);
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(t), stops.size() - 2);
  const double f = t - static_cast<double>(k);
  return (1. - f) * stops[k] + f * stops[k + 1];
}

Rgb ToRgb(const Eigen::Vector3d& c) {
  auto byte = [](double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0., 1.) * 255.)); };
  return {byte(c.x()), byte(c.y()), byte(c.z())};
}

// 3x5 glyphs of the characters of numbers, one bit per pixel, rows from the top.
const char* Glyph(char c) {
  switch (c) {
  case '0': return "111101101101111";
  case '1': return "010110010010111";
  case '2': return "111001111100111";
  case '3': return "111001111001111";
  case '4': return "101101111001001";
  case '5': return "111100111001111";
  case '6': return "111100111101111";
  case '7': return "111001001001001";
  case '8': return "111101111101111";
  case '9': return "111101111001111";
  case '.': return "000000000000010";
  case '-': return "000000111000000";
  case '+': return "000010111010000";
  case 'e': return "000111101110111";
  default: return "000000000000000";
  }
}

// Draws text with glyphs scaled by `scale`, its top-left corner at (x, y).
void DrawText(PngImage& image, int x, int y, const std::string& text, int scale) {
  for (char c : text) {
    const char* g = Glyph(c);
    for (int row = 0; row < 5; ++row)
      for (int col = 0; col < 3; ++col)
        if (g[row * 3 + col] == '1')
          for (int dy = 0; dy < scale; ++dy)
            for (int dx = 0; dx < scale; ++dx)
              image.Set(x + col * scale + dx, y + row * scale + dy, Black);
    x += 4 * scale;
  }
}

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

} // namespace

SphereRenderer::SphereRenderer(View view, int width, int height)
    : width_(width), height_(height) {
  switch (view) {
  case View::X: right_ = {0, 1, 0}, up_ = {0, 0, 1}; break;  // viewer on +x
  case View::Y: right_ = {1, 0, 0}, up_ = {0, 0, 1}; break;  // viewer on -y
  case View::Z: right_ = {1, 0, 0}, up_ = {0, 1, 0}; break;  // viewer on +z
  case View::Iso: {
    towardViewer_ = Eigen::Vector3d(1, -1, 1).normalized();
    right_ = Eigen::Vector3d(0, 0, 1).cross(towardViewer_).normalized();
    up_ = towardViewer_.cross(right_);
    return;
  }
  }
  towardViewer_ = right_.cross(up_);
}

PngImage SphereRenderer::Render(const Scene& scene) const {
  PngImage image(width_, height_, White);
  const std::size_t n = scene.centres.size();
  const bool legend = !scene.values.empty() && !scene.categorical;
  const int legendHeight = legend ? std::max(24, height_ / 10) : 0;
  const int plotHeight = height_ - legendHeight;
  if (n == 0 || plotHeight <= 0) return image;

  // Fit the projected bounding box (5% margin) in the plot area, centred.
  double lowX = std::numeric_limits<double>::infinity(), highX = -lowX, lowY = lowX, highY = -lowX;
  for (std::size_t i = 0; i < n; ++i) {
    const double sx = scene.centres[i].dot(right_), sy = scene.centres[i].dot(up_);
    lowX = std::min(lowX, sx - scene.radii[i]);
    highX = std::max(highX, sx + scene.radii[i]);
    lowY = std::min(lowY, sy - scene.radii[i]);
    highY = std::max(highY, sy + scene.radii[i]);
  }
  const double scale = 0.9 * std::min(width_ / std::max(highX - lowX, 1e-300),
                                      plotHeight / std::max(highY - lowY, 1e-300));
  const double offsetX = 0.5 * width_ - scale * 0.5 * (lowX + highX);
  const double offsetY = 0.5 * plotHeight + scale * 0.5 * (lowY + highY);
  auto pixelX = [&](const Eigen::Vector3d& p) { return offsetX + scale * p.dot(right_); };
  auto pixelY = [&](const Eigen::Vector3d& p) { return offsetY - scale * p.dot(up_); };

  double low = 0., high = 1.;
  if (legend) {
    const auto [lo, hi] = std::minmax_element(scene.values.begin(), scene.values.end());
    low = *lo, high = *hi;
  }
  // Light from the upper left, in front (screen coordinates: right, up, toward the viewer).
  const Eigen::Vector3d light = Eigen::Vector3d(-0.4, 0.6, 0.7).normalized();
  const Eigen::Vector3d halfway = (light + Eigen::Vector3d(0, 0, 1)).normalized();
  std::vector<double> depth(static_cast<std::size_t>(width_) * static_cast<std::size_t>(plotHeight),
                            -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d base(0.62, 0.68, 0.75);
    if (!scene.values.empty())
      base = scene.categorical ? (scene.values[i] > 0.5 ? Eigen::Vector3d(0.95, 0.55, 0.1)
                                                        : Eigen::Vector3d(0.7, 0.7, 0.7))
                               : ColourMap(high > low ? (scene.values[i] - low) / (high - low) : 0.5);
    const double cx = pixelX(scene.centres[i]), cy = pixelY(scene.centres[i]);
    const double r = scale * scene.radii[i], z0 = scale * scene.centres[i].dot(towardViewer_);
    const int x0 = std::max(0, static_cast<int>(std::floor(cx - r)));
    const int x1 = std::min(width_ - 1, static_cast<int>(std::ceil(cx + r)));
    const int y0 = std::max(0, static_cast<int>(std::floor(cy - r)));
    const int y1 = std::min(plotHeight - 1, static_cast<int>(std::ceil(cy + r)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double dx = (x + 0.5 - cx) / r, dy = (cy - y - 0.5) / r;
        const double d2 = dx * dx + dy * dy;
        if (d2 > 1.) continue;
        const Eigen::Vector3d normal(dx, dy, std::sqrt(1. - d2));
        double& zbuf = depth[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                             static_cast<std::size_t>(x)];
        const double z = z0 + r * normal.z();
        if (z <= zbuf) continue;
        zbuf = z;
        const double diffuse = std::max(0., normal.dot(light));
        const double specular = std::pow(std::max(0., normal.dot(halfway)), 40.);
        image.Set(x, y, ToRgb((0.3 + 0.7 * diffuse) * base + Eigen::Vector3d::Constant(0.35 * specular)));
      }
  }
  // Planes: along each pixel's line of sight the plane's depth; where it is in front of the
  // spheres (or of nothing), half its colour over the pixel. Edge-on: a line one pixel wide.
  for (const Scene::Plane& plane : scene.planes) {
    const Eigen::Vector3d n = plane.normal.normalized();
    const double facing = n.dot(towardViewer_), level = n.dot(plane.point);
    for (int y = 0; y < plotHeight; ++y)
      for (int x = 0; x < width_; ++x) {
        const double sx = (x + 0.5 - offsetX) / scale, sy = (offsetY - y - 0.5) / scale;
        const double off = sx * n.dot(right_) + sy * n.dot(up_) - level;
        if (std::abs(facing) < 1e-9) {
          if (std::abs(off) * scale < 0.5) image.Set(x, y, {60, 60, 70});
          continue;
        }
        const double z = -scale * off / facing;
        if (z <= depth[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                       static_cast<std::size_t>(x)])
          continue;
        image.Blend(x, y, {90, 120, 170}, 0.5);
      }
  }
  // Markers on top of the spheres: red squares of 1 % of the picture width.
  const int half = std::max(1, width_ / 200);
  for (const Eigen::Vector3d& m : scene.markers) {
    const int mx = static_cast<int>(pixelX(m)), my = static_cast<int>(pixelY(m));
    if (my < 0 || my >= plotHeight) continue;
    for (int y = my - half; y <= my + half; ++y)
      for (int x = mx - half; x <= mx + half; ++x)
        if (y >= 0 && y < plotHeight) image.Set(x, y, {220, 20, 20});
  }
  if (legend) DrawLegend(image, low, high);
  return image;
}

// A horizontal colour bar across the middle 60 % of the bottom band, the range at its ends.
void SphereRenderer::DrawLegend(PngImage& image, double low, double high) const {
  const int band = std::max(24, height_ / 10);
  const int top = height_ - band, barHeight = std::max(4, band / 3);
  const int left = width_ / 5, right = width_ - width_ / 5;
  const int y0 = top + (band - barHeight) / 2;
  for (int x = left; x < right; ++x) {
    const Rgb c = ToRgb(ColourMap(static_cast<double>(x - left) / std::max(1, right - left - 1)));
    for (int y = y0; y < y0 + barHeight; ++y) image.Set(x, y, c);
  }
  const int textScale = std::max(1, band / 16);
  const std::string lowText = Number(low), highText = Number(high);
  const int textY = y0 + (barHeight - 5 * textScale) / 2;
  DrawText(image, left - 4 * textScale * static_cast<int>(lowText.size()) - 2 * textScale, textY,
           lowText, textScale);
  DrawText(image, right + 2 * textScale, textY, highText, textScale);
}

} // namespace App
