#pragma once

#include "PngImage.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace App {

// A software renderer of spheres: orthographic projection along a view direction, a z-buffer,
// Lambert + ambient + specular shading, colours from a colour map over a scalar per sphere
// (or one plain colour), optional markers (broken bonds) drawn on top, and a legend bar with
// the range of the scalar at the bottom. Plane elements (the tool) are drawn as their infinite
// plane, translucent over what lies behind it, or as a dark line when seen edge-on.
class SphereRenderer {
public:
  enum class View { X, Y, Z, Iso };
  struct Scene {
    std::vector<Eigen::Vector3d> centres;
    std::vector<double> radii;
    std::vector<double> values; // one per sphere, or empty for the plain colour
    bool categorical = false;   // values 0/1: grey / orange instead of the colour map
    std::vector<Eigen::Vector3d> markers;
    struct Plane {
      Eigen::Vector3d point, normal;
    };
    std::vector<Plane> planes;
  };

  SphereRenderer(View view, int width, int height);
  PngImage Render(const Scene& scene) const;

private:
  void DrawLegend(PngImage& image, double low, double high) const;
  Eigen::Vector3d right_, up_, towardViewer_;
  int width_, height_;
};

} // namespace App
