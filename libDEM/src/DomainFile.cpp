#include "GranOO/DEM/DomainFile.hpp"

#include "GranOO/DEM/SpringLaw.hpp"
#include "GranOO/DEM/StateRecord.hpp"

#include "GddBinaryReader.hpp"
#include "GddBinaryWriter.hpp"
#include "GddFormat.hpp"
#include "GddTextReader.hpp"
#include "GddTextWriter.hpp"

#include "GranOO/Util/AtomicFile.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/ResourceLimits.hpp"

#include <boost/archive/archive_exception.hpp>
#include <boost/iostreams/device/array.hpp>
#include <boost/iostreams/device/back_inserter.hpp>
#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <boost/iostreams/stream_buffer.hpp>

#include <fcntl.h>
#include <zlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <limits>
#include <locale>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

// .gdd file layout (thesis §2.4.2)
// --------------------------------
// The file is either plain or one gzip member (RFC 1952, no name, no comment, MTIME 0) of the
// plain form; Load recognises gzip by its first two bytes (1f 8b), whatever the extension.
// The plain form is:
//   line 1   "GranOO-gdd <format version>\n" (text) or "GranOO-gdd <format version> binary\n"
//            (checked before Boost sees anything)
//   then     a Boost.Serialization archive, text (its own "22 serialization::archive N"
//            header, in the classic "C" locale) or binary (its header: signature, library
//            version, the sizes of int, long, float and double, the byte order), holding in order:
//     format version (repeats line 1)   units ("SI")
//     clock doubles {time, timeStep}     iteration
//     [v2] energy doubles {kineticLinear, kineticAngular, tension, bending, torsion, spring,
//          externalWork}, then the integrator flags (1: linear, 2: angular accelerations known)
//     element arrays (ElementArrays order; [v2] material between inertia and shape)
//     [v4] material table   [v5] periodicity
//     bond arrays (BondArrays order)   [v3] bond law table
//     [v2] contact arrays (ContactArrays order)
//     element sets   [v2] bond sets   [v6] run state   end marker "end-of-gdd"
//   binary only: the CRC-32 (IEEE 802.3, gzip's, by zlib) of every byte before it, 4 bytes
//            little-endian, so that no damaged byte goes unnoticed.
// Text: arrays are a count then the values. Doubles are written by the archive with
// max_digits10 significant digits (exact round trip); non-finite values (a text archive cannot
// read them back) are written as 0 and listed after the values as (index, IEEE-754 bits) pairs.
// Integers and enums are written as plain decimal numbers.
// Binary: a single integer is 8 bytes (signed or not as its type); a text its 8-byte length,
// then its bytes; an array its 8-byte count, a layout byte and its values in their own width
// (uint32 indices, one byte per flag, 8 per double): layout 0 holds every value, layout 1 one
// value that every entry has, bit for bit (a sample's zero velocities and responses, a bond
// set's uniform parameters: a sample's bond then takes about 110 bytes, against ~1 KB in text).
// Counts are bounded by the body's size, a uniform array's too: only a domain of more identical,
// coincident elements than its file has bytes would need more.
// A set is its name then its indices.
// Fields go through the archive one by one (no Boost class serializers), so the archive holds
// no class-information or tracking tokens; the format version is the first line's and the
// archive's first number, and each field list below says which version added what. Boost's own
// header (library version 18 for Boost 1.74) is checked: a newer Boost's text file, and a
// binary file from another Boost or another kind of machine, are refused.
// Load reads the whole file, then bounds every count by the text's size, range-checks every
// integer, requires the end marker and nothing but white space after it, and validates the
// domain (array lengths, bond ends, enums, set indices): any defect is a Util::Error naming the
// file. A gzip file must be a single member whose footer (CRC-32 and size) matches.
//
// Format versions
//   1: units, clock, iteration; every ElementArrays array except `material`; every BondArrays
//      array; element sets. (tests/dem/data/chain_v1.gdd is a version 1 file.)
//   2: the EnergyAccount, element `material`, bond sets. Loading a version 1 file gives a zero
//      EnergyAccount, material 0 for every element and no bond sets.
//   3: bond and contact laws. The bond array `kind` becomes `law` (an id into the law table),
//      the eight beam/spring parameter arrays after restLength leave the bond arrays, and
//      after them comes the law table: a count, then per law its registered name, its column
//      count and its named columns (name, then the array). Versions 1 and 2 load with kind 1 as the
//      Beam law and kind 2 as the Spring law (its stiffness was the `axial` array).
//      Contacts: `contact.kind` becomes `contact.law`, an id into the contact law names that
//      follow the contact arrays, and `contact.tangent` (dF/d(overlap)) follows normalForce;
//      version 2 contacts load with kind 0 as LinearSpring and 1 as Hertz. The bond array
//      `releaseLength` (progressive rupture) ends the bond arrays; older files load it as 0.
//   4: the material table after the element arrays (material.name, material.youngModulus,
//      material.poissonRatio, material.density; element `material` k > 0 is its row k - 1),
//      plane elements (shape 1: radius 0, infinite mass and inertia), and the contacts'
//      friction springs and forces (contact.shear, contact.tangentialForce, after
//      contact.normal). Older files load with no materials and unstretched springs.
//   5: the periodicity after the material table: `periodic` (three 0/1 flags, x y z) and
//      `periodic.box` (the lower corner, then the three periods). Older files load aperiodic.
//   6: the run state after the bond sets: a count (0 in a sample), then per record its key and
//      its named number arrays, integer arrays and texts, each group a count then name and
//      value pairs (a checkpoint of `granoo run --checkpoint-every`, docs/checkpoint.md).
//   7: the binary encoding (the default) and its CRC-32; in both encodings, a flag after each
//      bond law column's name: 1 for a derived column holding its derivation, whose values are
//      left out (recomputed on load).

namespace DEM {

namespace {

constexpr const char* Magic = "GranOO-gdd";
constexpr const char* EndMarker = "end-of-gdd";
constexpr const char* Units = "SI";
constexpr std::string_view ArchiveSignature = "22 serialization::archive ";
constexpr unsigned WriteVersion = DomainFile::CurrentVersion;
constexpr unsigned FirstBinaryVersion = 7;
constexpr std::string_view BinaryTag = " binary";

using Gdd::FormatError;
using Encoding = DomainFile::Encoding;

// The bytes an encoder would produce, without producing them (DomainFile::EstimatedSize):
// exact for the binary encoding; for the text one, a double counts 25 characters.
class ByteCount : public Gdd::FieldWriter<ByteCount> {
public:
  ByteCount(Encoding encoding, DomainFile::Estimate estimate)
      : binary_(encoding == Encoding::Binary),
        running_(estimate == DomainFile::Estimate::Running) {}
  double bytes = 0.;

  template <class T>
  void Integer(const std::string&, const T& value) {
    bytes += binary_ ? 8. : Digits(static_cast<double>(value));
  }
  void Text(const std::string&, const std::string& text) {
    bytes += static_cast<double>(text.size()) + (binary_ ? 8. : 21.);
  }
  void Doubles(const std::string& name, const std::vector<double>& values) {
    if (binary_) return Integers(name, values);
    bytes += 25. * static_cast<double>(values.size()) + 4.; // "-1.23456789012345678e-05 "
  }
  template <class T>
  void Integers(const std::string&, const std::vector<T>& values) {
    if (binary_) {
      const bool uniform = !running_ && Gdd::BinaryWriter::Uniform(values);
      bytes += 9. + static_cast<double>(sizeof(T) * (uniform ? 1 : values.size()));
      return;
    }
    bytes += 21.;
    for (const T& v : values) bytes += Digits(static_cast<double>(v));
  }

private:
  static double Digits(double v) { return v < 10. ? 2. : std::floor(std::log10(v)) + 2.; }
  bool binary_, running_;
};
// ------------------------------------------------------------- size check (validation pass)

// Visits the arrays like Writer/Reader and records the first one whose length differs.
class SizeCheck {
public:
  SizeCheck(const char* what, std::size_t expected) : what_(what), expected_(expected) {}

  template <class T>
  void Integers(const std::string& name, const std::vector<T>& v) { Check(name, v.size()); }
  void Doubles(const std::string& name, const std::vector<double>& v) { Check(name, v.size()); }
  void Texts(const std::string&, const std::vector<std::string>&) {} // not per-contact

private:
  void Check(const std::string& name, std::size_t size) {
    if (size != expected_)
      throw FormatError(std::string(what_) + " array '" + name + "' has " +
                        std::to_string(size) + " entries, expected " + std::to_string(expected_));
  }
  const char* what_;
  std::size_t expected_;
};

// ---------------------------------------------------------------- field lists (per version)

template <class IO, class A>
void Vec3(IO& io, const std::string& name, A& a) {
  io.Doubles(name + ".x", a.x);
  io.Doubles(name + ".y", a.y);
  io.Doubles(name + ".z", a.z);
}

template <class IO, class A>
void Quaternion(IO& io, const std::string& name, A& a) {
  io.Doubles(name + ".w", a.w);
  io.Doubles(name + ".x", a.x);
  io.Doubles(name + ".y", a.y);
  io.Doubles(name + ".z", a.z);
}

template <class IO, class E>
void VisitElements(IO& io, E& e, unsigned version) {
  Vec3(io, "position", e.position);
  Quaternion(io, "orientation", e.orientation);
  Vec3(io, "velocity", e.velocity);
  Vec3(io, "angularVelocity", e.angularVelocity);
  Vec3(io, "acceleration", e.acceleration);
  Vec3(io, "angularAcceleration", e.angularAcceleration);
  Vec3(io, "force", e.force);
  Vec3(io, "torque", e.torque);
  Vec3(io, "initialPosition", e.initialPosition);
  Quaternion(io, "initialOrientation", e.initialOrientation);
  io.Doubles("radius", e.radius);
  io.Doubles("density", e.density);
  io.Doubles("mass", e.mass);
  io.Doubles("inertia", e.inertia);
  if (version >= 2) io.Integers("material", e.material);
  io.Integers("shape", e.shape);
}

// The per-bond parameter columns of the Beam and Spring laws, which versions 1 and 2 stored
// for every bond after the rest length, whatever its kind (0 Plain, 1 Beam, 2 Spring).
struct LegacyBondColumns {
  static constexpr const char* Names[] = {"youngModulus", "poissonRatio", "beamRadius",
                                          "failureStress", "axial",        "bending",
                                          "shear",        "torsion"};
  std::vector<double> values[8];
};

template <class IO, class B>
void VisitBonds(IO& io, B& b, unsigned version, LegacyBondColumns* legacy = nullptr) {
  io.Integers("first", b.first);
  io.Integers("second", b.second);
  io.Integers(version >= 3 ? "law" : "kind", b.law);
  Vec3(io, "axis1", b.axis1);
  Vec3(io, "axis2", b.axis2);
  Vec3(io, "reference1", b.reference1);
  Vec3(io, "reference2", b.reference2);
  io.Doubles("restLength", b.restLength);
  if (version < 3)
    for (int k = 0; k < 8; ++k) io.Doubles(LegacyBondColumns::Names[k], legacy->values[k]);
  Vec3(io, "force1", b.force1);
  Vec3(io, "torque1", b.torque1);
  Vec3(io, "torque2", b.torque2);
  io.Doubles("axialForce", b.axialForce);
  io.Doubles("stressRatio", b.stressRatio);
  io.Integers("broken", b.broken);
  io.Integers("brokenIteration", b.brokenIteration);
  io.Doubles("brokenTime", b.brokenTime);
  Vec3(io, "brokenPosition", b.brokenPosition);
  if (version >= 3) io.Doubles("releaseLength", b.releaseLength);
}

// Version 3 on: the bond laws by name, each followed by its named parameter columns; from
// version 7 each column's name is followed by a flag, 1 for a derived column that holds its
// derivation (BondLaw::IsDerived), whose values are then left out.
template <class IO>
void VisitLaws(IO& w, const BondArrays& b) {
  w.Integer("bond law count", static_cast<std::uint64_t>(b.laws.Size() - 1));
  for (std::uint8_t id = 1; id < b.laws.Size(); ++id) {
    const BondLaw& law = b.laws.Get(id);
    w.Text("bond law", b.laws.Name(id));
    w.Integer("bond law columns", static_cast<std::uint64_t>(law.ColumnCount()));
    for (std::size_t c = 0; c < law.ColumnCount(); ++c) {
      w.Text("bond law column", law.ColumnName(c));
      const bool derived = law.IsDerived(c) && law.HoldsDerivation(c, b, id);
      w.Integer("bond law column derived", static_cast<std::uint8_t>(derived ? 1 : 0));
      if (!derived) w.Doubles(law.ColumnName(c), law.Column(c));
    }
  }
}

// The columns of law `id` (a law of this program) that a file holds, from version 3.
template <class R>
void ReadLawColumns(R& r, BondArrays& b, std::uint8_t id, unsigned version) {
  BondLaw& law = b.laws.Get(id);
  const std::string& name = b.laws.Name(id);
  std::uint64_t columns = 0;
  r.Integer("bond law columns", columns);
  if (columns > law.ColumnCount())
    throw FormatError("its bond law '" + name + "' has " + std::to_string(columns) +
                      " columns; this program's has " + std::to_string(law.ColumnCount()));
  std::vector<std::size_t> derived;
  for (std::size_t c = 0; c < columns; ++c) {
    std::string column;
    r.Text("bond law column", column);
    if (column != law.ColumnName(c))
      throw FormatError("its bond law '" + name + "' has a column '" + column + "' where '" +
                        law.ColumnName(c) + "' is expected");
    bool isDerived = false;
    if (version >= 7) r.Integer("bond law column derived", isDerived);
    if (isDerived && !law.IsDerived(c))
      throw FormatError("its bond law '" + name + "' marks column '" + column +
                        "' derived, which this program's does not derive");
    if (isDerived)
      derived.push_back(c);
    else
      r.Doubles(name + "." + column, law.Column(c));
  }
  // A file written before the law gained a column holds its first columns only: the
  // others take 0, the value that keeps the law as it was (e.g. Beam's BendingSection).
  for (std::size_t c = columns; c < law.ColumnCount(); ++c) law.Column(c).assign(b.Size(), 0.);
  if (derived.empty()) return;
  for (std::size_t c = 0; c < law.ColumnCount(); ++c)
    if (law.Column(c).size() != b.Size() && !law.IsDerived(c))
      throw FormatError("its bond law '" + name + "' column '" + law.ColumnName(c) + "' has " +
                        std::to_string(law.Column(c).size()) + " entries, expected " +
                        std::to_string(b.Size()));
  if (b.law.size() != b.Size() || b.restLength.size() != b.Size())
    throw FormatError("its bond arrays differ in length");
  for (std::size_t c : derived) {
    law.Column(c).resize(b.Size());
    law.RestoreDerivation(c, b, id);
  }
}

template <class R>
void VisitLaws(R& r, BondArrays& b, unsigned version) { // readers (the overload above: writers)
  std::uint64_t count = 0;
  r.Integer("bond law count", count);
  if (count >= BondLawTable::NotFound) throw FormatError("holds too many bond laws");
  for (std::uint64_t k = 0; k < count; ++k) {
    std::string name;
    r.Text("bond law", name);
    if (!BondLawFactory::Instance().Has(name) || b.laws.Find(name) != BondLawTable::NotFound)
      throw FormatError(
          "uses the bond law '" + name + "', " +
              (BondLawFactory::Instance().Has(name) ? "twice" : "unknown to this program"),
          "the law is registered by the plugin library that defines it: run a program built "
          "with that library (`granoo plugins` lists the known laws)");
    ReadLawColumns(r, b, b.laws.Require(name, 0), version);
  }
}

// Versions 1 and 2: kinds 1 (Beam) and 2 (Spring) become the laws of those names.
void ConvertLegacyKinds(BondArrays& b, LegacyBondColumns& legacy) {
  const std::size_t m = b.Size();
  for (const auto& column : legacy.values)
    if (column.size() != m) throw FormatError("a bond parameter array has the wrong length");
  if (b.law.size() != m) throw FormatError("its bond kinds have the wrong length");
  std::uint8_t beam = BondLawTable::NotFound, spring = BondLawTable::NotFound;
  for (std::size_t i = 0; i < m; ++i) {
    if (b.law[i] > 2)
      throw FormatError("bond " + std::to_string(i) + " has an unknown kind " +
                        std::to_string(unsigned(b.law[i])));
    if (b.law[i] == 1 && beam == BondLawTable::NotFound) beam = b.laws.Require("Beam", m);
    if (b.law[i] == 2 && spring == BondLawTable::NotFound) spring = b.laws.Require("Spring", m);
  }
  for (std::size_t i = 0; i < m; ++i) {
    if (b.law[i] == 1) {
      BondLaw& law = b.laws.Get(beam);
      for (int k = 0; k < 8; ++k) law.Column(k)[i] = legacy.values[k][i];
      b.law[i] = beam;
    } else if (b.law[i] == 2) {
      b.laws.Get(spring).Column(SpringLaw::Stiffness)[i] = legacy.values[4][i]; // "axial"
      b.law[i] = spring;
    }
  }
}

template <class IO, class C>
void VisitContacts(IO& io, C& c, unsigned version) {
  io.Integers("contact.first", c.first);
  io.Integers("contact.second", c.second);
  io.Integers(version >= 3 ? "contact.law" : "contact.kind", c.law);
  io.Doubles("contact.overlap", c.overlap);
  io.Doubles("contact.stiffness", c.stiffness);
  io.Doubles("contact.damping", c.damping);
  io.Doubles("contact.normalForce", c.normalForce);
  if (version >= 3) io.Doubles("contact.tangent", c.tangent);
  Vec3(io, "contact.normal", c.normal);
  if (version >= 4) {
    Vec3(io, "contact.shear", c.shear);
    Vec3(io, "contact.tangentialForce", c.tangentialForce);
  }
  if (version >= 3) io.Texts("contact law", c.lawNames);
}

// The material table as four columns (names, E, nu, rho).
template <class IO, class E>
void VisitMaterials(IO& io, E& e) {
  std::vector<std::string> names;
  std::vector<double> young, poisson, density;
  for (const Material& m : e.materials) {
    names.push_back(m.name);
    young.push_back(m.youngModulus);
    poisson.push_back(m.poissonRatio);
    density.push_back(m.density);
  }
  io.Texts("material.name", names);
  io.Doubles("material.youngModulus", young);
  io.Doubles("material.poissonRatio", poisson);
  io.Doubles("material.density", density);
  if constexpr (!std::is_const_v<E>) {
    if (young.size() != names.size() || poisson.size() != names.size() ||
        density.size() != names.size())
      throw FormatError("the columns of its material table differ in length");
    e.materials.clear();
    for (std::size_t k = 0; k < names.size(); ++k)
      e.materials.push_back({names[k], young[k], poisson[k], density[k]});
  }
}

// The periodic axes as three flags, and the box as its lower corner then its periods.
template <class IO, class E>
void VisitPeriodicity(IO& io, E& e) {
  std::vector<std::uint8_t> axes;
  std::vector<double> box;
  for (int a = 0; a < 3; ++a) axes.push_back(e.periodicity.periodic[a] ? 1 : 0);
  for (int a = 0; a < 3; ++a) box.push_back(e.periodicity.lower[a]);
  for (int a = 0; a < 3; ++a) box.push_back(e.periodicity.length[a]);
  io.Integers("periodic", axes);
  io.Doubles("periodic.box", box);
  if constexpr (!std::is_const_v<E>) {
    if (axes.size() != 3 || box.size() != 6)
      throw FormatError("its periodicity needs 3 flags and 6 box values");
    for (int a = 0; a < 3; ++a) {
      if (axes[a] > 1) throw FormatError("its periodic flags must be 0 or 1");
      e.periodicity.periodic[a] = axes[a] == 1;
      e.periodicity.lower[a] = box[a];
      e.periodicity.length[a] = box[3 + a];
    }
  }
}

// Version 2 contacts: kind 0 was the linear spring, 1 Hertz; their tangent is recomputed.
void ConvertLegacyContacts(ContactArrays& c) {
  const std::size_t n = c.Size();
  if (c.law.size() != n || c.stiffness.size() != n || c.overlap.size() != n)
    throw FormatError("its contact arrays differ in length");
  c.lawNames = {"LinearSpring", "Hertz"};
  c.tangent.resize(c.Size());
  for (std::size_t k = 0; k < c.Size(); ++k) {
    if (c.law[k] > 1) throw FormatError("contact " + std::to_string(k) + " has an unknown law");
    c.tangent[k] = c.law[k] == 0 ? c.stiffness[k] : 1.5 * c.stiffness[k] * std::sqrt(c.overlap[k]);
  }
}

// The archive's body between the units and the sets, for a const (Save) or mutable (Load)
// domain. The sets are written and read separately: loading creates them through the domain.
template <class IO, class D>
void VisitState(IO& io, D& d, unsigned version) {
  io.Scalars("clock", d.time, d.timeStep);
  io.Integer("iteration", d.iteration);
  if (version >= 2) {
    auto& en = d.energy;
    io.Scalars("energy", en.kineticLinear, en.kineticAngular, en.tension, en.bending, en.torsion,
               en.spring, en.externalWork);
    std::uint8_t known = (d.linearAccelerationKnown ? 1 : 0) | (d.angularAccelerationKnown ? 2 : 0);
    io.Integer("accelerations known", known);
    if constexpr (!std::is_const_v<D>) {
      d.linearAccelerationKnown = (known & 1) != 0;
      d.angularAccelerationKnown = (known & 2) != 0;
    }
  } else if constexpr (!std::is_const_v<D>) {
    // v1 did not record it: a sample that has run holds the accelerations of its last step.
    d.linearAccelerationKnown = d.angularAccelerationKnown = d.iteration > 0;
  }
  VisitElements(io, d.Elements(), version);
  if (version >= 4) VisitMaterials(io, d.Elements());
  if (version >= 5) VisitPeriodicity(io, d.Elements());
  if (version >= 3) {
    VisitBonds(io, d.Bonds(), version);
    if constexpr (std::is_const_v<D>)
      VisitLaws(io, d.Bonds());
    else
      VisitLaws(io, d.Bonds(), version);
  } else if constexpr (!std::is_const_v<D>) { // only Load meets an older version
    LegacyBondColumns legacy;
    VisitBonds(io, d.Bonds(), version, &legacy);
    ConvertLegacyKinds(d.Bonds(), legacy);
    d.Bonds().releaseLength.assign(d.Bonds().Size(), 0.);
  }
  if (version >= 2) VisitContacts(io, d.Contacts(), version);
  if constexpr (!std::is_const_v<D>) {
    if (version == 2) ConvertLegacyContacts(d.Contacts());
    if (version < 4) { // no friction before version 4
      d.Contacts().shear.Resize(d.Contacts().Size());
      d.Contacts().tangentialForce.Resize(d.Contacts().Size());
    }
  }
}

// Version 6 on: the records of a checkpoint's run state (none in a sample).
template <class W>
void WriteRunState(W& w, const RunState& state) {
  w.Integer("run state count", static_cast<std::uint64_t>(state.size()));
  for (const auto& [key, record] : state) {
    w.Text("run state", key);
    w.Integer("state numbers", static_cast<std::uint64_t>(record.doubles.size()));
    for (const auto& [name, values] : record.doubles) {
      w.Text("state name", name);
      w.Doubles(name, values);
    }
    w.Integer("state integers", static_cast<std::uint64_t>(record.integers.size()));
    for (const auto& [name, values] : record.integers) {
      w.Text("state name", name);
      w.Integers(name, values);
    }
    w.Integer("state texts", static_cast<std::uint64_t>(record.texts.size()));
    for (const auto& [name, text] : record.texts) {
      w.Text("state name", name);
      w.Text(name, text);
    }
  }
}

template <class R>
void ReadRunState(R& r, RunState& state) {
  std::uint64_t records = 0;
  r.Integer("run state count", records);
  const auto count = [&](const char* what) {
    std::uint64_t n = 0;
    r.Integer(what, n);
    return n;
  };
  const auto name = [&]() {
    std::string text;
    r.Text("state name", text);
    return text;
  };
  for (std::uint64_t k = 0; k < records; ++k) {
    std::string key;
    r.Text("run state", key);
    if (key.empty() || state.count(key)) throw FormatError("its run state repeats a key");
    StateRecord& record = state[key];
    for (std::uint64_t n = count("state numbers"); n > 0; --n) {
      const std::string field = name();
      r.Doubles(field, record.doubles[field]);
    }
    for (std::uint64_t n = count("state integers"); n > 0; --n) {
      const std::string field = name();
      r.Integers(field, record.integers[field]);
    }
    for (std::uint64_t n = count("state texts"); n > 0; --n) {
      const std::string field = name();
      r.Text(field, record.texts[field]);
    }
  }
}

// ------------------------------------------------------------------------ physical checks

constexpr const char* PhysicsHint =
    "a run that went unstable, or an edited or damaged file: restore a good copy or re-cook "
    "the sample";

bool Finite(const Vec3Array& a, std::size_t i) {
  return std::isfinite(a.x[i]) && std::isfinite(a.y[i]) && std::isfinite(a.z[i]);
}

bool Finite(const QuaternionArray& q, std::size_t i) {
  return std::isfinite(q.w[i]) && std::isfinite(q.x[i]) && std::isfinite(q.y[i]) &&
         std::isfinite(q.z[i]);
}

std::string Show(double v) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(12);
  out << v;
  return out.str();
}

bool Near(double value, double reference, double tolerance) {
  return std::abs(value - reference) <= tolerance * std::abs(reference);
}

std::string What(const char* kind, std::size_t i) { return kind + (" " + std::to_string(i)); }

// The state of element i is finite, its orientations unit quaternions (to 1e-9), and a
// sphere's radius, density, mass and inertia positive and consistent (m = rho 4/3 pi r^3,
// I = 2/5 m r^2, and the density of its material, to 1e-9).
void CheckElement(const ElementArrays& e, std::size_t i) {
  const std::pair<const char*, const Vec3Array*> vectors[] = {
      {"position", &e.position},
      {"velocity", &e.velocity},
      {"angular velocity", &e.angularVelocity},
      {"acceleration", &e.acceleration},
      {"angular acceleration", &e.angularAcceleration},
      {"force", &e.force},
      {"torque", &e.torque},
      {"initial position", &e.initialPosition}};
  for (const auto& [name, array] : vectors)
    if (!Finite(*array, i))
      throw FormatError(What("element", i) + " has a non-finite " + name, PhysicsHint);
  const std::pair<const char*, const QuaternionArray*> rotations[] = {
      {"orientation", &e.orientation}, {"initial orientation", &e.initialOrientation}};
  for (const auto& [name, q] : rotations) {
    const double norm = std::sqrt(q->w[i] * q->w[i] + q->x[i] * q->x[i] + q->y[i] * q->y[i] +
                                  q->z[i] * q->z[i]);
    if (!Finite(*q, i) || !(std::abs(norm - 1.) <= 1e-9))
      throw FormatError(What("element", i) + " has an " + name + " quaternion of norm " +
                            Show(norm) + ", not 1 (to 1e-9)",
                        PhysicsHint);
  }
  if (e.shape[i] != ElementShape::Sphere) return;
  const double r = e.radius[i], rho = e.density[i], m = e.mass[i];
  if (!(r > 0.) || !std::isfinite(r) || !(rho > 0.) || !std::isfinite(rho))
    throw FormatError(What("element", i) + " has radius " + Show(r) + " m and density " +
                          Show(rho) + " kg/m^3: both must be positive and finite",
                      PhysicsHint);
  if (!Near(m, rho * 4. / 3. * M_PI * r * r * r, 1e-9) ||
      !Near(e.inertia[i], 0.4 * m * r * r, 1e-9))
    throw FormatError(What("element", i) + " has mass " + Show(m) + " kg and inertia " +
                          Show(e.inertia[i]) +
                          " kg m^2, not those of a sphere of its radius and density",
                      PhysicsHint);
  if (e.material[i] != 0 && !Near(rho, e.materials[e.material[i] - 1].density, 1e-9))
    throw FormatError(What("element", i) + " has density " + Show(rho) +
                          " kg/m^3, not that of its material '" +
                          e.materials[e.material[i] - 1].name + "'",
                      PhysicsHint);
}

// Positive, finite rest lengths, and finite law parameters for the bonds of each law: one
// bad bond would make every energy and force sum NaN.
void CheckBonds(const BondArrays& b) {
  for (std::size_t i = 0; i < b.Size(); ++i)
    if (!(b.restLength[i] > 0.) || !std::isfinite(b.restLength[i]))
      throw FormatError(What("bond", i) + " has rest length " + Show(b.restLength[i]) +
                            " m: it must be positive and finite",
                        PhysicsHint);
  for (std::size_t id = 1; id < b.laws.Size(); ++id) {
    const BondLaw& law = b.laws.Get(static_cast<std::uint8_t>(id));
    for (std::size_t c = 0; c < law.ColumnCount(); ++c)
      for (std::size_t i = 0; i < b.Size(); ++i)
        if (b.law[i] == id && !std::isfinite(law.Column(c)[i]))
          throw FormatError(What("bond", i) + " has a non-finite " +
                                b.laws.Name(static_cast<std::uint8_t>(id)) + " parameter '" +
                                law.ColumnName(c) + "'",
                            PhysicsHint);
  }
}

// Everything Load must find consistent in memory (whatever the file's version), and Save
// refuses to write otherwise.
void Validate(const DiscreteDomain& d) {
  const unsigned version = DomainFile::CurrentVersion;
  const ElementArrays& e = d.Elements();
  const BondArrays& b = d.Bonds();
  const std::size_t n = e.Size(), m = b.Size();
  constexpr std::size_t maxIndex = std::numeric_limits<std::uint32_t>::max();
  if (n > maxIndex || m > maxIndex)
    throw FormatError("too many elements or bonds for 32-bit indices");
  SizeCheck elementSizes("element", n);
  VisitElements(elementSizes, e, version);
  SizeCheck bondSizes("bond", m);
  VisitBonds(bondSizes, b, version);
  for (std::size_t id = 1; id < b.laws.Size(); ++id) {
    const BondLaw& law = b.laws.Get(static_cast<std::uint8_t>(id));
    for (std::size_t c = 0; c < law.ColumnCount(); ++c)
      bondSizes.Doubles(b.laws.Name(static_cast<std::uint8_t>(id)) + "." + law.ColumnName(c),
                        law.Column(c));
  }

  for (std::size_t i = 0; i < n; ++i) {
    if (static_cast<unsigned>(e.shape[i]) > static_cast<unsigned>(ElementShape::Plane))
      throw FormatError("element " + std::to_string(i) + " has an unknown shape " +
                            std::to_string(static_cast<unsigned>(e.shape[i])),
                        "this build simulates spheres (0) and planes (1)");
    const double infinite = std::numeric_limits<double>::infinity();
    if (e.shape[i] == ElementShape::Plane &&
        !(e.radius[i] == 0. && e.mass[i] == infinite && e.inertia[i] == infinite))
      throw FormatError("element " + std::to_string(i) + " is a plane with radius " +
                            std::to_string(e.radius[i]) + " and a finite mass or inertia",
                        "a plane has radius 0 and infinite mass and inertia (its motion is "
                        "imposed): this build cannot simulate it otherwise");
    if (e.material[i] > e.materials.size())
      throw FormatError("element " + std::to_string(i) + " has material " +
                        std::to_string(e.material[i]) + " but the file defines " +
                        std::to_string(e.materials.size()) + " materials");
  }
  for (const Material& material : e.materials)
    if (const std::string defect = material.Defect(); !defect.empty())
      throw FormatError("material '" + material.name + "': " + defect);
  if (const std::string defect = e.periodicity.Defect(); !defect.empty())
    throw FormatError("its periodicity is not usable: " + defect);
  for (std::size_t i = 0; i < m; ++i) {
    if (b.first[i] >= n || b.second[i] >= n)
      throw FormatError("bond " + std::to_string(i) + " ties elements " +
                        std::to_string(b.first[i]) + " and " + std::to_string(b.second[i]) +
                        ", out of range (" + std::to_string(n) + " elements)");
    if (b.first[i] == b.second[i])
      throw FormatError("bond " + std::to_string(i) + " ties element " +
                        std::to_string(b.first[i]) + " to itself");
    if (b.law[i] >= b.laws.Size())
      throw FormatError("bond " + std::to_string(i) + " has an unknown law id " +
                        std::to_string(static_cast<unsigned>(b.law[i])) + " (" +
                        std::to_string(b.laws.Size() - 1) + " laws)");
    if (b.broken[i] > 1)
      throw FormatError("bond " + std::to_string(i) + " has a broken flag " +
                        std::to_string(b.broken[i]) + " (0 or 1 expected)");
  }
  const ContactArrays& c = d.Contacts();
  SizeCheck contactSizes("contact", c.Size());
  VisitContacts(contactSizes, c, version);
  for (std::size_t i = 0; i < c.Size(); ++i) {
    if (c.first[i] >= n || c.second[i] >= n || c.first[i] == c.second[i])
      throw FormatError("contact " + std::to_string(i) + " joins elements " +
                        std::to_string(c.first[i]) + " and " + std::to_string(c.second[i]) +
                        " (" + std::to_string(n) + " elements)");
    if (c.law[i] >= c.lawNames.size())
      throw FormatError("contact " + std::to_string(i) + " has an unknown law id " +
                        std::to_string(static_cast<unsigned>(c.law[i])));
  }
  auto checkSets = [](const auto& sets, std::size_t count, const char* what) {
    for (const auto& [id, set] : sets)
      for (auto i : set.Items())
        if (i >= count)
          throw FormatError(std::string(what) + " set '" + id + "' holds index " +
                            std::to_string(i) + ", out of range (" + std::to_string(count) +
                            " " + what + "s)");
  };
  checkSets(d.ElementSets(), n, "element");
  checkSets(d.BondSets(), m, "bond");
  for (std::size_t i = 0; i < n; ++i) CheckElement(e, i);
  CheckBonds(b);
}

// ------------------------------------------------------------------------- byte transport

Util::SourceLocation At(const std::string& path) {
  Util::SourceLocation where;
  where.file = path;
  return where;
}

bool IsGzip(const std::string& bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

std::string Compress(const std::string& plain) {
  namespace io = boost::iostreams;
  std::string out;
  io::gzip_params params(io::gzip::default_compression); // no name, no comment, MTIME 0
  io::filtering_ostream stream;
  stream.push(io::gzip_compressor(params));
  stream.push(io::back_inserter(out));
  stream.exceptions(std::ios_base::badbit | std::ios_base::failbit); // once complete
  stream.write(plain.data(), static_cast<std::streamsize>(plain.size()));
  stream.reset(); // flushes and writes the footer
  return out;
}

std::string Decompress(const std::string& compressed) {
  namespace io = boost::iostreams;
  std::string out;
  io::filtering_istream stream;
  stream.push(io::gzip_decompressor());
  stream.push(io::array_source(compressed.data(), compressed.size()));
  stream.exceptions(std::ios_base::badbit); // once complete; reports gzip errors
  char buffer[1 << 16];
  while (stream.read(buffer, sizeof buffer) || stream.gcount() > 0)
    out.append(buffer, static_cast<std::size_t>(stream.gcount()));
  if (!stream.eof()) throw FormatError("the gzip stream ends unexpectedly");
  // Boost checks the footer's CRC-32 but not its ISIZE (the plain size modulo 2^32); check it
  // too, so that no byte of a (single-member) gzip file can be damaged unnoticed.
  const auto byte = [&](std::size_t i) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(compressed[i]));
  };
  const std::size_t n = compressed.size();
  const std::uint32_t isize =
      byte(n - 4) | byte(n - 3) << 8 | byte(n - 2) << 16 | byte(n - 1) << 24;
  if (isize != static_cast<std::uint32_t>(out.size()))
    throw FormatError("its gzip footer gives a size of " + std::to_string(isize) +
                      " bytes, but it holds " + std::to_string(out.size()));
  return out;
}

std::string ReadFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    throw Util::Error("cannot open: " + std::string(std::strerror(err)), At(path),
                      err == ENOENT ? "check the SampleFile path, or run cooker to build the sample"
                                    : "check the file's permissions");
  }
  struct stat info {};
  if (::fstat(fd, &info) == 0 && S_ISDIR(info.st_mode)) {
    ::close(fd);
    throw Util::Error("is a directory, not a .gdd file", At(path),
                      "check the SampleFile path, or run cooker to build the sample");
  }
  // The file's bytes and the arrays (text: with the archive's copy, 8 bytes per 25 characters;
  // binary: about the file's size): at most 2.5 times the file, refused up front when the
  // memory is not there.
  try {
    Util::ResourceLimits::RequireMemory(2.5 * static_cast<double>(info.st_size), "loading it",
                                        "load it on a larger machine");
  } catch (const Util::Error& e) {
    ::close(fd);
    throw Util::Error(e.Message(), At(path), e.Hint());
  }
  std::string bytes;
  if (info.st_size > 0) {
    bytes.reserve(static_cast<std::size_t>(info.st_size));
    Gdd::AdviseHugePages(bytes.data(), static_cast<std::size_t>(info.st_size));
  }
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got == 0) break;
    if (got < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw Util::Error("cannot read: " + std::string(std::strerror(err)), At(path),
                        "check the disk or the network file system");
    }
    bytes.append(buffer, static_cast<std::size_t>(got));
  }
  ::close(fd);
  return bytes;
}

// The first line, "GranOO-gdd <version>\n" for text, "GranOO-gdd <version> binary\n" for binary.
struct MagicLine {
  unsigned version = 0;
  Encoding encoding = Encoding::Text;
  std::size_t end = 0; // where the archive starts
};

MagicLine ReadMagicLine(const std::string& plain) {
  const std::string prefix = std::string(Magic) + ' ';
  if (plain.empty()) throw FormatError("is empty, not a GranOO .gdd file");
  const auto newline = plain.find('\n');
  const std::string line = plain.substr(0, std::min(newline, std::size_t(64)));
  if (newline == std::string::npos && prefix.compare(0, plain.size(), plain) == 0)
    throw FormatError("is truncated (it ends inside its first line)");
  if (line.compare(0, prefix.size(), prefix) != 0)
    throw FormatError("is not a GranOO .gdd file (its first line is not '" + prefix +
                          "<version>')",
                      "give the path of a .gdd sample written by GranOO (cooker or SaveDomain)");
  MagicLine magic;
  std::string digits = line.substr(prefix.size());
  if (digits.size() > BinaryTag.size() &&
      digits.compare(digits.size() - BinaryTag.size(), BinaryTag.size(), BinaryTag) == 0) {
    digits.resize(digits.size() - BinaryTag.size());
    magic.encoding = Encoding::Binary;
  }
  if (newline == std::string::npos || newline > 64 || digits.empty() || digits.size() > 9 ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    throw FormatError("has a malformed first line '" + line + "'");
  magic.version = static_cast<unsigned>(std::stoul(digits));
  if (magic.version == 0) throw FormatError("has an invalid format version 0");
  if (magic.version > DomainFile::CurrentVersion)
    throw FormatError("was written by a newer GranOO (format version " + digits +
                          "; this build reads versions 1 to " +
                          std::to_string(DomainFile::CurrentVersion) + ")",
                      "upgrade GranOO to read this file");
  if (magic.encoding == Encoding::Binary && magic.version < FirstBinaryVersion)
    throw FormatError("has a malformed first line '" + line + "' (format version " + digits +
                      " has no binary encoding)");
  magic.end = newline + 1;
  return magic;
}

// What a Boost binary archive writes first (its signature and library version, the sizes of
// int, long, float and double, the byte order): a file whose header differs from this build's
// comes from another Boost or another kind of machine, and is refused before Boost reads it.
const std::string& BinaryArchiveHeader() {
  static const std::string header = [] {
    std::ostringstream out;
    { boost::archive::binary_oarchive ar(out); }
    return out.str();
  }();
  return header;
}

// zlib's CRC-32 (the one gzip uses), several times faster than a byte-wise table.
std::uint32_t Crc32(const char* data, std::size_t size) {
  uLong crc = crc32(0L, Z_NULL, 0);
  for (std::size_t done = 0; done < size;) {
    const auto chunk = static_cast<uInt>(std::min<std::size_t>(size - done, 1u << 30));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data + done), chunk);
    done += chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

std::string Hex(std::uint32_t value) {
  std::ostringstream out;
  out << std::hex << std::setw(8) << std::setfill('0') << value;
  return out.str();
}

// The binary archive's body (after its header, before the CRC-32 trailer), once the checksum
// of everything before the trailer holds.
std::string_view CheckedBinaryBody(const std::string& plain, std::size_t archiveStart) {
  const std::string& header = BinaryArchiveHeader();
  if (plain.size() < archiveStart + header.size() + 4)
    throw FormatError("is truncated (it ends inside its binary archive header)");
  const std::size_t end = plain.size() - 4;
  std::uint32_t stored = 0;
  for (int k = 3; k >= 0; --k) stored = stored << 8 | static_cast<unsigned char>(plain[end + k]);
  const std::uint32_t actual = Crc32(plain.data(), end);
  if (stored != actual)
    throw FormatError("is truncated or damaged: the CRC-32 of its content is " + Hex(actual) +
                      ", its trailer says " + Hex(stored));
  if (plain.compare(archiveStart, header.size(), header) != 0)
    throw FormatError("holds a binary archive of another Boost.Serialization or another kind "
                      "of machine (its archive header differs from this build's)",
                      "convert it to text with the build that wrote it (`granoo convert "
                      "--text`), which any build reads");
  return {plain.data() + archiveStart + header.size(), end - archiveStart - header.size()};
}

template <class W>
void WriteBody(W& w, const DiscreteDomain& domain, const RunState* runState) {
  w.Integer("format version", WriteVersion);
  w.Text("units", Units);
  VisitState(w, domain, WriteVersion);
  w.Sets("element set", domain.ElementSets());
  w.Sets("bond set", domain.BondSets());
  WriteRunState(w, runState ? *runState : RunState{});
  w.Text("end marker", EndMarker);
}

std::string MagicLineOf(Encoding encoding) {
  return std::string(Magic) + ' ' + std::to_string(WriteVersion) +
         (encoding == Encoding::Binary ? std::string(BinaryTag) : "") + '\n';
}

std::string EncodeText(const DiscreteDomain& domain, const RunState* runState) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << MagicLineOf(Encoding::Text);
  {
    boost::archive::text_oarchive ar(out);
    Gdd::TextWriter w(ar);
    WriteBody(w, domain, runState);
  } // the archive writes its final newline when destroyed
  if (!out) throw std::runtime_error("the archive stream failed");
  return out.str();
}

std::string EncodeBinary(const DiscreteDomain& domain, const RunState* runState) {
  namespace io = boost::iostreams;
  std::string bytes = MagicLineOf(Encoding::Binary);
  const auto size = static_cast<std::size_t>(DomainFile::EstimatedSize(domain)) + 64;
  bytes.reserve(size);
  Gdd::AdviseHugePages(bytes.data(), size);
  {
    io::stream_buffer<io::back_insert_device<std::string>> buffer(bytes);
    boost::archive::binary_oarchive ar(buffer);
    Gdd::BinaryWriter w(ar);
    WriteBody(w, domain, runState);
    buffer.pubsync();
  }
  const std::uint32_t crc = Crc32(bytes.data(), bytes.size());
  for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<char>(crc >> (8 * k) & 0xffu));
  return bytes;
}

template <class R>
DiscreteDomain ReadBody(R& r, unsigned version, RunState* runState) {
  unsigned archiveVersion = 0;
  r.Integer("format version", archiveVersion);
  if (archiveVersion != version)
    throw FormatError("its archive says format version " + std::to_string(archiveVersion) +
                      " but its first line says " + std::to_string(version));
  std::string units;
  r.Text("units", units);
  if (units != Units)
    throw FormatError("uses units '" + units + "'; only '" + Units + "' is supported");
  DiscreteDomain d;
  VisitState(r, d, version); // v1: energy stays zero
  if (version < 2) d.Elements().material.assign(d.Elements().Size(), 0);
  std::map<std::string, ElementSet> elementSets;
  r.Sets("element set", elementSets);
  for (auto& [id, set] : elementSets) d.CreateElementSet(id) = std::move(set);
  if (version >= 2) {
    std::map<std::string, BondSet> bondSets;
    r.Sets("bond set", bondSets);
    for (auto& [id, set] : bondSets) d.CreateBondSet(id) = std::move(set);
  }
  RunState state;
  if (version >= 6) ReadRunState(r, state);
  if (runState) *runState = std::move(state);
  std::string marker;
  r.Text("end marker", marker);
  if (marker != EndMarker) throw FormatError("its end marker is missing");
  return d;
}

// ReadBody, recording in `field` what it was reading when it failed.
template <class R>
DiscreteDomain ReadBody(R& r, unsigned version, RunState* runState, std::string& field) {
  try {
    return ReadBody(r, version, runState);
  } catch (...) {
    field = r.Field();
    throw;
  }
}

DiscreteDomain DecodeText(const std::string& plain, const MagicLine& magic, RunState* runState,
                          std::string& field) {
  // Boost reads its header's signature as a length and a text: a damaged length would make
  // it allocate that much (found by fuzzing), so the signature is checked first.
  field = "archive header";
  if (plain.compare(magic.end, ArchiveSignature.size(), ArchiveSignature) != 0)
    throw FormatError("has a damaged archive header (it does not start with '" +
                      std::string(ArchiveSignature) + "')");
  std::istringstream in(plain.substr(magic.end));
  in.imbue(std::locale::classic());
  boost::archive::text_iarchive ar(in);
  Gdd::TextReader r(ar, in, plain.size());
  DiscreteDomain d = ReadBody(r, magic.version, runState, field);
  in >> std::ws;
  if (in.peek() != std::char_traits<char>::eof())
    throw FormatError("has unexpected data after its end marker");
  return d;
}

DiscreteDomain DecodeBinary(const std::string& plain, const MagicLine& magic,
                            RunState* runState, std::string& field) {
  namespace io = boost::iostreams;
  field = "checksum";
  const std::string_view body = CheckedBinaryBody(plain, magic.end);
  io::stream_buffer<io::array_source> buffer(body.data(), body.size());
  boost::archive::binary_iarchive ar(buffer, boost::archive::no_header);
  Gdd::BinaryReader r(ar, body.size());
  DiscreteDomain d = ReadBody(r, magic.version, runState, field);
  if (r.BytesLeft() != 0) throw FormatError("has unexpected data after its end marker");
  return d;
}

} // namespace

// ------------------------------------------------------------------------------ interface

void DomainFile::Save(const DiscreteDomain& domain, const std::string& path,
                      Compression compression, const RunState* runState, Encoding encoding) {
  try {
    Validate(domain);
  } catch (const FormatError& e) {
    throw Util::Error("not saved: the domain is inconsistent: " + std::string(e.what()), At(path),
                      e.hint.empty() ? "a plugin left the element or bond arrays out of step"
                                     : e.hint);
  }
  std::string bytes;
  try {
    bytes = encoding == Encoding::Binary ? EncodeBinary(domain, runState)
                                         : EncodeText(domain, runState);
    if (compression == Compression::Gzip) bytes = Compress(bytes);
  } catch (const std::exception& e) {
    throw Util::Error("cannot encode the domain: " + std::string(e.what()), At(path),
                      "the machine may be short of memory");
  }
  Util::WriteFileAtomically(path, bytes);
}

double DomainFile::EstimatedSize(const DiscreteDomain& domain, Encoding encoding,
                                 Estimate estimate) {
  ByteCount count(encoding, estimate);
  WriteBody(count, domain, nullptr);
  const double frame = encoding == Encoding::Binary
                           ? static_cast<double>(BinaryArchiveHeader().size()) + 4. // CRC-32
                           : 40.; // archive header, final newline
  return count.bytes + static_cast<double>(MagicLineOf(encoding).size()) + frame;
}

DiscreteDomain DomainFile::Load(const std::string& path, RunState* runState) {
  std::string plain = ReadFile(path);
  const char* corruptHint =
      "the file is incomplete or damaged (interrupted write or copy, full disk); "
      "write it again or restore a copy";
  std::string field = "gzip data";
  try {
    if (IsGzip(plain)) plain = Decompress(plain);
    field = "first line";
    const MagicLine magic = ReadMagicLine(plain);
    DiscreteDomain d = magic.encoding == Encoding::Binary
                           ? DecodeBinary(plain, magic, runState, field)
                           : DecodeText(plain, magic, runState, field);
    Validate(d);
    return d;
  } catch (const Util::Error&) {
    throw;
  } catch (const FormatError& e) {
    throw Util::Error(e.what(), At(path), e.hint.empty() ? corruptHint : e.hint);
  } catch (const boost::archive::archive_exception& e) {
    if (e.code == boost::archive::archive_exception::unsupported_version)
      throw Util::Error("was written by a newer Boost.Serialization than this build's", At(path),
                        "upgrade Boost or re-save the file with this GranOO build");
    throw Util::Error("is truncated or corrupted (reading '" + field + "': " + e.what() + ")",
                      At(path), corruptHint);
  } catch (const std::exception& e) {
    throw Util::Error("is truncated or corrupted (reading '" + field + "': " + e.what() + ")",
                      At(path), corruptHint);
  }
}

} // namespace DEM
