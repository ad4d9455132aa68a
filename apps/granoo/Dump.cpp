#include "Commands.hpp"
#include "Output.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Util/Error.hpp"

#include <iostream>
#include <sstream>

namespace App {
namespace {

const char* const DumpUsage =
    "usage: granoo dump FILE.gdd [--bonds] [--csv|--json]\n"
    "\n"
    "Writes one row per element of a .gdd sample: id, x y z, qw qx qy qz, vx vy vz, wx wy wz,\n"
    "radius, mass and sets (the ';'-joined names of its sets other than Global). With --bonds,\n"
    "one row per bond instead: id, first, second, type, broken, axial_force, force on the first\n"
    "element (f1x f1y f1z), torque on it (t1x t1y t1z), force and torque on the second element\n"
    "(f2x f2y f2z, t2x t2y t2z), all in the global frame (SI units), stress_ratio (the\n"
    "maximum principal stress over the failure stress, 0 for unbreakable bonds), then the\n"
    "iteration at which it broke (-1 while intact) and its mid-point then (broken_x broken_y\n"
    "broken_z).\n"
    "\n"
    "  --bonds  bonds instead of elements\n"
    "  --csv    comma-separated values with a header line (default)\n"
    "  --json   a JSON array of objects keyed like the CSV columns\n"
    "  --help   prints this help\n";

// One row: column names and values, each value already written as a JSON value (numbers,
// strings, booleans or arrays) plus its CSV text.
struct Cell {
  std::string json, csv;
};

Cell Num(double v) { return {JsonNumber(v), NumberText(v)}; }
Cell Int(std::int64_t v) { return {std::to_string(v), std::to_string(v)}; }
Cell Text(const std::string& v) { return {JsonString(v), CsvField(v)}; }

class Table {
public:
  explicit Table(std::vector<std::string> columns) : columns_(std::move(columns)) {}
  void Add(std::vector<Cell> row) { rows_.push_back(std::move(row)); }

  void WriteCsv(std::ostream& out) const {
    out << Join(columns_, ",") << '\n';
    for (const auto& row : rows_) {
      for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << row[c].csv;
      out << '\n';
    }
  }
  void WriteJson(std::ostream& out) const {
    out << '[';
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      out << (r ? ",\n " : "\n ") << '{';
      for (std::size_t c = 0; c < columns_.size(); ++c)
        out << (c ? ", " : "") << JsonString(columns_[c]) << ": " << rows_[r][c].json;
      out << '}';
    }
    out << (rows_.empty() ? "]\n" : "\n]\n");
  }

private:
  std::vector<std::string> columns_;
  std::vector<std::vector<Cell>> rows_;
};

void AddVector(std::vector<Cell>& row, const DEM::Vec3Array& a, std::size_t i, double sign = 1.) {
  // "+ 0." turns the -0 of a negated zero into 0.
  row.push_back(Num(sign * a.x[i] + 0.));
  row.push_back(Num(sign * a.y[i] + 0.));
  row.push_back(Num(sign * a.z[i] + 0.));
}

Table Elements(const DEM::DiscreteDomain& domain) {
  Table table({"id", "x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy", "wz",
               "radius", "mass", "sets"});
  const DEM::ElementArrays& e = domain.Elements();
  for (std::size_t i = 0; i < e.Size(); ++i) {
    std::vector<Cell> row{Int(i)};
    AddVector(row, e.position, i);
    row.push_back(Num(e.orientation.w[i]));
    row.push_back(Num(e.orientation.x[i]));
    row.push_back(Num(e.orientation.y[i]));
    row.push_back(Num(e.orientation.z[i]));
    AddVector(row, e.velocity, i);
    AddVector(row, e.angularVelocity, i);
    row.push_back(Num(e.radius[i]));
    row.push_back(Num(e.mass[i]));
    std::vector<std::string> sets;
    for (const std::string& id : domain.SetsOfElement(static_cast<std::uint32_t>(i)))
      if (id != DEM::DiscreteDomain::GlobalSetId) sets.push_back(id);
    const std::string joined = Join(sets, ";");
    row.push_back(Text(joined));
    table.Add(std::move(row));
  }
  return table;
}

Table Bonds(const DEM::DiscreteDomain& domain) {
  Table table({"id", "first", "second", "type", "broken", "axial_force", "f1x", "f1y", "f1z",
               "t1x", "t1y", "t1z", "f2x", "f2y", "f2z", "t2x", "t2y", "t2z", "stress_ratio",
               "broken_iteration", "broken_x", "broken_y", "broken_z"});
  const DEM::BondArrays& b = domain.Bonds();
  for (std::size_t i = 0; i < b.Size(); ++i) {
    const bool broken = b.broken[i] != 0;
    std::vector<Cell> row{Int(i), Int(b.first[i]), Int(b.second[i]), Text(b.LawName(i)),
                          Cell{broken ? "true" : "false", broken ? "1" : "0"},
                          Num(b.axialForce[i])};
    AddVector(row, b.force1, i);
    AddVector(row, b.torque1, i);
    AddVector(row, b.force1, i, -1.); // the second element gets the opposite force
    AddVector(row, b.torque2, i);
    row.push_back(Num(b.stressRatio[i]));
    row.push_back(Int(b.brokenIteration[i]));
    AddVector(row, b.brokenPosition, i);
    table.Add(std::move(row));
  }
  return table;
}

} // namespace

int DumpCommand(const std::vector<std::string>& arguments) {
  const Util::CommandLine a =
      ParseArguments("dump", arguments, {{"--bonds", 0}, {"--csv", 0}, {"--json", 0}}, 1);
  if (a.Has("--help") || a.Has("-h")) {
    std::cout << DumpUsage;
    return 0;
  }
  if (a.Has("--csv") && a.Has("--json"))
    throw Util::Error("give one of --csv and --json, not both");
  if (a.Positionals().empty())
    throw Util::Error("no sample file given", {},
                      "usage: granoo dump FILE.gdd [--bonds] [--csv|--json]");
  const DEM::DiscreteDomain domain = DEM::DomainFile::Load(a.Positionals().front());
  const Table table = a.Has("--bonds") ? Bonds(domain) : Elements(domain);
  std::ostringstream out;
  if (a.Has("--json")) table.WriteJson(out);
  else table.WriteCsv(out);
  std::cout << out.str();
  return 0;
}

} // namespace App
