#include "GranOO/DEM/VtkFile.hpp"

#include "GranOO/Util/AtomicFile.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>

namespace DEM {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the .vtu writer assumes little endian");

// One appended data array: its XML description and a function filling its bytes.
struct Array {
  const char* type; // VTK type name
  std::string name;
  int components;
  std::size_t tuples;
  std::size_t valueSize;
  std::function<void(char*)> fill;
  std::size_t Bytes() const { return tuples * static_cast<std::size_t>(components) * valueSize; }
};

// memcpy, whose pointers must not be null even for no bytes (the data() of an empty vector).
void CopyBytes(void* to, const void* from, std::size_t bytes) {
  if (bytes > 0) std::memcpy(to, from, bytes);
}

// Writes the components of `v` interleaved (x0 y0 z0 x1 ...) starting at `out`.
void Interleave(char* out, const Vec3Array& v) {
  double* d = reinterpret_cast<double*>(out);
  const std::size_t n = v.Size();
  for (std::size_t i = 0; i < n; ++i) {
    d[3 * i] = v.x[i];
    d[3 * i + 1] = v.y[i];
    d[3 * i + 2] = v.z[i];
  }
}

// An attribute value of XML: the set names are the user's.
std::string XmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

void AppendArrayTag(std::string& xml, const Array& a, std::uint64_t offset) {
  char text[192];
  std::snprintf(text, sizeof text,
                "\" NumberOfComponents=\"%d\" NumberOfTuples=\"%zu\" format=\"appended\" "
                "offset=\"%llu\"/>\n",
                a.components, a.tuples, static_cast<unsigned long long>(offset));
  xml += "        <DataArray type=\"";
  xml += a.type;
  xml += "\" Name=\"" + XmlEscaped(a.name) + text;
}

// The corners of the square that draws each plane element: centred on the projection of the
// spheres' bounding-box centre, half as wide as that box's diagonal (at least the largest
// radius; 1 m without spheres), edges along the plane's local y and z axes.
struct PlaneCorners {
  Vec3Array points;
  std::vector<std::uint32_t> owner; // the plane element of each corner
};

PlaneCorners CornersOfPlanes(const ElementArrays& e) {
  PlaneCorners corners;
  Eigen::AlignedBox3d box;
  double largest = 0.;
  for (std::uint32_t i = 0; i < e.Size(); ++i)
    if (!e.IsPlane(i)) {
      box.extend(e.position.Get(i));
      largest = std::max(largest, e.radius[i]);
    }
  const double half = box.isEmpty() ? 1. : std::max(0.5 * box.diagonal().norm(), largest);
  const Eigen::Vector3d centre =
      box.isEmpty() ? Eigen::Vector3d::Zero().eval() : Eigen::Vector3d(box.center());
  for (std::uint32_t p = 0; p < e.Size(); ++p) {
    if (!e.IsPlane(p)) continue;
    const Eigen::Quaterniond q = e.orientation.Get(p);
    const Eigen::Vector3d n = q * Eigen::Vector3d::UnitX(), u = q * Eigen::Vector3d::UnitY(),
                          w = q * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d c = centre - (centre - e.position.Get(p)).dot(n) * n;
    for (const auto& [a, b] : {std::pair{-1., -1.}, {1., -1.}, {1., 1.}, {-1., 1.}}) {
      corners.points.PushBack(c + half * (a * u + b * w));
      corners.owner.push_back(p);
    }
  }
  return corners;
}

} // namespace

double VtkFile::EstimatedSize(const DiscreteDomain& domain, Options options) {
  const double n = static_cast<double>(domain.ElementCount());
  const double m = options.bonds ? static_cast<double>(domain.BondCount()) : 0.;
  // A point: Points, Radius, Velocity, AngularVelocity, Displacement (104 bytes), one byte per
  // set, 12 of wrap counts when periodic; an element cell: connectivity, offset, type,
  // CellKind, AxialForce, StressRatio, Broken (35 + 8); a bond cell: the same with two points.
  const double perElement = 104. + 43. + static_cast<double>(domain.ElementSets().size()) +
                            (domain.Periodicity().Any() ? 12. : 0.);
  return n * perElement + m * 51. + 4096.;
}

void VtkFile::Save(const DiscreteDomain& domain, const std::string& path, Options options) {
  const ElementArrays& e = domain.Elements();
  const BondArrays& b = domain.Bonds();
  const std::size_t n = e.Size();
  const std::size_t m = options.bonds ? b.Size() : 0;
  const PlaneCorners corners = CornersOfPlanes(e);
  const std::size_t extra = corners.owner.size(), planes = extra / 4;
  const std::size_t points = n + extra, cells = n + m + planes;
  // A point array of element values, the corners taking their plane's.
  const auto perPoint = [&](std::string name, const Vec3Array& v) {
    return Array{"Float64", std::move(name), 3, points, 8, [&v, &corners, n](char* out) {
                   Interleave(out, v);
                   double* d = reinterpret_cast<double*>(out) + 3 * n;
                   for (std::size_t k = 0; k < corners.owner.size(); ++k)
                     for (int c = 0; c < 3; ++c) d[3 * k + c] = v.Get(corners.owner[k])[c];
                 }};
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();

  std::vector<Array> field{
      {"Float64", "TimeValue", 1, 1, 8,
       [&](char* out) { std::memcpy(out, &domain.time, 8); }},
      {"Int64", "Iteration", 1, 1, 8,
       [&](char* out) { std::memcpy(out, &domain.iteration, 8); }},
  };
  std::vector<Array> point{
      {"Float64", "Radius", 1, points, 8,
       [&](char* out) {
         CopyBytes(out, e.radius.data(), 8 * n);
         std::fill(reinterpret_cast<double*>(out) + n, reinterpret_cast<double*>(out) + points, 0.);
       }},
      perPoint("Velocity", e.velocity),
      perPoint("AngularVelocity", e.angularVelocity),
      {"Float64", "Displacement", 3, points, 8,
       [&](char* out) {
         double* d = reinterpret_cast<double*>(out);
         for (std::size_t i = 0; i < points; ++i) {
           const std::size_t j = i < n ? i : corners.owner[i - n];
           d[3 * i] = e.position.x[j] - e.initialPosition.x[j];
           d[3 * i + 1] = e.position.y[j] - e.initialPosition.y[j];
           d[3 * i + 2] = e.position.z[j] - e.initialPosition.z[j];
         }
       }},
  };
  for (const auto& [id, set] : domain.ElementSets())
    point.push_back({"UInt8", "Set_" + id, 1, points, 1, [&, s = &set](char* out) {
                       std::memset(out, 0, points);
                       for (std::uint32_t i : s->Items()) out[i] = 1;
                       for (std::size_t k = 0; k < extra; ++k)
                         out[n + k] = s->Contains(corners.owner[k]) ? 1 : 0;
                     }});
  // Bond and plane cells after the element cells: NaN (0) for what they do not carry.
  const auto bondValues = [&](const std::vector<double>& values) {
    return [&, v = &values](char* out) {
      double* d = reinterpret_cast<double*>(out);
      std::fill(d, d + cells, nan);
      CopyBytes(d + n, v->data(), 8 * m);
    };
  };
  std::vector<Array> cell{
      {"UInt8", "CellKind", 1, cells, 1,
       [&](char* out) {
         std::memset(out, 0, n);
         std::memset(out + n, 1, m);
         std::memset(out + n + m, 2, planes);
       }},
      {"Float64", "AxialForce", 1, cells, 8, bondValues(b.axialForce)},
      {"Float64", "StressRatio", 1, cells, 8, bondValues(b.stressRatio)},
      {"UInt8", "Broken", 1, cells, 1,
       [&](char* out) {
         std::memset(out, 0, cells);
         CopyBytes(out + n, b.broken.data(), m);
       }},
  };
  // A periodic domain draws its elements inside the base box, with their wrap counts.
  const PeriodicBox& box = e.periodicity;
  Vec3Array wrapped;
  if (box.Any()) {
    wrapped = e.position;
    for (std::size_t i = 0; i < n; ++i) wrapped.Set(i, box.Wrapped(e.position.Get(i)));
    point.push_back({"Int32", "WrapCount", 3, points, 4, [&](char* out) {
                       std::int32_t* w = reinterpret_cast<std::int32_t*>(out);
                       for (std::size_t i = 0; i < points; ++i) {
                         const std::size_t j = i < n ? i : corners.owner[i - n];
                         for (int a = 0; a < 3; ++a)
                           w[3 * i + a] = static_cast<std::int32_t>(
                               box.WrapCount(a, e.position.Get(j)[a]));
                       }
                     }});
  }
  std::vector<Array> coordinates{{"Float64", "Points", 3, points, 8, [&](char* out) {
                                    Interleave(out, box.Any() ? wrapped : e.position);
                                    Interleave(out + 24 * n, corners.points);
                                  }}};
  std::vector<Array> topology{
      {"Int64", "connectivity", 1, n + 2 * m + extra, 8,
       [&](char* out) {
         std::int64_t* c = reinterpret_cast<std::int64_t*>(out);
         for (std::size_t i = 0; i < n; ++i) c[i] = static_cast<std::int64_t>(i);
         for (std::size_t k = 0; k < m; ++k) {
           c[n + 2 * k] = b.first[k];
           c[n + 2 * k + 1] = b.second[k];
         }
         for (std::size_t k = 0; k < extra; ++k) c[n + 2 * m + k] = static_cast<std::int64_t>(n + k);
       }},
      {"Int64", "offsets", 1, cells, 8,
       [&](char* out) {
         std::int64_t* o = reinterpret_cast<std::int64_t*>(out);
         for (std::size_t i = 0; i < n; ++i) o[i] = static_cast<std::int64_t>(i + 1);
         for (std::size_t k = 0; k < m; ++k) o[n + k] = static_cast<std::int64_t>(n + 2 * (k + 1));
         for (std::size_t k = 0; k < planes; ++k)
           o[n + m + k] = static_cast<std::int64_t>(n + 2 * m + 4 * (k + 1));
       }},
      {"UInt8", "types", 1, cells, 1,
       [&](char* out) {
         std::memset(out, 1, n);              // VTK_VERTEX
         std::memset(out + n, 3, m);          // VTK_LINE
         std::memset(out + n + m, 9, planes); // VTK_QUAD
       }},
  };

  // The XML part, with each array's offset in the appended block (8-byte size + data).
  std::uint64_t offset = 0;
  auto section = [&](const char* open, const std::vector<Array>& arrays, const char* close) {
    header_ += open;
    for (const Array& a : arrays) {
      AppendArrayTag(header_, a, offset);
      offset += 8 + a.Bytes();
    }
    header_ += close;
  };
  char text[160];
  header_.clear();
  header_ += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
             "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n";
  section("    <FieldData>\n", field, "    </FieldData>\n");
  std::snprintf(text, sizeof text, "    <Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n",
                points, cells);
  header_ += text;
  section("      <PointData Scalars=\"Radius\" Vectors=\"Velocity\">\n", point,
          "      </PointData>\n");
  section("      <CellData Scalars=\"StressRatio\">\n", cell, "      </CellData>\n");
  section("      <Points>\n", coordinates, "      </Points>\n");
  section("      <Cells>\n", topology, "      </Cells>\n");
  header_ += "    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n_";
  const char* const footer = "\n  </AppendedData>\n</VTKFile>\n";

  // The bytes, in one pass over the arrays, into the buffer kept from the last save.
  const std::size_t size = header_.size() + offset + std::strlen(footer);
  if (buffer_.size() != size) buffer_.resize(size);
  char* out = buffer_.data();
  std::memcpy(out, header_.data(), header_.size());
  out += header_.size();
  // Each array is filled in an aligned scratch and copied: in the raw appended data an array
  // starts wherever the one before ended (after UInt8 arrays, at odd addresses).
  for (const std::vector<Array>* arrays : {&field, &point, &cell, &coordinates, &topology})
    for (const Array& a : *arrays) {
      const std::uint64_t bytes = a.Bytes();
      if (scratch_.size() * 8 < bytes) scratch_.resize(bytes / 8 + 1);
      a.fill(reinterpret_cast<char*>(scratch_.data()));
      std::memcpy(out, &bytes, 8);
      std::memcpy(out + 8, scratch_.data(), bytes);
      out += 8 + bytes;
    }
  std::memcpy(out, footer, std::strlen(footer));
  Util::WriteFileAtomically(path, buffer_.data(), buffer_.size(), options.sync);
}

} // namespace DEM
