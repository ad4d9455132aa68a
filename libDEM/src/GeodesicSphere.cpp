#include "GranOO/DEM/GeodesicSphere.hpp"

#include "GranOO/Util/Error.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

namespace DEM {

namespace {

using Triangle = std::array<Eigen::Vector3d, 3>;

// The 12 vertices of the regular icosahedron, (0, +-1, +-phi) and its cyclic permutations.
std::vector<Eigen::Vector3d> IcosahedronVertices() {
  const double phi = 0.5 * (1. + std::sqrt(5.));
  std::vector<Eigen::Vector3d> v;
  for (double s : {-1., 1.})
    for (double t : {-1., 1.}) {
      v.emplace_back(0., s, t * phi);
      v.emplace_back(s, t * phi, 0.);
      v.emplace_back(t * phi, 0., s);
    }
  for (auto& p : v) p.normalize();
  return v;
}

// The 20 faces: vertex triples whose three edges have the icosahedron's edge length, oriented
// counter-clockwise seen from outside (a . (b x c) > 0).
std::vector<Triangle> IcosahedronFaces() {
  const auto v = IcosahedronVertices();
  double edge = std::numeric_limits<double>::infinity();
  for (std::size_t j = 1; j < v.size(); ++j) edge = std::min(edge, (v[j] - v[0]).norm());
  auto isEdge = [&](std::size_t i, std::size_t j) { return std::abs((v[i] - v[j]).norm() - edge) < 1e-9; };
  std::vector<Triangle> faces;
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j)
      for (std::size_t k = j + 1; k < v.size(); ++k)
        if (isEdge(i, j) && isEdge(j, k) && isEdge(i, k)) {
          Triangle t{v[i], v[j], v[k]};
          if (t[0].dot(t[1].cross(t[2])) < 0.) std::swap(t[1], t[2]);
          faces.push_back(t);
        }
  return faces;
}

// The four children of a spherical triangle, cut at the normalised edge mid-points.
std::array<Triangle, 4> Split(const Triangle& t) {
  const Eigen::Vector3d ab = (t[0] + t[1]).normalized();
  const Eigen::Vector3d bc = (t[1] + t[2]).normalized();
  const Eigen::Vector3d ca = (t[2] + t[0]).normalized();
  return {Triangle{t[0], ab, ca}, Triangle{ab, t[1], bc}, Triangle{ca, bc, t[2]},
          Triangle{ab, bc, ca}};
}

// How deep d lies inside the triangle: the smallest of its (signed) distances to the three
// great circles, positive inside.
double Depth(const std::array<Eigen::Vector3d, 3>& edgeNormal, const Eigen::Vector3d& d) {
  return std::min({d.dot(edgeNormal[0]), d.dot(edgeNormal[1]), d.dot(edgeNormal[2])});
}

} // namespace

GeodesicSphere::GeodesicSphere(int subdivisions) : levels_(subdivisions) {
  if (subdivisions < 0 || subdivisions > 6)
    throw Util::Error("geodesic sphere subdivisions must be in [0, 6], got " +
                      std::to_string(subdivisions));
  std::vector<Triangle> level = IcosahedronFaces();
  nodes_.resize(static_cast<std::size_t>(subdivisions) + 1);
  for (int l = 0; l <= subdivisions; ++l) {
    std::vector<Triangle> next;
    for (const Triangle& t : level) {
      Node node;
      for (int e = 0; e < 3; ++e) node.edgeNormal[e] = t[e].cross(t[(e + 1) % 3]).normalized();
      node.firstChild = next.size();
      nodes_[l].push_back(node);
      if (l < subdivisions)
        for (const Triangle& child : Split(t)) next.push_back(child);
    }
    if (l == subdivisions) facets_ = level;
    else level = std::move(next);
  }
  for (const Triangle& t : facets_) {
    // Van Oosterom-Strackee: tan(omega/2) = a.(b x c) / (1 + a.b + b.c + c.a)
    const double num = t[0].dot(t[1].cross(t[2]));
    const double den = 1. + t[0].dot(t[1]) + t[1].dot(t[2]) + t[2].dot(t[0]);
    solidAngle_.push_back(2. * std::atan2(num, den));
  }
  for (const Triangle& t : facets_) antipode_.push_back(FacetOf(-(t[0] + t[1] + t[2])));
}

const GeodesicSphere& GeodesicSphere::Standard() {
  static const GeodesicSphere sphere(2);
  return sphere;
}

std::size_t GeodesicSphere::FacetOf(const Eigen::Vector3d& direction) const {
  // Depths within 1e-12 of the direction's length are ties, so that a direction on an edge or
  // a vertex goes to the same facet whatever its length and the rounding of the products.
  const double tie = 1e-12 * direction.norm();
  std::size_t best = 0;
  double bestDepth = -std::numeric_limits<double>::infinity();
  const std::vector<Node>& top = nodes_[0];
  for (std::size_t f = 0; f < top.size(); ++f) {
    const double depth = Depth(top[f].edgeNormal, direction);
    if (depth > bestDepth + tie) bestDepth = depth, best = f;
  }
  for (int l = 1; l <= levels_; ++l) {
    const std::size_t first = nodes_[l - 1][best].firstChild;
    bestDepth = -std::numeric_limits<double>::infinity();
    for (std::size_t c = first; c < first + 4; ++c) {
      const double depth = Depth(nodes_[l][c].edgeNormal, direction);
      if (depth > bestDepth + tie) bestDepth = depth, best = c;
    }
  }
  return best;
}

} // namespace DEM
