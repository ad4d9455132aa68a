#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace DEM {

// The subsurface damage of a lapped block (thesis §4.4.1, eq 4.19): the block periodic along X
// and Z, the tool below it (its abraded surface faces -Y). docs/decisions.md, "Subsurface
// damage".
//  * The block is the largest cluster that intact bonds hold together among `members` (the
//    wear is not the part, thesis Appendix I).
//  * The abraded surface is sampled on the grid of vertical lines of Appendix K (step about
//    `spacing`, tiling the periods), as a profilometer would: a ball of radius `probe` rises
//    along each line until it touches a block element, and the node's height is the ball's
//    top, S = min_j (y_j - sqrt((r_j + probe)^2 - d_j^2)) + probe over the elements within
//    reach (d_j: the element's distance to the line). With probe = 0 the line meets the union
//    of the spheres exactly; a positive probe does not fall into the pores between surface
//    elements that a line threads. A node nothing reaches (a hole through the block) takes the
//    mean of the others. S(x, z) is the bilinear, periodic interpolation of the nodes (the
//    thesis interpolates linearly).
//  * A micro-crack is a broken bond whose two elements are both in the block; it lies at the
//    mid-point of its elements now, and its depth is c = y - S(x, z), the vertical distance
//    into the block from the surface (eq 4.19); a crack that lies below S has depth 0 and is
//    counted in ClippedCracks().
class SubsurfaceDamage {
public:
  struct Crack {
    std::uint32_t bond = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); // wrapped into the periodic cell
    double depth = 0.;
  };
  struct Grid { // node (kx, kz) at (lowerX + kx stepX, lowerZ + kz stepZ), index kz * countX + kx
    double lowerX = 0., lowerZ = 0., stepX = 1., stepZ = 1.;
    long countX = 0, countZ = 0;
  };

  // Util::Error for a domain that is not periodic along X and Z, or periodic along Y, a
  // non-positive spacing, a negative probe, or members holding no sphere.
  static SubsurfaceDamage Measure(const DiscreteDomain& domain,
                                  const std::vector<std::uint32_t>& members, double spacing,
                                  double probe);

  double Height(double x, double z) const; // S(x, z), any x and z (periodic)
  const std::vector<Crack>& Cracks() const { return cracks_; }
  std::vector<double> Depths() const;
  std::size_t ClippedCracks() const { return clipped_; }
  std::size_t BlockElements() const { return blockElements_; }
  const Grid& SurfaceGrid() const { return grid_; }
  const std::vector<double>& NodeHeights() const { return height_; }
  double MeanHeight() const { return mean_; }
  double Rms() const { return rms_; }         // standard deviation of the node heights
  double PeakToValley() const { return pv_; } // highest node less lowest node

private:
  void MeasureSurface(const DiscreteDomain& domain, const std::vector<std::uint32_t>& block,
                      double spacing, double probe);
  void FindCracks(const DiscreteDomain& domain, const std::vector<std::uint8_t>& inBlock);
  double Node(long kx, long kz) const;

  Grid grid_;
  std::vector<double> height_;
  std::vector<Crack> cracks_;
  std::size_t clipped_ = 0, blockElements_ = 0;
  double mean_ = 0., rms_ = 0., pv_ = 0.;
};

} // namespace DEM
