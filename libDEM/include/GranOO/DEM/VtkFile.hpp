#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"

#include <string>
#include <vector>

namespace DEM {

// A DiscreteDomain as a VTK XML unstructured grid (.vtu, appended raw little-endian data, read
// by ParaView and VTK's vtkXMLUnstructuredGridReader). Layout (docs/output-formats.md):
//  * points: the element centres, in element order (point i is element i);
//  * cells: one vertex cell per element (cells 0..N-1), then, with bonds, one line cell per bond
//    (cells N..N+M-1, in bond order) joining the centres of its two elements, broken ones too;
//    then one quad cell per plane element, a square on the plane as wide as the spheres'
//    bounding box, whose 4 corners are extra points after the N element points (their point
//    data are their plane's);
//  * point data: Radius [m], Velocity [m/s], AngularVelocity [rad/s], Displacement [m]
//    (position - initial position), and Set_<name> (UInt8 0/1) per named element set;
//  * cell data: CellKind (0 element, 1 bond, 2 plane), and for bonds AxialForce [N] (tension
//    positive),
//    StressRatio (sigma_I / sigma_f, 0 for unbreakable bonds) and Broken (0/1); the element
//    and plane cells hold NaN / 0 there so that colour ranges are those of the bonds;
//  * field data: TimeValue [s] and Iteration.
// The file is built in one pass over the arrays into a buffer the object keeps between saves,
// then written atomically (temporary file + rename).
class VtkFile {
public:
  struct Options {
    bool bonds = true; // line cells for the bonds
    bool sync = false; // fsync before the rename (see Util::WriteFileAtomically)
  };
  void Save(const DiscreteDomain& domain, const std::string& path, Options options);
  void Save(const DiscreteDomain& domain, const std::string& path) { Save(domain, path, {}); }
  // The size of the file Save writes (its arrays counted, planes and headers aside), bytes.
  static double EstimatedSize(const DiscreteDomain& domain, Options options);

private:
  std::string header_, buffer_;
  std::vector<double> scratch_; // one array at a time, aligned
};

} // namespace DEM
