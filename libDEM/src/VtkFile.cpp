#include "GranOO/DEM/VtkFile.hpp"

#include "GranOO/Util/AtomicFile.hpp"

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

Array Vectors(std::string name, const Vec3Array& v) {
  return {"Float64", std::move(name), 3, v.Size(), 8, [&v](char* out) { Interleave(out, v); }};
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

} // namespace

void VtkFile::Save(const DiscreteDomain& domain, const std::string& path, Options options) {
  const ElementArrays& e = domain.Elements();
  const BondArrays& b = domain.Bonds();
  const std::size_t n = e.Size();
  const std::size_t m = options.bonds ? b.Size() : 0;
  const std::size_t cells = n + m;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  std::vector<Array> field{
      {"Float64", "TimeValue", 1, 1, 8,
       [&](char* out) { std::memcpy(out, &domain.time, 8); }},
      {"Int64", "Iteration", 1, 1, 8,
       [&](char* out) { std::memcpy(out, &domain.iteration, 8); }},
  };
  std::vector<Array> point{
      {"Float64", "Radius", 1, n, 8,
       [&](char* out) { std::memcpy(out, e.radius.data(), 8 * n); }},
      Vectors("Velocity", e.velocity),
      Vectors("AngularVelocity", e.angularVelocity),
      {"Float64", "Displacement", 3, n, 8,
       [&](char* out) {
         double* d = reinterpret_cast<double*>(out);
         for (std::size_t i = 0; i < n; ++i) {
           d[3 * i] = e.position.x[i] - e.initialPosition.x[i];
           d[3 * i + 1] = e.position.y[i] - e.initialPosition.y[i];
           d[3 * i + 2] = e.position.z[i] - e.initialPosition.z[i];
         }
       }},
  };
  for (const auto& [id, set] : domain.ElementSets())
    point.push_back({"UInt8", "Set_" + id, 1, n, 1, [&, s = &set](char* out) {
                       std::memset(out, 0, n);
                       for (std::uint32_t i : s->Items()) out[i] = 1;
                     }});
  std::vector<Array> cell{
      {"UInt8", "CellKind", 1, cells, 1,
       [&](char* out) {
         std::memset(out, 0, n);
         std::memset(out + n, 1, m);
       }},
      {"Float64", "AxialForce", 1, cells, 8,
       [&](char* out) {
         double* d = reinterpret_cast<double*>(out);
         std::fill(d, d + n, nan);
         std::memcpy(d + n, b.axialForce.data(), 8 * m);
       }},
      {"Float64", "StressRatio", 1, cells, 8,
       [&](char* out) {
         double* d = reinterpret_cast<double*>(out);
         std::fill(d, d + n, nan);
         std::memcpy(d + n, b.stressRatio.data(), 8 * m);
       }},
      {"UInt8", "Broken", 1, cells, 1,
       [&](char* out) {
         std::memset(out, 0, n);
         std::memcpy(out + n, b.broken.data(), m);
       }},
  };
  std::vector<Array> coordinates{Vectors("Points", e.position)};
  std::vector<Array> topology{
      {"Int64", "connectivity", 1, n + 2 * m, 8,
       [&](char* out) {
         std::int64_t* c = reinterpret_cast<std::int64_t*>(out);
         for (std::size_t i = 0; i < n; ++i) c[i] = static_cast<std::int64_t>(i);
         for (std::size_t k = 0; k < m; ++k) {
           c[n + 2 * k] = b.first[k];
           c[n + 2 * k + 1] = b.second[k];
         }
       }},
      {"Int64", "offsets", 1, cells, 8,
       [&](char* out) {
         std::int64_t* o = reinterpret_cast<std::int64_t*>(out);
         for (std::size_t i = 0; i < n; ++i) o[i] = static_cast<std::int64_t>(i + 1);
         for (std::size_t k = 0; k < m; ++k) o[n + k] = static_cast<std::int64_t>(n + 2 * (k + 1));
       }},
      {"UInt8", "types", 1, cells, 1,
       [&](char* out) {
         std::memset(out, 1, n);     // VTK_VERTEX
         std::memset(out + n, 3, m); // VTK_LINE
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
  std::snprintf(text, sizeof text, "    <Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n", n,
                cells);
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
  for (const std::vector<Array>* arrays : {&field, &point, &cell, &coordinates, &topology})
    for (const Array& a : *arrays) {
      const std::uint64_t bytes = a.Bytes();
      std::memcpy(out, &bytes, 8);
      a.fill(out + 8);
      out += 8 + bytes;
    }
  std::memcpy(out, footer, std::strlen(footer));
  Util::WriteFileAtomically(path, buffer_.data(), buffer_.size(), options.sync);
}

} // namespace DEM
