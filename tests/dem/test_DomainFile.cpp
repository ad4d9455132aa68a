// .gdd persistence (thesis §2.4.2): round trips in both encodings, byte identity, the binary
// layout's size, version 1 compatibility, errors on missing, foreign, newer, truncated and
// corrupted files, and atomic writes.
#include "GranOO/DEM/BeamLaw.hpp"
#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/DEM/SpringLaw.hpp"

#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/ResourceLimits.hpp"

#include "SmallFileSystem.hpp"

#include <boost/crc.hpp>
#include <boost/iostreams/device/back_inserter.hpp>
#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <gtest/gtest.h>

#include <iomanip>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <typeinfo>
#include <vector>

namespace fs = std::filesystem;
using DEM::DiscreteDomain;
using DEM::DomainFile;
using DEM::ElementShape;
using Compression = DEM::DomainFile::Compression;
using Encoding = DEM::DomainFile::Encoding;

namespace {

const std::string SampleV1 = std::string(GRANOO_TEST_DATA_DIR) + "/chain_v1.gdd";

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Writes a fresh file (removing the old one first: ext4 flushes a truncated-and-rewritten file
// on close, which would make the many-cut tests slow).
void WriteBytes(const std::string& path, const std::string& bytes) {
  std::error_code ec;
  fs::remove(path, ec);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

std::string Gzip(const std::string& plain) {
  namespace io = boost::iostreams;
  std::string out;
  io::filtering_ostream stream;
  stream.push(io::gzip_compressor());
  stream.push(io::back_inserter(out));
  stream << plain;
  stream.reset();
  return out;
}

constexpr Encoding Encodings[] = {Encoding::Binary, Encoding::Text};

const char* NameOf(Encoding encoding) { return encoding == Encoding::Binary ? "binary" : "text"; }

void SaveText(const DiscreteDomain& d, const std::string& path) {
  DomainFile::Save(d, path, Compression::None, nullptr, Encoding::Text);
}

// A binary file's last four bytes: the CRC-32 of the others, little-endian.
void FixCrc(std::string& bytes) {
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), bytes.size() - 4);
  for (int k = 0; k < 4; ++k)
    bytes[bytes.size() - 4 + k] = static_cast<char>(crc.checksum() >> (8 * k) & 0xffu);
}

std::uint64_t Bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Bitwise equality (NaN payloads and signed zeros included), reporting the first difference.
void ExpectSameBits(const std::vector<double>& a, const std::vector<double>& b,
                    const std::string& name) {
  ASSERT_EQ(a.size(), b.size()) << name;
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_EQ(Bits(a[i]), Bits(b[i])) << name << "[" << i << "]: " << a[i] << " vs " << b[i];
}

void ExpectSameBits(const DEM::Vec3Array& a, const DEM::Vec3Array& b, const std::string& name) {
  ExpectSameBits(a.x, b.x, name + ".x");
  ExpectSameBits(a.y, b.y, name + ".y");
  ExpectSameBits(a.z, b.z, name + ".z");
}

void ExpectSameBits(const DEM::QuaternionArray& a, const DEM::QuaternionArray& b,
                    const std::string& name) {
  ExpectSameBits(a.w, b.w, name + ".w");
  ExpectSameBits(a.x, b.x, name + ".x");
  ExpectSameBits(a.y, b.y, name + ".y");
  ExpectSameBits(a.z, b.z, name + ".z");
}

// Every stored field, including those DiscreteDomain::operator== leaves out (loads, last bond
// response, energy account).
void ExpectIdentical(const DiscreteDomain& a, const DiscreteDomain& b) {
  const auto &ea = a.Elements(), &eb = b.Elements();
  ExpectSameBits(ea.position, eb.position, "position");
  ExpectSameBits(ea.orientation, eb.orientation, "orientation");
  ExpectSameBits(ea.velocity, eb.velocity, "velocity");
  ExpectSameBits(ea.angularVelocity, eb.angularVelocity, "angularVelocity");
  ExpectSameBits(ea.acceleration, eb.acceleration, "acceleration");
  ExpectSameBits(ea.angularAcceleration, eb.angularAcceleration, "angularAcceleration");
  ExpectSameBits(ea.force, eb.force, "force");
  ExpectSameBits(ea.torque, eb.torque, "torque");
  ExpectSameBits(ea.initialPosition, eb.initialPosition, "initialPosition");
  ExpectSameBits(ea.initialOrientation, eb.initialOrientation, "initialOrientation");
  ExpectSameBits(ea.radius, eb.radius, "radius");
  ExpectSameBits(ea.density, eb.density, "density");
  ExpectSameBits(ea.mass, eb.mass, "mass");
  ExpectSameBits(ea.inertia, eb.inertia, "inertia");
  EXPECT_EQ(ea.material, eb.material);
  EXPECT_EQ(ea.shape, eb.shape);

  const auto &ba = a.Bonds(), &bb = b.Bonds();
  EXPECT_EQ(ba.first, bb.first);
  EXPECT_EQ(ba.second, bb.second);
  EXPECT_EQ(ba.law, bb.law);
  ASSERT_EQ(ba.laws.Size(), bb.laws.Size());
  for (std::uint8_t id = 1; id < ba.laws.Size(); ++id) {
    const DEM::BondLaw &la = ba.laws.Get(id), &lb = bb.laws.Get(id);
    EXPECT_EQ(ba.laws.Name(id), bb.laws.Name(id));
    ASSERT_EQ(la.ColumnCount(), lb.ColumnCount());
    for (std::size_t c = 0; c < la.ColumnCount(); ++c)
      ExpectSameBits(la.Column(c), lb.Column(c), la.ColumnName(c).c_str());
  }
  ExpectSameBits(ba.axis1, bb.axis1, "axis1");
  ExpectSameBits(ba.axis2, bb.axis2, "axis2");
  ExpectSameBits(ba.reference1, bb.reference1, "reference1");
  ExpectSameBits(ba.reference2, bb.reference2, "reference2");
  ExpectSameBits(ba.restLength, bb.restLength, "restLength");
  ExpectSameBits(ba.force1, bb.force1, "force1");
  ExpectSameBits(ba.torque1, bb.torque1, "torque1");
  ExpectSameBits(ba.torque2, bb.torque2, "torque2");
  ExpectSameBits(ba.axialForce, bb.axialForce, "axialForce");
  ExpectSameBits(ba.stressRatio, bb.stressRatio, "stressRatio");
  EXPECT_EQ(ba.broken, bb.broken);
  EXPECT_EQ(ba.brokenIteration, bb.brokenIteration);
  ExpectSameBits(ba.brokenTime, bb.brokenTime, "brokenTime");
  ExpectSameBits(ba.brokenPosition, bb.brokenPosition, "brokenPosition");

  EXPECT_TRUE(a.ElementSets() == b.ElementSets());
  EXPECT_TRUE(a.BondSets() == b.BondSets());
  EXPECT_EQ(Bits(a.time), Bits(b.time));
  EXPECT_EQ(a.iteration, b.iteration);
  EXPECT_EQ(Bits(a.timeStep), Bits(b.timeStep));
  const auto &na = a.energy, &nb = b.energy;
  EXPECT_EQ(Bits(na.kineticLinear), Bits(nb.kineticLinear));
  EXPECT_EQ(Bits(na.kineticAngular), Bits(nb.kineticAngular));
  EXPECT_EQ(Bits(na.tension), Bits(nb.tension));
  EXPECT_EQ(Bits(na.bending), Bits(nb.bending));
  EXPECT_EQ(Bits(na.torsion), Bits(nb.torsion));
  EXPECT_EQ(Bits(na.spring), Bits(nb.spring));
  EXPECT_EQ(Bits(na.externalWork), Bits(nb.externalWork));
}

// Random doubles over many binades, with full mantissas.
class Noise {
public:
  explicit Noise(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    std::uniform_real_distribution<double> mantissa(-1., 1.);
    std::uniform_int_distribution<int> exponent(-60, 60);
    return std::ldexp(mantissa(rng_), exponent(rng_));
  }
  void Fill(std::vector<double>& v) {
    for (auto& x : v) x = (*this)();
  }
  void Fill(DEM::Vec3Array& a) {
    Fill(a.x);
    Fill(a.y);
    Fill(a.z);
  }

private:
  std::mt19937_64 rng_;
};

// A domain with every array filled with distinct, non-round values, both shapes, every bond
// kind, a broken bond, element and bond sets (one empty, names with spaces and UTF-8).
DiscreteDomain MakeRich() {
  DiscreteDomain d;
  Noise noise(20260101);
  for (int i = 0; i < 6; ++i)
    d.AddSphere({1e-3 * i + 1e-5 * noise(), 1e-5 * noise(), 1e-5 * noise()},
                4e-4 + 1e-6 * std::abs(noise()), 2200. + std::abs(noise()),
                Eigen::Quaterniond(1., 0.1 * i, -0.2, 0.05 * i));
  auto& e = d.Elements();
  for (auto* a : {&e.velocity, &e.angularVelocity, &e.acceleration, &e.angularAcceleration,
                  &e.force, &e.torque})
    noise.Fill(*a);
  for (std::uint32_t i = 0; i < 5; ++i) d.AddBond(i, i + 1);
  d.AddBond(0, 5);
  d.AddPlane({1e-5 * noise(), -1e-3, 0.}, {0.1, 1., 0.2});
  for (const char* name : {"Silica", "Diamond µ", "Cast iron"})
    d.AddMaterial({name, 1e11 + 1e9 * std::abs(noise()), 0.2 + 0.01 * std::sin(noise()),
                   3000. + std::abs(noise())});
  for (std::uint32_t i = 0; i < e.Size(); ++i) d.SetMaterial(i, static_cast<std::uint16_t>(1 + i % 3));
  e.material[1] = 0;
  d.MakeBeam(0, 72.5e9, 0.17, 0.6, 1.0e8);
  d.MakeBeam(2, 70e9, 0.2, 0.55, 2.0e8);
  d.MakeSpring(1, 1.5e6);
  auto& b = d.Bonds();
  for (auto* a : {&b.force1, &b.torque1, &b.torque2}) noise.Fill(*a);
  noise.Fill(b.axialForce);
  noise.Fill(b.stressRatio);
  d.time = 1.234567890123e-5;
  d.iteration = 123456789012LL;
  d.timeStep = 3.3e-9;
  d.Break(4);
  auto& en = d.energy;
  for (double* v : {&en.kineticLinear, &en.kineticAngular, &en.tension, &en.bending, &en.torsion,
                    &en.spring, &en.externalWork})
    *v = noise();

  auto& xMin = d.CreateElementSet("xMin");
  xMin.Add(1);
  xMin.Add(0);
  d.CreateElementSet("xMax").Add(5);
  auto& lateral = d.CreateElementSet("lateral surface");
  for (std::uint32_t i : {2u, 3u, 4u}) lateral.Add(i);
  d.CreateElementSet("silice \xc3\xa9prouvette");
  d.CreateBondSet("beams").Add(0);
  d.CreateBondSet("beams2").Add(2);
  d.CreateBondSet("broken").Add(4);
  return d;
}

// The committed version 1 sample tests/dem/data/chain_v1.gdd was written, before version 2
// existed, from exactly this domain: four spheres in a row along x, a beam, a spring and a
// broken plain bond, two element sets.
DiscreteDomain MakeChain() {
  DiscreteDomain d;
  for (int i = 0; i < 4; ++i) d.AddSphere({1e-3 * i, 0., 0.}, 0.5e-3, 2200.);
  d.Elements().velocity.Set(3, {0.25, -0.5, 0.});
  d.Elements().angularVelocity.Set(1, {0., 0., 2.});
  d.AddBond(0, 1);
  d.AddBond(1, 2);
  d.AddBond(2, 3);
  d.MakeBeam(0, 72.5e9, 0.17, 0.6, 1.0e8);
  d.MakeSpring(1, 1.5e6);
  d.time = 4.2e-6;
  d.iteration = 42;
  d.timeStep = 1e-7;
  d.Break(2);
  d.CreateElementSet("xMin").Add(0);
  d.CreateElementSet("xMax").Add(3);
  return d;
}

// Twelve spheres; one bond 7-11 and a set {11}: their integers are unique tokens in the text,
// so tests can corrupt them by editing it.
DiscreteDomain MakeTwelve() {
  DiscreteDomain d;
  for (int i = 0; i < 12; ++i) d.AddSphere({1e-3 * i, 0., 0.}, 0.5e-3, 2200.);
  for (const char* name : {"A", "B", "C"}) d.AddMaterial({name, 1e9, 0.25, 2200.});
  d.Elements().material.assign(12, 3);
  d.AddBond(7, 11);
  d.CreateElementSet("xMax").Add(11);
  d.time = 0.125;
  return d;
}

class DomainFileTest : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("granoo_gdd_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
    for (const auto& entry : fs::recursive_directory_iterator(dir_, ec))
      fs::permissions(entry.path(), fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir_, ec);
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  // Load must throw a Util::Error naming `path` whose message contains `needle`.
  void ExpectLoadError(const std::string& path, const std::string& needle) {
    try {
      (void)DomainFile::Load(path);
      ADD_FAILURE() << "loading " << path << " did not throw (expected '" << needle << "')";
    } catch (const Util::Error& e) {
      EXPECT_EQ(e.Where().file, path);
      EXPECT_NE(e.Message().find(needle), std::string::npos)
          << "message: " << e.what() << "\nexpected to contain: " << needle;
      EXPECT_FALSE(e.Hint().empty()) << e.what();
    }
  }

  // Saves `d` as text, replaces `from` by `to`, writes it back; returns the path.
  std::string SaveEdited(const DiscreteDomain& d, const std::string& from, const std::string& to) {
    const std::string path = Path("edited.gdd");
    SaveText(d, path);
    std::string text = ReadBytes(path);
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the file";
    EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' is not unique";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    WriteBytes(path, text);
    return path;
  }

  std::vector<std::string> Entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

// ------------------------------------------------------------------------------ round trips

TEST_F(DomainFileTest, RoundTripRestoresEveryField) {
  const DiscreteDomain d = MakeRich();
  for (auto encoding : Encodings)
  for (auto compression : {Compression::None, Compression::Gzip}) {
    SCOPED_TRACE(NameOf(encoding));
    const std::string path = Path("rich.gdd");
    DomainFile::Save(d, path, compression, nullptr, encoding);
    const DiscreteDomain loaded = DomainFile::Load(path);
    EXPECT_TRUE(loaded == d); // Load(Save(d)) == d
    ExpectIdentical(loaded, d);
    EXPECT_EQ(loaded.GetElementSet("lateral surface").Items(),
              (std::vector<std::uint32_t>{2, 3, 4}));
    EXPECT_TRUE(loaded.GetElementSet("silice \xc3\xa9prouvette").Empty());
    EXPECT_EQ(loaded.GetBondSet("broken").Items(), (std::vector<std::uint32_t>{4}));
  }
}

TEST_F(DomainFileTest, EmptyDomainRoundTrips) {
  const DiscreteDomain d;
  for (auto encoding : Encodings) {
    DomainFile::Save(d, Path("empty.gdd"), Compression::None, nullptr, encoding);
    const DiscreteDomain loaded = DomainFile::Load(Path("empty.gdd"));
    EXPECT_TRUE(loaded == d) << NameOf(encoding);
    EXPECT_EQ(loaded.ElementCount(), 0u);
    EXPECT_EQ(loaded.BondCount(), 0u);
  }
}

TEST_F(DomainFileTest, LoadedDomainIsUsable) {
  DiscreteDomain loaded = [&] {
    DomainFile::Save(MakeRich(), Path("rich.gdd"));
    return DomainFile::Load(Path("rich.gdd"));
  }();
  // The adjacency is rebuilt from the loaded bonds, and new objects append normally.
  const auto& adjacency = loaded.GetAdjacency();
  EXPECT_EQ(adjacency.start.size(), loaded.ElementCount() + 1);
  EXPECT_EQ(adjacency.bond.size(), 2 * loaded.BondCount());
  EXPECT_EQ(loaded.AddBond(1, 4), 6u);
  EXPECT_EQ(loaded.Bonds().Size(), 7u);
}

// Doubles must come back bit for bit, including the values a text archive cannot parse.
TEST_F(DomainFileTest, DoublesRoundTripBitExact) {
  using L = std::numeric_limits<double>;
  double nanPayload;
  const std::uint64_t payloadBits = 0x7ff8000000012345ULL;
  std::memcpy(&nanPayload, &payloadBits, sizeof nanPayload);
  const std::vector<double> specials = {
      0.,          -0.,         1. / 3.,        M_PI,           0.1,          L::epsilon(),
      L::min(),    L::max(),    L::lowest(),    L::denorm_min(), 1e-310,      -4.9e-320,
      std::nextafter(1., 2.), std::nextafter(1., 0.), 123456789.123456789, 2.2250738585072009e-308,
      L::infinity(), -L::infinity(), L::quiet_NaN(), nanPayload, -L::quiet_NaN()};
  // Recorded outputs (last axial force and stress ratio of each bond, the energies, the
  // clock) take any double; the state the physical checks read does not (NonFiniteState...).
  DiscreteDomain d;
  for (std::size_t i = 0; i <= specials.size(); ++i) d.AddSphere({double(i), 0., 0.}, 1., 1.);
  for (std::uint32_t i = 0; i < specials.size(); ++i)
    d.MakeBeam(d.AddBond(i, i + 1), 1e9, 0.3, 0.5, 0.);
  d.Bonds().axialForce = specials;
  d.Bonds().stressRatio.assign(specials.rbegin(), specials.rend());
  d.time = L::denorm_min();
  d.timeStep = L::max();
  d.energy.externalWork = -L::infinity();
  d.energy.tension = nanPayload;
  for (auto encoding : Encodings)
  for (auto compression : {Compression::None, Compression::Gzip}) {
    SCOPED_TRACE(NameOf(encoding));
    DomainFile::Save(d, Path("special.gdd"), compression, nullptr, encoding);
    ExpectIdentical(DomainFile::Load(Path("special.gdd")), d);
  }
}

// Many random doubles over the whole finite range, exact to the bit.
TEST_F(DomainFileTest, RandomDoublesRoundTripBitExact) {
  DiscreteDomain d;
  for (int i = 0; i <= 200; ++i) d.AddSphere({double(i), 0., 0.}, 1., 1.);
  for (std::uint32_t i = 0; i < 200; ++i) d.AddBond(i, i + 1);
  std::mt19937_64 rng(7);
  for (auto* c : {&d.Bonds().axialForce, &d.Bonds().stressRatio})
    for (auto& x : *c) {
      std::uint64_t bits = rng();
      std::memcpy(&x, &bits, sizeof x); // any pattern: normals, subnormals, inf, NaN
    }
  for (auto encoding : Encodings) {
    SCOPED_TRACE(NameOf(encoding));
    DomainFile::Save(d, Path("random.gdd"), Compression::None, nullptr, encoding);
    ExpectIdentical(DomainFile::Load(Path("random.gdd")), d);
  }
}

// ---------------------------------------------------------------- bytes: identity, format

TEST_F(DomainFileTest, SaveLoadSaveIsByteIdentical) {
  for (auto encoding : Encodings)
  for (auto compression : {Compression::None, Compression::Gzip}) {
    DomainFile::Save(MakeRich(), Path("a.gdd"), compression, nullptr, encoding);
    DomainFile::Save(DomainFile::Load(Path("a.gdd")), Path("b.gdd"), compression, nullptr,
                     encoding);
    const std::string a = ReadBytes(Path("a.gdd")), b = ReadBytes(Path("b.gdd"));
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b) << (compression == Compression::Gzip ? "gzip " : "plain ")
                    << NameOf(encoding);
  }
}

TEST_F(DomainFileTest, SameDomainGivesSameBytes) {
  for (auto encoding : Encodings)
  for (auto compression : {Compression::None, Compression::Gzip}) {
    DomainFile::Save(MakeRich(), Path("a.gdd"), compression, nullptr, encoding);
    const DiscreteDomain copy = MakeRich();
    DomainFile::Save(copy, Path("b.gdd"), compression, nullptr, encoding);
    DomainFile::Save(copy, Path("b.gdd"), compression, nullptr, encoding); // the same again
    EXPECT_EQ(ReadBytes(Path("a.gdd")), ReadBytes(Path("b.gdd"))) << NameOf(encoding);
  }
}

// The binary file: its first line, Boost's binary archive header, the values, and the CRC-32
// of all of it (checked against the standard's check value, CRC-32("123456789") = cbf43926).
TEST_F(DomainFileTest, BinaryFileHasMagicLineBoostHeaderAndCrc) {
  boost::crc_32_type check;
  check.process_bytes("123456789", 9);
  ASSERT_EQ(check.checksum(), 0xcbf43926u);
  DomainFile::Save(MakeRich(), Path("a.gdd"));
  const std::string bytes = ReadBytes(Path("a.gdd"));
  const std::string line =
      "GranOO-gdd " + std::to_string(DomainFile::CurrentVersion) + " binary\n";
  ASSERT_EQ(bytes.rfind(line, 0), 0u) << bytes.substr(0, 40);
  EXPECT_EQ(bytes.find("serialization::archive"), line.size() + 8) << "after its 8-byte length";
  std::string fixed = bytes;
  FixCrc(fixed);
  EXPECT_EQ(fixed, bytes);
  // "SI" stands right after the header and the format version, as an 8-byte length and text.
  EXPECT_NE(bytes.find(std::string("\x02\0\0\0\0\0\0\0SI", 10)), std::string::npos);
}

// A sample's bond, by hand: the two element indices (2 x 4 bytes), the rest frame's four unit
// vectors (12 doubles), the rest length and the beam radius (the radii differ) are the bond's
// own; every other array is uniform (intact bonds, no response yet, one set of beam
// parameters) or derived (the four stiffnesses), and costs nothing per bond: 120 bytes.
TEST_F(DomainFileTest, BinaryBondOfASampleTakesItsOwnValuesOnly) {
  Noise noise(3);
  DiscreteDomain d;
  for (int i = 0; i < 400; ++i)
    d.AddSphere({1e-3 * i + 1e-5 * noise(), 1e-4 * noise(), 1e-4 * noise()},
                5e-4 + 1e-6 * std::abs(noise()), 2200.);
  const auto bytesWith = [&](std::uint32_t reach) {
    DiscreteDomain withBonds = d;
    for (std::uint32_t k = 1; k <= reach; ++k)
      for (std::uint32_t i = 0; i + k < 400; ++i)
        withBonds.MakeBeam(withBonds.AddBond(i, i + k), 7.25e10, 0.17, 0.6, 1e8);
    DomainFile::Save(withBonds, Path("bonds.gdd"));
    EXPECT_TRUE(DomainFile::Load(Path("bonds.gdd")) == withBonds);
    return static_cast<double>(fs::file_size(Path("bonds.gdd")));
  };
  const double one = bytesWith(1), two = bytesWith(2); // 399 bonds, then 399 + 398
  EXPECT_EQ((two - one) / 398., 120.);
}

// A derived column that no longer holds its derivation (edited by hand) is stored, exactly.
TEST_F(DomainFileTest, EditedDerivedColumnIsKept) {
  DiscreteDomain d = MakeRich();
  auto& law = *d.FindBondLaw<DEM::BeamLaw>();
  law.Column(DEM::BeamLaw::Axial)[2] *= 1.5;
  for (auto encoding : Encodings) {
    DomainFile::Save(d, Path("edited.gdd"), Compression::None, nullptr, encoding);
    ExpectIdentical(DomainFile::Load(Path("edited.gdd")), d);
  }
}

TEST_F(DomainFileTest, TextFileStartsWithMagicLineThenBoostTextArchive) {
  SaveText(MakeRich(), Path("a.gdd"));
  const std::string text = ReadBytes(Path("a.gdd"));
  const auto firstLine = text.substr(0, text.find('\n'));
  EXPECT_EQ(firstLine, "GranOO-gdd " + std::to_string(DomainFile::CurrentVersion));
  EXPECT_EQ(text.compare(firstLine.size() + 1, 26, "22 serialization::archive "), 0)
      << text.substr(0, 80);
  EXPECT_NE(text.find(" 2 SI "), std::string::npos); // units
  EXPECT_EQ(text.back(), '\n');
}

// The gzip header has no file name, no comment, no extra field and MTIME 0, so the bytes do not
// depend on when or where the file was written (RFC 1952 §2.3).
TEST_F(DomainFileTest, GzipHeaderIsFixed) {
  DomainFile::Save(MakeRich(), Path("a.gdd"), Compression::Gzip);
  const std::string z = ReadBytes(Path("a.gdd"));
  ASSERT_GE(z.size(), 18u);
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(z[i]); };
  EXPECT_EQ(byte(0), 0x1f);
  EXPECT_EQ(byte(1), 0x8b);
  EXPECT_EQ(byte(2), 8);    // deflate
  EXPECT_EQ(byte(3), 0);    // FLG: no FTEXT/FHCRC/FEXTRA/FNAME/FCOMMENT
  EXPECT_EQ(byte(4), 0);    // MTIME
  EXPECT_EQ(byte(5), 0);
  EXPECT_EQ(byte(6), 0);
  EXPECT_EQ(byte(7), 0);
  EXPECT_EQ(byte(9), 255);  // OS unknown
  // The footer's ISIZE is the plain file's size.
  DomainFile::Save(MakeRich(), Path("plain.gdd"));
  const std::uint32_t isize = byte(z.size() - 4) | byte(z.size() - 3) << 8 |
                              byte(z.size() - 2) << 16 | std::uint32_t(byte(z.size() - 1)) << 24;
  EXPECT_EQ(isize, ReadBytes(Path("plain.gdd")).size());
  EXPECT_LT(z.size(), ReadBytes(Path("plain.gdd")).size());
}

TEST_F(DomainFileTest, GzipIsDetectedByContentNotExtension) {
  const DiscreteDomain d = MakeRich();
  DomainFile::Save(d, Path("compressed.gdd"), Compression::Gzip);
  DomainFile::Save(d, Path("plain.gz"), Compression::None);
  DomainFile::Save(d, Path("noextension"), Compression::Gzip);
  EXPECT_EQ(static_cast<unsigned char>(ReadBytes(Path("compressed.gdd"))[0]), 0x1f);
  EXPECT_EQ(ReadBytes(Path("plain.gz")).rfind("GranOO-gdd ", 0), 0u);
  for (const char* name : {"compressed.gdd", "plain.gz", "noextension"})
    EXPECT_TRUE(DomainFile::Load(Path(name)) == d) << name;
}

// ------------------------------------------------------------------------------- version 1

TEST_F(DomainFileTest, LoadsCommittedVersion1Sample) {
  const std::string text = ReadBytes(SampleV1);
  ASSERT_EQ(text.rfind("GranOO-gdd 1\n", 0), 0u) << "the sample must stay a version 1 file";

  const DiscreteDomain d = DomainFile::Load(SampleV1);
  // Clock.
  EXPECT_EQ(d.time, 4.2e-6);
  EXPECT_EQ(d.iteration, 42);
  EXPECT_EQ(d.timeStep, 1e-7);
  // Elements: the values written in the file, exactly.
  ASSERT_EQ(d.ElementCount(), 4u);
  const auto& e = d.Elements();
  EXPECT_EQ(e.position.x, (std::vector<double>{0., 1e-3, 2e-3, 3e-3}));
  EXPECT_EQ(e.position.y, (std::vector<double>(4, 0.)));
  EXPECT_EQ(e.radius, (std::vector<double>(4, 0.5e-3)));
  EXPECT_EQ(e.density, (std::vector<double>(4, 2200.)));
  EXPECT_EQ(e.mass[2], 1.1519173063162576e-06);
  EXPECT_EQ(e.inertia[2], 1.1519173063162577e-13);
  EXPECT_EQ(e.velocity.Get(3), Eigen::Vector3d(0.25, -0.5, 0.));
  EXPECT_EQ(e.angularVelocity.Get(1), Eigen::Vector3d(0., 0., 2.));
  EXPECT_EQ(e.orientation.w, (std::vector<double>(4, 1.)));
  EXPECT_EQ(e.initialPosition, e.position);
  EXPECT_EQ(e.shape, (std::vector<ElementShape>(4, ElementShape::Sphere)));
  // Bonds: a beam, a spring and a broken plain bond.
  ASSERT_EQ(d.BondCount(), 3u);
  const auto& b = d.Bonds();
  EXPECT_EQ(b.first, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(b.second, (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_EQ(b.LawName(0), "Beam");
  EXPECT_EQ(b.LawName(1), "Spring");
  EXPECT_EQ(b.LawName(2), "Plain");
  EXPECT_EQ(b.restLength[0], 1e-3);
  EXPECT_EQ(b.axis1.Get(0), Eigen::Vector3d(1., 0., 0.));
  EXPECT_EQ(b.axis2.Get(0), Eigen::Vector3d(-1., 0., 0.));
  const DEM::BeamLaw& beam = *d.FindBondLaw<DEM::BeamLaw>();
  EXPECT_EQ(beam.Column(DEM::BeamLaw::YoungModulus)[0], 72.5e9);
  EXPECT_EQ(beam.Column(DEM::BeamLaw::PoissonRatio)[0], 0.17);
  EXPECT_EQ(beam.Column(DEM::BeamLaw::Radius)[0], 0.6 * 0.5e-3);
  EXPECT_EQ(beam.Column(DEM::BeamLaw::FailureStress)[0], 1e8);
  EXPECT_EQ(beam.Column(DEM::BeamLaw::Axial)[0], 20498892.064673398);
  EXPECT_EQ(beam.Column(DEM::BeamLaw::Bending)[0], 0.92245014291030258);
  EXPECT_EQ(beam.Column(DEM::BeamLaw::Shear)[0], 2767.3504287309083);
  EXPECT_EQ(beam.Column(DEM::BeamLaw::Torsion)[0], 0.39420946278218066);
  EXPECT_EQ(d.FindBondLaw<DEM::SpringLaw>()->Column(DEM::SpringLaw::Stiffness)[1], 1.5e6);
  EXPECT_EQ(b.broken, (std::vector<std::uint8_t>{0, 0, 1}));
  EXPECT_EQ(b.brokenIteration, (std::vector<std::int64_t>{-1, -1, 42}));
  EXPECT_EQ(b.brokenTime[2], 4.2e-6);
  EXPECT_EQ(b.brokenPosition.Get(2), Eigen::Vector3d(2.5e-3, 0., 0.));
  EXPECT_EQ(d.BrokenBondCount(), 1u);
  // Sets.
  ASSERT_EQ(d.ElementSets().size(), 2u);
  EXPECT_EQ(d.GetElementSet("xMin").Items(), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(d.GetElementSet("Cylinder-xMax").Items(), (std::vector<std::uint32_t>{3}));
  // Version 2 fields take their defaults.
  EXPECT_EQ(e.material, (std::vector<std::uint16_t>(4, 0)));
  EXPECT_TRUE(d.BondSets().empty());
  EXPECT_EQ(d.energy.Kinetic(), 0.);
  EXPECT_EQ(d.energy.Strain(), 0.);
  EXPECT_EQ(d.energy.externalWork, 0.);
}

// tests/dem/data/chain_v7_binary.gdd is chain_v1.gdd written again by `granoo convert` when
// the binary encoding came (format version 7): later builds must keep reading it.
TEST_F(DomainFileTest, LoadsCommittedBinarySample) {
  const std::string path = std::string(GRANOO_TEST_DATA_DIR) + "/chain_v7_binary.gdd";
  ASSERT_EQ(ReadBytes(path).rfind("GranOO-gdd 7 binary\n", 0), 0u)
      << "the sample must stay a version 7 binary file";
  ExpectIdentical(DomainFile::Load(path), DomainFile::Load(SampleV1));
}

TEST_F(DomainFileTest, Version1SampleResavesAsCurrentVersion) {
  const DiscreteDomain v1 = DomainFile::Load(SampleV1);
  for (auto encoding : Encodings) {
    DomainFile::Save(v1, Path("upgraded.gdd"), Compression::None, nullptr, encoding);
    EXPECT_EQ(ReadBytes(Path("upgraded.gdd"))
                  .rfind("GranOO-gdd " + std::to_string(DomainFile::CurrentVersion) +
                             (encoding == Encoding::Binary ? " binary\n" : "\n"),
                         0),
              0u);
    ExpectIdentical(DomainFile::Load(Path("upgraded.gdd")), v1);
  }
}

// ----------------------------------------------------------------------------------- errors

TEST_F(DomainFileTest, MissingFileIsReported) {
  const std::string path = Path("no_such_sample.gdd");
  try {
    (void)DomainFile::Load(path);
    FAIL() << "no error";
  } catch (const Util::Error& e) {
    EXPECT_EQ(e.Where().file, path);
    EXPECT_NE(e.Message().find("cannot open"), std::string::npos) << e.what();
    EXPECT_NE(e.Message().find("No such file"), std::string::npos) << e.what();
    EXPECT_NE(e.Hint().find("SampleFile"), std::string::npos) << e.what();
    EXPECT_NE(e.Hint().find("cooker"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  ExpectLoadError(dir_.string(), "is a directory");
}

TEST_F(DomainFileTest, ForeignFilesAreRecognised) {
  const std::string path = Path("foreign.gdd");
  for (const std::string& content :
       {std::string("<GranOO>\n  <SampleFile Path=\"x.gdd\"/>\n</GranOO>\n"),
        std::string("22 serialization::archive 18 1 2 SI\n"), std::string("GranOO-gddX 2\n"),
        std::string("granoo-gdd 2\n"), std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10),
        std::string(100000, 'x')}) {
    WriteBytes(path, content);
    ExpectLoadError(path, "is not a GranOO .gdd file");
  }
  WriteBytes(path, "");
  ExpectLoadError(path, "is empty");
  WriteBytes(path, "GranOO");
  ExpectLoadError(path, "truncated");
  WriteBytes(path, std::string("\x1f\x8b", 2) + "not really gzip");
  ExpectLoadError(path, "truncated or corrupted");
}

// Decompression comes first: a gzip file is then checked like a plain one.
TEST_F(DomainFileTest, GzipOfForeignOrNewerFileIsRecognised) {
  WriteBytes(Path("hello.gz"), Gzip("hello\n"));
  ExpectLoadError(Path("hello.gz"), "is not a GranOO .gdd file");
  SaveText(MakeChain(), Path("a.gdd"));
  std::string text = ReadBytes(Path("a.gdd"));
  text.replace(0, text.find('\n'), "GranOO-gdd " + std::to_string(DomainFile::CurrentVersion + 1));
  WriteBytes(Path("newer.gdd.gz"), Gzip(text));
  ExpectLoadError(Path("newer.gdd.gz"), "newer GranOO");
  WriteBytes(Path("plain.gdd.gz"), Gzip(ReadBytes(Path("a.gdd")))); // Boost's own gzip: fine
  EXPECT_TRUE(DomainFile::Load(Path("plain.gdd.gz")) == MakeChain());
}

TEST_F(DomainFileTest, NewerVersionIsRefused) {
  SaveText(MakeChain(), Path("a.gdd"));
  std::string text = ReadBytes(Path("a.gdd"));
  const std::string current = "GranOO-gdd " + std::to_string(DomainFile::CurrentVersion) + "\n";
  ASSERT_EQ(text.rfind(current, 0), 0u);
  const std::string next = std::to_string(DomainFile::CurrentVersion + 1);
  text.replace(0, current.size(), "GranOO-gdd " + next + "\n");
  WriteBytes(Path("newer.gdd"), text);
  ExpectLoadError(Path("newer.gdd"), "newer GranOO");
  try {
    (void)DomainFile::Load(Path("newer.gdd"));
  } catch (const Util::Error& e) {
    EXPECT_NE(e.Hint().find("upgrade"), std::string::npos) << e.what();
  }
  text.replace(0, 13, "GranOO-gdd 999\n");
  WriteBytes(Path("newer.gdd"), text);
  ExpectLoadError(Path("newer.gdd"), "newer GranOO");
  DomainFile::Save(MakeChain(), Path("a.gdd"));
  std::string bytes = ReadBytes(Path("a.gdd"));
  bytes.replace(0, bytes.find(' ', 11), "GranOO-gdd " + next);
  WriteBytes(Path("newer.gdd"), bytes);
  ExpectLoadError(Path("newer.gdd"), "newer GranOO");
}

TEST_F(DomainFileTest, VersionLineMustMatchArchive) {
  SaveText(MakeChain(), Path("a.gdd"));
  std::string text = ReadBytes(Path("a.gdd"));
  text.replace(0, 13, "GranOO-gdd 1\n");
  WriteBytes(Path("mismatch.gdd"), text);
  ExpectLoadError(Path("mismatch.gdd"), "first line says 1");
  text.replace(0, 13, "GranOO-gdd 0\n");
  WriteBytes(Path("mismatch.gdd"), text);
  ExpectLoadError(Path("mismatch.gdd"), "invalid format version 0");
  text.replace(0, 13, "GranOO-gdd x\n");
  WriteBytes(Path("mismatch.gdd"), text);
  ExpectLoadError(Path("mismatch.gdd"), "malformed first line");
  DomainFile::Save(MakeChain(), Path("a.gdd"));
  std::string bytes = ReadBytes(Path("a.gdd"));
  bytes.replace(0, bytes.find(' ', 11), "GranOO-gdd 6");
  WriteBytes(Path("mismatch.gdd"), bytes);
  ExpectLoadError(Path("mismatch.gdd"), "format version 6 has no binary encoding");
}

// Every 7th cut point of a small file, plain and gzip: always a Util::Error naming the file,
// never a crash, a hang or a silently partial domain.
TEST_F(DomainFileTest, TruncatedFilesAreReported) {
  for (auto encoding : Encodings)
  for (auto compression : {Compression::None, Compression::Gzip}) {
    SCOPED_TRACE(NameOf(encoding));
    DomainFile::Save(MakeChain(), Path("whole.gdd"), compression, nullptr, encoding);
    const std::string whole = ReadBytes(Path("whole.gdd"));
    // The plain text may lose its final newline and still be complete.
    const bool plainText = compression == Compression::None && encoding == Encoding::Text;
    const std::size_t end = plainText ? whole.size() - 1 : whole.size();
    const std::string path = Path("cut.gdd");
    int cuts = 0;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t cut = 0; cut < end; cut += 7, ++cuts) {
      WriteBytes(path, whole.substr(0, cut));
      try {
        (void)DomainFile::Load(path);
        ADD_FAILURE() << "a file cut at byte " << cut << " of " << whole.size() << " loaded";
      } catch (const Util::Error& e) {
        ASSERT_EQ(e.Where().file, path) << e.what();
      }
    }
    EXPECT_GT(cuts, 50);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
    WriteBytes(path, whole.substr(0, end)); // the last byte only (plain text: the newline)
    if (plainText) {
      EXPECT_TRUE(DomainFile::Load(path) == MakeChain());
    }
  }
}

// The length of Boost's archive signature damaged into a huge number: refused, without
// allocating it (a finding of tests/fuzz/fuzz_sample).
TEST_F(DomainFileTest, DamagedArchiveSignatureIsRefusedWithoutAllocating) {
  SaveText(MakeChain(), Path("whole.gdd"));
  std::string bytes = ReadBytes(Path("whole.gdd"));
  const std::size_t at = bytes.find("22 serialization::archive");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 2, "2200000000000000");
  WriteBytes(Path("damaged.gdd"), bytes);
  ExpectLoadError(Path("damaged.gdd"), "damaged archive header");
}

// A binary archive from another machine (here, its header's sizeof(int) byte changed, the
// checksum made good): refused before Boost reads it, with the way out.
TEST_F(DomainFileTest, ForeignBinaryArchiveIsRefused) {
  DomainFile::Save(MakeChain(), Path("whole.gdd"));
  std::string bytes = ReadBytes(Path("whole.gdd"));
  const std::size_t at = bytes.find("serialization::archive");
  ASSERT_NE(at, std::string::npos);
  const std::size_t intSize = at + 22 + 2; // after the signature, the library version
  ASSERT_EQ(bytes[intSize], static_cast<char>(sizeof(int)));
  bytes[intSize] = 2;
  FixCrc(bytes);
  WriteBytes(Path("foreign.gdd"), bytes);
  ExpectLoadError(Path("foreign.gdd"), "another kind of machine");
}

// Every single byte of a small binary file damaged in turn: each load is refused, by the
// checksum once past the first line.
TEST_F(DomainFileTest, BinaryDamageAtEveryByteIsCaught) {
  DomainFile::Save(MakeChain(), Path("whole.gdd"));
  const std::string whole = ReadBytes(Path("whole.gdd"));
  const std::size_t firstLine = whole.find('\n') + 1;
  for (std::size_t at = 0; at < whole.size(); ++at) {
    std::string bytes = whole;
    bytes[at] = static_cast<char>(bytes[at] ^ 0x10);
    WriteBytes(Path("damaged.gdd"), bytes);
    if (at >= firstLine)
      ExpectLoadError(Path("damaged.gdd"), "the CRC-32 of its content");
    else
      EXPECT_THROW((void)DomainFile::Load(Path("damaged.gdd")), Util::Error) << "byte " << at;
  }
}

// Damaged counts and lengths behind a good checksum (as a fuzzer makes them): refused, without
// allocating what they announce.
TEST_F(DomainFileTest, BinaryImplausibleCountsFailWithoutAllocating) {
  DomainFile::Save(MakeChain(), Path("whole.gdd"));
  const std::string whole = ReadBytes(Path("whole.gdd"));
  const std::size_t units = whole.find(std::string("\x02\0\0\0\0\0\0\0SI", 10));
  ASSERT_NE(units, std::string::npos);
  std::string bytes = whole;
  bytes[units + 7] = 0x40; // the length of "SI" becomes 2^62 + 2
  FixCrc(bytes);
  WriteBytes(Path("damaged.gdd"), bytes);
  ExpectLoadError(Path("damaged.gdd"), "implausible entry count 4611686018427387906 for 'units'");
  // The first array, position.x: count, layout byte 0, values; its count made 2^40.
  const std::size_t positions = whole.find(std::string("\x04\0\0\0\0\0\0\0\0", 9), units);
  ASSERT_NE(positions, std::string::npos);
  bytes = whole;
  bytes[positions + 5] = 1;
  FixCrc(bytes);
  WriteBytes(Path("damaged.gdd"), bytes);
  ExpectLoadError(Path("damaged.gdd"), "implausible entry count 1099511627780");
  bytes = whole;
  bytes[positions + 8] = 7; // an unknown layout
  FixCrc(bytes);
  WriteBytes(Path("damaged.gdd"), bytes);
  ExpectLoadError(Path("damaged.gdd"), "has an unknown layout 7");
}

// The inputs that crashed the loader under tests/fuzz/fuzz_sample, kept in
// tests/fuzz/regressions/fuzz_sample (a leading 'Z' asks the fuzz target to gzip the rest; the
// plain rest reaches the same parser): each is now a Util::Error naming the file.
TEST_F(DomainFileTest, FuzzFindingsAreRefused) {
  const std::filesystem::path findings =
      std::filesystem::path(GRANOO_TEST_DATA_DIR) / "../../fuzz/regressions/fuzz_sample";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(findings)) {
    std::string bytes = ReadBytes(entry.path().string());
    if (!bytes.empty() && bytes[0] == 'Z') bytes.erase(0, 1);
    WriteBytes(Path("finding.gdd"), bytes);
    EXPECT_THROW((void)DomainFile::Load(Path("finding.gdd")), Util::Error) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 2);
}

// Same, at every single byte of the committed v1 sample.
TEST_F(DomainFileTest, TruncatedVersion1SampleIsReportedAtEveryByte) {
  const std::string whole = ReadBytes(SampleV1);
  const std::string path = Path("cut.gdd");
  for (std::size_t cut = 0; cut + 1 < whole.size(); ++cut) {
    WriteBytes(path, whole.substr(0, cut));
    EXPECT_THROW((void)DomainFile::Load(path), Util::Error) << "cut at " << cut;
  }
}

TEST_F(DomainFileTest, CorruptedGzipIsReported) {
  DomainFile::Save(MakeRich(), Path("a.gdd"), Compression::Gzip);
  const std::string whole = ReadBytes(Path("a.gdd"));
  const std::string path = Path("flipped.gdd");
  for (std::size_t at = 10; at < whole.size(); at += 13) {
    std::string bytes = whole;
    bytes[at] = static_cast<char>(bytes[at] ^ 0x5a);
    WriteBytes(path, bytes);
    EXPECT_THROW((void)DomainFile::Load(path), Util::Error) << "byte " << at;
  }
  WriteBytes(path, whole + "trailing");
  EXPECT_THROW((void)DomainFile::Load(path), Util::Error);
}

// Random byte edits (digits, separators, letters, bit flips) of plain and gzip files: each load
// either succeeds (a digit of a double changed) or throws Util::Error; nothing else escapes.
TEST_F(DomainFileTest, RandomEditsNeverEscapeAsOtherErrors) {
  std::mt19937 rng(99);
  const std::string replacements = "0123456789 -+.eE\nx\x1f\x8b";
  for (auto encoding : Encodings)
  for (auto compression : {Compression::None, Compression::Gzip}) {
    SCOPED_TRACE(NameOf(encoding));
    DomainFile::Save(MakeRich(), Path("whole.gdd"), compression, nullptr, encoding);
    const std::string whole = ReadBytes(Path("whole.gdd"));
    const std::string path = Path("edited.gdd");
    int loaded = 0, refused = 0, unchanged = 0;
    for (int trial = 0; trial < 1500; ++trial) {
      std::string bytes = whole;
      const int edits = 1 + trial % 3;
      for (int k = 0; k < edits; ++k) {
        const std::size_t at = rng() % bytes.size();
        if (rng() % 2)
          bytes[at] = replacements[rng() % replacements.size()];
        else
          bytes[at] = static_cast<char>(bytes[at] ^ (1 << (rng() % 8)));
      }
      unchanged += bytes == whole;
      WriteBytes(path, bytes);
      try {
        (void)DomainFile::Load(path);
        ++loaded;
      } catch (const Util::Error& e) {
        ++refused;
        ASSERT_EQ(e.Where().file, path) << e.what();
      } catch (const std::exception& e) {
        FAIL() << "trial " << trial << ": " << typeid(e).name() << ": " << e.what();
      }
    }
    EXPECT_GT(refused, 0);
    EXPECT_EQ(loaded + refused, 1500);
    // Plain binary: the CRC-32 catches every change. (A gzip file's MTIME, XFL and OS bytes
    // are outside gzip's own checks, so an edit there loads.)
    if (encoding == Encoding::Binary && compression == Compression::None) {
      EXPECT_EQ(loaded, unchanged);
    }
  }
}

TEST_F(DomainFileTest, BondIndexOutOfRangeIsReported) {
  const std::string path = SaveEdited(MakeTwelve(), " 1 7 1 11 ", " 1 7 1 12 ");
  ExpectLoadError(path, "bond 0 ties elements 7 and 12, out of range (12 elements)");
  SaveEdited(MakeTwelve(), " 1 7 1 11 ", " 1 7 1 -1 ");
  ExpectLoadError(path, "out of range");
  SaveEdited(MakeTwelve(), " 1 7 1 11 ", " 1 7 1 7 ");
  ExpectLoadError(path, "to itself");
}

TEST_F(DomainFileTest, SetIndexOutOfRangeIsReported) {
  const std::string path = SaveEdited(MakeTwelve(), " 4 xMax 1 11 ", " 4 xMax 1 99 ");
  ExpectLoadError(path, "element set 'xMax' holds index 99, out of range");
}

TEST_F(DomainFileTest, ArrayLengthMismatchIsReported) {
  const std::string path =
      SaveEdited(MakeTwelve(), " 12 3 3 3 3 3 3 3 3 3 3 3 3 12 ", " 11 3 3 3 3 3 3 3 3 3 3 3 12 ");
  ExpectLoadError(path, "element array 'material' has 11 entries, expected 12");
}

TEST_F(DomainFileTest, KindsThisBuildCannotSimulateAreRejected) {
  // Element 0's shape turned into a plane: a plane with a radius and a finite mass.
  const std::string path =
      SaveEdited(MakeTwelve(), " 3 3 3 12 0 0 0 ", " 3 3 3 12 1 0 0 ");
  ExpectLoadError(path, "element 0 is a plane with radius 0.0005");
  SaveEdited(MakeTwelve(), " 3 3 3 12 0 0 0 ", " 3 3 3 12 2 0 0 ");
  ExpectLoadError(path, "element 0 has an unknown shape 2");
  SaveEdited(MakeTwelve(), " 12 3 3 3 3 3 3 3 3 3 3 3 3 12 ", " 12 4 3 3 3 3 3 3 3 3 3 3 3 12 ");
  ExpectLoadError(path, "element 0 has material 4 but the file defines 3 materials");
}

TEST_F(DomainFileTest, InvalidEnumValuesAreReported) {
  const std::string path = SaveEdited(MakeTwelve(), " 1 7 1 11 1 0 ", " 1 7 1 11 1 9 ");
  ExpectLoadError(path, "bond 0 has an unknown law id 9");
  SaveEdited(MakeTwelve(), " 1 7 1 11 1 0 ", " 1 7 1 11 1 300 ");
  ExpectLoadError(path, "out of range in 'law'");
}

TEST_F(DomainFileTest, UnknownBondLawIsReported) {
  DiscreteDomain d = MakeTwelve();
  d.MakeSpring(0, 10.);
  SaveText(d, Path("law.gdd"));
  std::string text = ReadBytes(Path("law.gdd"));
  const auto at = text.find(" 6 Spring ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 10, " 6 Sprung ");
  WriteBytes(Path("law.gdd"), text);
  ExpectLoadError(Path("law.gdd"), "uses the bond law 'Sprung', unknown to this program");
}

// A file written before the Beam law gained its last column (BendingSection) holds nine
// columns: it loads, the missing column at 0 (mid-span, the law as it was), the others as saved.
TEST_F(DomainFileTest, LawColumnAddedLaterLoadsAsZero) {
  DiscreteDomain d = MakeTwelve();
  d.SetBondLaw(0, "Beam", {72.5e9, 0.6, 0.17, 1e8, 0.01, 0.75});
  SaveText(d, Path("beam.gdd"));
  std::string text = ReadBytes(Path("beam.gdd"));
  const std::string column = " 0 14 bendingSection 0 1 7.50000000000000000e-01";
  const auto at = text.find(column), count = text.find(" 4 Beam 10 ");
  ASSERT_NE(at, std::string::npos);
  ASSERT_NE(count, std::string::npos);
  text.erase(at, column.size());
  text.replace(count, 11, " 4 Beam 9 ");
  WriteBytes(Path("old.gdd"), text);
  const DiscreteDomain old = DomainFile::Load(Path("old.gdd"));
  const DEM::BondLaw& law = old.Bonds().laws.Get(old.Bonds().law[0]);
  EXPECT_EQ(law.Column(DEM::BeamLaw::BendingSection), std::vector<double>{0.});
  EXPECT_EQ(law.Column(DEM::BeamLaw::DampingRatio), std::vector<double>{0.01});
  EXPECT_EQ(law.Column(DEM::BeamLaw::FailureStress), std::vector<double>{1e8});
  // More columns than the law has is still an error.
  text = ReadBytes(Path("beam.gdd"));
  text.replace(count, 12, " 4 Beam 11 ");
  WriteBytes(Path("new.gdd"), text);
  ExpectLoadError(Path("new.gdd"), "its bond law 'Beam' has 11 columns; this program's has 10");
}

TEST_F(DomainFileTest, ImplausibleCountsFailWithoutAllocating) {
  const auto start = std::chrono::steady_clock::now();
  std::string path = SaveEdited(MakeTwelve(), " 4 xMax 1 11 ", " 4 xMax 9000000000000000000 11 ");
  ExpectLoadError(path, "implausible entry count");
  SaveEdited(MakeTwelve(), " 4 xMax 1 11 ", " 4000000000000 xMax 1 11 ");
  ExpectLoadError(path, "implausible length");
  SaveEdited(MakeTwelve(), " 4 xMax 1 11 ", " 40 xMax 1 11 "); // plausible but wrong
  EXPECT_THROW((void)DomainFile::Load(path), Util::Error);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST_F(DomainFileTest, GarbledTextIsReported) {
  std::string path = SaveEdited(MakeTwelve(), "1.25000000000000000e-01", "1.2500000000000#e-01");
  ExpectLoadError(path, "truncated or corrupted");
  SaveEdited(MakeTwelve(), " 2 SI ", " 2 mm ");
  ExpectLoadError(path, "units 'mm'");
  SaveEdited(MakeTwelve(), " 10 end-of-gdd", " 10 end-of-ggg");
  ExpectLoadError(path, "end marker");
  SaveEdited(MakeTwelve(), " 10 end-of-gdd", " 10 end-of-gdd 7");
  ExpectLoadError(path, "unexpected data after");
}

// ----------------------------------------------------------------------------- atomic write

TEST_F(DomainFileTest, SaveLeavesNoTemporaryFile) {
  DomainFile::Save(MakeChain(), Path("a.gdd"));
  DomainFile::Save(MakeRich(), Path("a.gdd"), Compression::Gzip);
  EXPECT_EQ(Entries(), (std::vector<std::string>{"a.gdd"}));
  EXPECT_TRUE(DomainFile::Load(Path("a.gdd")) == MakeRich());
}

// Saving fails with a Util::Error naming the target, and the previous file is left intact.
void ExpectSaveFailsKeepingOld(const std::string& path, const std::string& oldBytes) {
  try {
    DomainFile::Save(MakeRich(), path);
    ADD_FAILURE() << "saving to " << path << " did not fail";
  } catch (const Util::Error& e) {
    EXPECT_EQ(e.Where().file, path);
    EXPECT_FALSE(e.Hint().empty());
  }
  if (!oldBytes.empty()) {
    EXPECT_EQ(ReadBytes(path), oldBytes);
  }
}

// Write permission withdrawn for a user; for root, who ignores permissions, a read-only file
// system (skipped where it cannot be mounted).
TEST_F(DomainFileTest, ReadOnlyDirectoryKeepsOldFile) {
  const std::string path = Path("locked/sample.gdd");
  const bool root = ::geteuid() == 0;
  std::optional<SmallFileSystem> readOnly;
  if (root) {
    readOnly.emplace(Path("locked"), "size=4m");
    if (!readOnly->Mounted()) GTEST_SKIP() << "root, and cannot mount a tmpfs here";
  }
  fs::create_directories(Path("locked"));
  DomainFile::Save(MakeChain(), path);
  const std::string old = ReadBytes(path);
  if (root)
    ASSERT_TRUE(readOnly->MakeReadOnly());
  else
    fs::permissions(Path("locked"), fs::perms::owner_read | fs::perms::owner_exec);
  ASSERT_NE(::access(Path("locked").c_str(), W_OK), 0);
  ExpectSaveFailsKeepingOld(path, old);
  if (!root) fs::permissions(Path("locked"), fs::perms::owner_all);
  EXPECT_EQ(Entries(), (std::vector<std::string>{"locked"}));
  EXPECT_EQ(std::distance(fs::directory_iterator(Path("locked")), fs::directory_iterator()), 1)
      << "a temporary file was left beside the old one";
  EXPECT_TRUE(DomainFile::Load(path) == MakeChain());
}

TEST_F(DomainFileTest, ParentIsARegularFile) {
  WriteBytes(Path("plainfile"), "not a folder");
  ExpectSaveFailsKeepingOld(Path("plainfile/sample.gdd"), "");
  EXPECT_EQ(ReadBytes(Path("plainfile")), "not a folder");
}

// Even root cannot open a directory for writing: block the temporary file's path with one.
TEST_F(DomainFileTest, BlockedTemporaryKeepsOldFile) {
  const std::string path = Path("sample.gdd");
  DomainFile::Save(MakeChain(), path);
  const std::string old = ReadBytes(path);
  fs::create_directory(path + ".tmp." + std::to_string(::getpid()));
  ExpectSaveFailsKeepingOld(path, old);
  EXPECT_TRUE(DomainFile::Load(path) == MakeChain());
}

// The rename fails (the target is a non-empty directory): the temporary file is removed.
TEST_F(DomainFileTest, FailedRenameRemovesTemporary) {
  const std::string path = Path("target.gdd");
  fs::create_directories(path + "/inside");
  ExpectSaveFailsKeepingOld(path, "");
  EXPECT_EQ(Entries(), (std::vector<std::string>{"target.gdd"}));
  EXPECT_TRUE(fs::is_directory(path + "/inside"));
}

// Three spheres of radii 0.25, 0.375, 0.625 m at x = 0, 1, 3 (density 2000), element 1 turned
// by the unit quaternion (1/2, 1/2, 1/2, 1/2), bonds 0-1 and 1-2 (rest lengths 1 and 2): every
// value the edits below look for is printed exactly.
DiscreteDomain MakeThree() {
  DiscreteDomain d;
  d.AddSphere({0., 0., 0.}, 0.25, 2000.);
  d.AddSphere({1., 0., 0.}, 0.375, 2000., Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5));
  d.AddSphere({3., 0., 0.}, 0.625, 2000.);
  d.AddBond(0, 1);
  d.AddBond(1, 2);
  return d;
}

// An array of doubles as the text archive writes it: count, values, non-finite patches.
std::string Array(const std::vector<double>& values, const std::string& patches = "0") {
  std::ostringstream out;
  out << std::scientific << std::setprecision(17) << ' ' << values.size();
  for (double v : values) out << ' ' << v;
  out << ' ' << patches << ' ';
  return out.str();
}

// The physical checks on load name the element or bond, say what is wrong, and give a hint.
TEST_F(DomainFileTest, NonPhysicalStateIsReported) {
  const std::string radii = Array({0.25, 0.375, 0.625});
  const std::string path = SaveEdited(MakeThree(), radii, Array({0.25, -0.375, 0.625}));
  ExpectLoadError(path, "element 1 has radius -0.375 m and density 2000 kg/m^3");
  // A NaN radius, stored as a non-finite patch (index 1, the bits of a quiet NaN).
  SaveEdited(MakeThree(), radii, Array({0.25, 0.375, 0.625}, "1 1 9221120237041090560"));
  ExpectLoadError(path, "element 1 has radius nan m");
  // A radius that no longer matches the mass and inertia.
  SaveEdited(MakeThree(), radii, Array({0.25, 0.5, 0.625}));
  ExpectLoadError(path, "not those of a sphere of its radius and density");
  SaveEdited(MakeThree(), Array({1., 2.}), Array({1., 0.}));
  ExpectLoadError(path, "bond 1 has rest length 0 m");
}

TEST_F(DomainFileTest, NonUnitOrNonFiniteOrientationIsReported) {
  const std::string path = Path("edited.gdd");
  const std::string w = Array({1., 0.5, 1.}); // of the orientation, then the initial one
  for (const auto& [to, needle] :
       {std::pair<std::string, std::string>{Array({1., 0.25, 1.}), "quaternion of norm 0.9013"},
        {Array({1., 0.5, 1.}, "1 1 9218868437227405312"), "quaternion of norm inf"}}) {
    SaveText(MakeThree(), path);
    std::string text = ReadBytes(path);
    const auto at = text.find(w);
    ASSERT_NE(at, std::string::npos);
    WriteBytes(path, text.replace(at, w.size(), to));
    ExpectLoadError(path, "element 1 has an orientation " + needle);
  }
}

TEST_F(DomainFileTest, DensityOtherThanTheMaterialsIsReported) {
  const std::string path =
      SaveEdited(MakeTwelve(), Array({2200., 2200., 2200.}), Array({2200., 2200., 2500.}));
  ExpectLoadError(path, "element 0 has density 2200 kg/m^3, not that of its material 'C'");
}

// A diverged state (NaN) or a bad law parameter is refused on save: the good file stays.
TEST_F(DomainFileTest, NonFiniteStateIsNotSaved) {
  const std::string path = Path("sample.gdd");
  DomainFile::Save(MakeThree(), path);
  const std::string old = ReadBytes(path);
  DiscreteDomain diverged = MakeThree();
  diverged.Elements().velocity.y[2] = std::numeric_limits<double>::quiet_NaN();
  DiscreteDomain badLaw = MakeThree();
  badLaw.MakeBeam(1, 1e9, 0.3, 0.5, 0.);
  badLaw.FindBondLaw<DEM::BeamLaw>()->Column(DEM::BeamLaw::FailureStress)[1] =
      std::numeric_limits<double>::infinity();
  for (const auto& [domain, needle] :
       {std::pair<const DiscreteDomain*, std::string>{&diverged,
                                                      "element 2 has a non-finite velocity"},
        {&badLaw, "bond 1 has a non-finite Beam parameter 'failureStress'"}}) {
    try {
      DomainFile::Save(*domain, path);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const Util::Error& e) {
      EXPECT_EQ(e.Where().file, path);
      EXPECT_NE(e.Message().find(needle), std::string::npos) << e.what();
      EXPECT_NE(e.Hint().find("unstable"), std::string::npos) << e.what();
    }
    EXPECT_EQ(ReadBytes(path), old);
  }
}

// The size estimate that the disk check of a run uses against the file Save writes.
TEST_F(DomainFileTest, EstimatedSizeIsWithinFivePercentOfTheFile) {
  DiscreteDomain chain;
  Noise noise(5);
  for (int i = 0; i < 2000; ++i)
    chain.AddSphere({1e-3 * i, 1e-5 * noise(), 0.}, 5e-4, 2200.);
  for (std::uint32_t i = 0; i + 1 < 2000; ++i) chain.MakeBeam(chain.AddBond(i, i + 1), 7e10, 0.3, 0.6, 1e8);
  noise.Fill(chain.Elements().velocity);
  chain.CreateElementSet("xMin").Add(0);
  SaveText(chain, Path("sized.gdd"));
  const double actual = static_cast<double>(fs::file_size(Path("sized.gdd")));
  EXPECT_NEAR(DomainFile::EstimatedSize(chain, Encoding::Text) / actual, 1., 0.05)
      << actual << " bytes";
  SaveText(MakeRich(), Path("rich.gdd")); // small: headers weigh; within 15 %
  EXPECT_NEAR(DomainFile::EstimatedSize(MakeRich(), Encoding::Text) /
                  static_cast<double>(fs::file_size(Path("rich.gdd"))),
              1., 0.15);
  // Binary: exact.
  for (const DiscreteDomain& d : {chain, MakeRich(), DiscreteDomain()}) {
    DomainFile::Save(d, Path("sized.gdd"));
    EXPECT_EQ(DomainFile::EstimatedSize(d), static_cast<double>(fs::file_size(Path("sized.gdd"))));
  }
}

// The disk a run plans for its checkpoints and frames: the file of the sample once its motion
// and its bonds' responses vary (uniform in the sample), at most what Estimate::Running says.
TEST_F(DomainFileTest, RunningEstimateBoundsTheFileOfARunningSample) {
  DiscreteDomain sample;
  for (int i = 0; i < 500; ++i) sample.AddSphere({1e-3 * i, 0., 0.}, 5e-4, 2200.);
  for (std::uint32_t i = 0; i + 1 < 500; ++i)
    sample.MakeBeam(sample.AddBond(i, i + 1), 7e10, 0.3, 0.6, 1e8);
  DiscreteDomain running = sample;
  Noise noise(11);
  auto& e = running.Elements();
  for (auto* a : {&e.velocity, &e.angularVelocity, &e.acceleration, &e.angularAcceleration,
                  &e.force, &e.torque, &e.position})
    noise.Fill(*a);
  auto& b = running.Bonds();
  for (auto* a : {&b.force1, &b.torque1, &b.torque2}) noise.Fill(*a);
  noise.Fill(b.axialForce);
  noise.Fill(b.stressRatio);
  DomainFile::Save(running, Path("running.gdd"));
  const double size = static_cast<double>(fs::file_size(Path("running.gdd")));
  EXPECT_LT(DomainFile::EstimatedSize(sample), size);
  EXPECT_LE(size, DomainFile::EstimatedSize(sample, Encoding::Binary,
                                            DomainFile::Estimate::Running));
}

// A file larger than what memory can load is refused before it is read (a sparse 1 TB file).
TEST_F(DomainFileTest, FileTooLargeForTheMemoryIsRefusedUpFront) {
  if (Util::ResourceLimits::AvailableMemory() >= 2.5e12) GTEST_SKIP() << "2.5 TB available";
  const std::string path = Path("huge.gdd");
  WriteBytes(path, "GranOO-gdd 5\n");
  std::error_code status;
  fs::resize_file(path, 1000000000000ULL, status);
  if (status) GTEST_SKIP() << "no sparse file here: " << status.message();
  ExpectLoadError(path, "loading it would need about 2.5 TB of memory");
}

TEST_F(DomainFileTest, InconsistentDomainIsNotSaved) {
  const std::string path = Path("sample.gdd");
  DomainFile::Save(MakeChain(), path);
  const std::string old = ReadBytes(path);
  DiscreteDomain broken = MakeRich();
  broken.Elements().velocity.y.pop_back();
  try {
    DomainFile::Save(broken, path);
    FAIL() << "no error";
  } catch (const Util::Error& e) {
    EXPECT_EQ(e.Where().file, path);
    EXPECT_NE(e.Message().find("'velocity.y' has 6 entries, expected 7"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(ReadBytes(path), old);
  DiscreteDomain badSet = MakeChain();
  badSet.CreateBondSet("ghost").Add(17);
  EXPECT_THROW(DomainFile::Save(badSet, path), Util::Error);
  EXPECT_EQ(ReadBytes(path), old);
  EXPECT_EQ(Entries(), (std::vector<std::string>{"sample.gdd"}));
}

} // namespace
