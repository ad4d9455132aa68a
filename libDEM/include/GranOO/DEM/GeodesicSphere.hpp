#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <vector>

namespace DEM {

// A geodesic sphere: the regular icosahedron on the unit sphere, each spherical triangle split
// `subdivisions` times into four by the normalised mid-points of its edges (20 -> 80 -> 320
// facets for 2 subdivisions, the "320 similar facets" of thesis §3.3.3; GAP-18:
// docs/decisions.md, Sample construction). The facets are spherical triangles bounded by great
// circles that tile the sphere exactly; their solid angles differ by up to about 19% (relative
// standard deviation 8.6% for 320 facets), so each facet carries its own solid angle. The
// polyhedron is centrally symmetric: every facet has an antipodal facet.
class GeodesicSphere {
public:
  explicit GeodesicSphere(int subdivisions = 2);
  // The 320-facet sphere of the anisotropy measure (built once, shared).
  static const GeodesicSphere& Standard();

  std::size_t FacetCount() const { return facets_.size(); }
  // The three vertices (unit vectors) of a facet, counter-clockwise seen from outside.
  const std::array<Eigen::Vector3d, 3>& Facet(std::size_t facet) const { return facets_[facet]; }
  // Solid angle of the facet's cone [sr] (Van Oosterom-Strackee); the facets sum to 4 pi.
  double SolidAngle(std::size_t facet) const { return solidAngle_[facet]; }
  // The facet holding -d for the directions d of this facet.
  std::size_t Antipode(std::size_t facet) const { return antipode_[facet]; }
  // The facet whose cone holds the direction (any non-zero vector): a descent through the
  // subdivision levels, 20 + 4 per level triangle tests. A direction on an edge goes to the
  // facet that holds it most deeply, ties (depths within 1e-12 of its length) to the lowest
  // index: deterministic, whatever the direction's length.
  std::size_t FacetOf(const Eigen::Vector3d& direction) const;

private:
  struct Node {
    std::array<Eigen::Vector3d, 3> edgeNormal; // inward normals of the three great circles
    std::size_t firstChild = 0;                 // index of the first of 4 children (next level)
  };
  int levels_ = 0;
  std::vector<std::vector<Node>> nodes_; // per level; level 0 holds the 20 icosahedron faces
  std::vector<std::array<Eigen::Vector3d, 3>> facets_;
  std::vector<double> solidAngle_;
  std::vector<std::size_t> antipode_;
};

} // namespace DEM
