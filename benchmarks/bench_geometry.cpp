// libGeometrical against raw Eigen on the operations of the thesis's Fig 2.9 (thesis §2.4.1):
// matrix·vector product, normalisation with and without assignment, dot and cross products,
// vector addition and scaling, quaternion product and quaternion rotation of a vector.
//
// Each benchmark runs one operation over kSize elements held in arrays; all versions read
// identical values. Three versions per operation:
//  * Geom: our types, in the global frame;
//  * Eigen: raw Eigen types in packed arrays (the reference; goal: Geom within 1.2x);
//  * EigenFramed: raw Eigen operations on the same memory layout as ours, an Eigen object plus
//    an 8-byte frame pointer copied to the result (for vectors, the 32-byte-aligned record
//    {x, y, z, frame} of Geom::Vector), written the plain way: what the compiler makes of the
//    layout by itself. Geom below EigenFramed is the gain of our record-wise SIMD code (one
//    256-bit load and store per vector); any remaining gap to Eigen is the price of the frame.
#include "GranOO/Geometrical/Matrix.hpp"
#include "GranOO/Geometrical/Quaternion.hpp"
#include "GranOO/Geometrical/Vector.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <random>
#include <vector>

namespace {

constexpr int kSize = 1024;

struct alignas(32) FramedVector {
  Eigen::Vector3d v;
  const void* frame;
};
struct FramedMatrix {
  Eigen::Matrix3d m;
  const void* frame;
};
struct FramedQuaternion {
  Eigen::Quaterniond q;
  const void* frame;
};

struct Data {
  std::vector<FramedVector> fa, fb, fc;
  std::vector<FramedMatrix> fm;
  std::vector<FramedQuaternion> fqa, fqb, fqc;
  std::vector<double> fd;
  std::vector<Eigen::Vector3d> ea, eb, ec;
  std::vector<Eigen::Matrix3d> em;
  std::vector<Eigen::Quaterniond> eqa, eqb, eqc;
  std::vector<double> ed;
  std::vector<Geom::Vector> ga, gb, gc;
  std::vector<Geom::Matrix> gm;
  std::vector<Geom::Quaternion> gqa, gqb, gqc;
  std::vector<double> gd;

  Data() {
    std::mt19937_64 engine(2024);
    std::uniform_real_distribution<double> u(-1., 1.);
    auto vec = [&] { return Eigen::Vector3d(u(engine), u(engine), u(engine)); };
    auto quat = [&] {
      Eigen::Quaterniond q(u(engine), u(engine), u(engine), u(engine));
      q.normalize();
      return q;
    };
    for (int i = 0; i < kSize; ++i) {
      ea.push_back(vec());
      eb.push_back(vec());
      Eigen::Matrix3d m;
      m << vec(), vec(), vec();
      em.push_back(m);
      eqa.push_back(quat());
      eqb.push_back(quat());
      ga.emplace_back(ea.back());
      gb.emplace_back(eb.back());
      gm.emplace_back(em.back());
      gqa.emplace_back(eqa.back());
      gqb.emplace_back(eqb.back());
      fa.push_back({ea.back(), &Geom::Frame::Global()});
      fb.push_back({eb.back(), &Geom::Frame::Global()});
      fm.push_back({em.back(), &Geom::Frame::Global()});
      fqa.push_back({eqa.back(), &Geom::Frame::Global()});
      fqb.push_back({eqb.back(), &Geom::Frame::Global()});
    }
    fc.resize(kSize);
    fqc.resize(kSize);
    fd.resize(kSize);
    ec.resize(kSize);
    gc.resize(kSize);
    eqc.resize(kSize);
    gqc.resize(kSize);
    ed.resize(kSize);
    gd.resize(kSize);
  }
};

Data& D() {
  static Data data;
  return data;
}

// Runs `body(i)` over all elements per iteration; the outputs are stored in arrays that the
// compiler must assume are read afterwards. The bodies index raw pointers held in locals: a
// store of a frame pointer (any pointer type, for GCC's alias analysis) could otherwise alias
// the std::vector internals and force a reload per element, a cost of the benchmark harness,
// not of the operation.
template <typename Body>
void Run(benchmark::State& state, Body body, const void* out) {
  for (auto _ : state) {
    for (int i = 0; i < kSize; ++i) body(i);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kSize);
}

// n°1: matrix·vector product with assignment.
void MatVec_Geom(benchmark::State& s) {
  Data& d = D();
  auto* ga = d.ga.data();
  auto* gc = d.gc.data();
  auto* gm = d.gm.data();
  Run(s, [=](int i) { gc[i] = gm[i] * ga[i]; }, gc);
}
void MatVec_Eigen(benchmark::State& s) {
  Data& d = D();
  auto* ea = d.ea.data();
  auto* ec = d.ec.data();
  auto* em = d.em.data();
  Run(s, [=](int i) { ec[i] = em[i] * ea[i]; }, ec);
}
void MatVec_EigenFramed(benchmark::State& s) {
  Data& d = D();
  auto* fa = d.fa.data();
  auto* fc = d.fc.data();
  auto* fm = d.fm.data();
  Run(s, [=](int i) { fc[i] = FramedVector{fm[i].m * fa[i].v, fa[i].frame}; }, fc);
}

// n°4: normalisation with assignment, w = v.Unit().
void Unit_Geom(benchmark::State& s) {
  Data& d = D();
  auto* ga = d.ga.data();
  auto* gc = d.gc.data();
  Run(s, [=](int i) { gc[i] = ga[i].Unit(); }, gc);
}
void Unit_Eigen(benchmark::State& s) {
  Data& d = D();
  auto* ea = d.ea.data();
  auto* ec = d.ec.data();
  Run(s, [=](int i) { ec[i] = ea[i].normalized(); }, ec);
}
void Unit_EigenFramed(benchmark::State& s) {
  Data& d = D();
  auto* fa = d.fa.data();
  auto* fc = d.fc.data();
  Run(s, [=](int i) { fc[i] = FramedVector{fa[i].v.normalized(), fa[i].frame}; }, fc);
}

// n°10: normalisation without assignment, v.Normalize() (in place).
void Normalize_Geom(benchmark::State& s) {
  Data& d = D();
  auto* gb = d.gb.data();
  Run(s, [=](int i) { gb[i].Normalize(); }, gb);
}
void Normalize_Eigen(benchmark::State& s) {
  Data& d = D();
  auto* eb = d.eb.data();
  Run(s, [=](int i) { eb[i].normalize(); }, eb);
}
void Normalize_EigenFramed(benchmark::State& s) {
  Data& d = D();
  auto* fb = d.fb.data();
  Run(s, [=](int i) { fb[i].v.normalize(); }, fb);
}

void Dot_Geom(benchmark::State& s) {
  Data& d = D();
  auto* ga = d.ga.data();
  auto* gb = d.gb.data();
  auto* gd = d.gd.data();
  Run(s, [=](int i) { gd[i] = ga[i] * gb[i]; }, gd);
}
void Dot_Eigen(benchmark::State& s) {
  Data& d = D();
  auto* ea = d.ea.data();
  auto* eb = d.eb.data();
  auto* ed = d.ed.data();
  Run(s, [=](int i) { ed[i] = ea[i].dot(eb[i]); }, ed);
}
void Dot_EigenFramed(benchmark::State& s) {
  Data& d = D();
  auto* fa = d.fa.data();
  auto* fb = d.fb.data();
  auto* fd = d.fd.data();
  Run(s, [=](int i) { fd[i] = fa[i].v.dot(fb[i].v); }, fd);
}

void Cross_Geom(benchmark::State& s) {
  Data& d = D();
  auto* ga = d.ga.data();
  auto* gb = d.gb.data();
  auto* gc = d.gc.data();
  Run(s, [=](int i) { gc[i] = ga[i] ^ gb[i]; }, gc);
}
void Cross_Eigen(benchmark::State& s) {
  Data& d = D();
  auto* ea = d.ea.data();
  auto* eb = d.eb.data();
  auto* ec = d.ec.data();
  Run(s, [=](int i) { ec[i] = ea[i].cross(eb[i]); }, ec);
}
void Cross_EigenFramed(benchmark::State& s) {
  Data& d = D();
  auto* fa = d.fa.data();
  auto* fb = d.fb.data();
  auto* fc = d.fc.data();
  Run(s, [=](int i) { fc[i] = FramedVector{fa[i].v.cross(fb[i].v), fa[i].frame}; }, fc);
}

void Add_Geom(benchmark::State& s) {
  Data& d = D();
  auto* ga = d.ga.data();
  auto* gb = d.gb.data();
  auto* gc = d.gc.data();
  Run(s, [=](int i) { gc[i] = ga[i] + gb[i]; }, gc);
}
void Add_Eigen(benchmark::State& s) {
  Data& d = D();
  auto* ea = d.ea.data();
  auto* eb = d.eb.data();
  auto* ec = d.ec.data();
  Run(s, [=](int i) { ec[i] = ea[i] + eb[i]; }, ec);
}
void Add_EigenFramed(benchmark::State& s) {
  Data& d = D();
  auto* fa = d.fa.data();
  auto* fb = d.fb.data();
  auto* fc = d.fc.data();
  Run(s, [=](int i) { fc[i] = FramedVector{fa[i].v + fb[i].v, fa[i].frame}; }, fc);
}

void Scale_Geom(benchmark::State& s) {
  Data& d = D();
  auto* ga = d.ga.data();
  auto* gc = d.gc.data();
  Run(s, [=](int i) { gc[i] = ga[i] * 1.5; }, gc);
}
void Scale_Eigen(benchmark::State& s) {
  Data& d = D();
  auto* ea = d.ea.data();
  auto* ec = d.ec.data();
  Run(s, [=](int i) { ec[i] = ea[i] * 1.5; }, ec);
}
void Scale_EigenFramed(benchmark::State& s) {
  Data& d = D();
  auto* fa = d.fa.data();
  auto* fc = d.fc.data();
  Run(s, [=](int i) { fc[i] = FramedVector{fa[i].v * 1.5, fa[i].frame}; }, fc);
}

void QuatProduct_Geom(benchmark::State& s) {
  Data& d = D();
  auto* gqa = d.gqa.data();
  auto* gqb = d.gqb.data();
  auto* gqc = d.gqc.data();
  Run(s, [=](int i) { gqc[i] = gqa[i] * gqb[i]; }, gqc);
}
void QuatProduct_Eigen(benchmark::State& s) {
  Data& d = D();
  auto* eqa = d.eqa.data();
  auto* eqb = d.eqb.data();
  auto* eqc = d.eqc.data();
  Run(s, [=](int i) { eqc[i] = eqa[i] * eqb[i]; }, eqc);
}
void QuatProduct_EigenFramed(benchmark::State& s) {
  Data& d = D();
  auto* fqa = d.fqa.data();
  auto* fqb = d.fqb.data();
  auto* fqc = d.fqc.data();
  Run(s, [=](int i) { fqc[i] = FramedQuaternion{fqa[i].q * fqb[i].q, fqa[i].frame}; }, fqc);
}

void QuatRotate_Geom(benchmark::State& s) {
  Data& d = D();
  auto* ga = d.ga.data();
  auto* gc = d.gc.data();
  auto* gqa = d.gqa.data();
  Run(s, [=](int i) { gc[i] = gqa[i].Rotate(ga[i]); }, gc);
}
void QuatRotate_Eigen(benchmark::State& s) {
  Data& d = D();
  auto* ea = d.ea.data();
  auto* ec = d.ec.data();
  auto* eqa = d.eqa.data();
  Run(s, [=](int i) { ec[i] = eqa[i] * ea[i]; }, ec);
}
void QuatRotate_EigenFramed(benchmark::State& s) {
  Data& d = D();
  auto* fa = d.fa.data();
  auto* fc = d.fc.data();
  auto* fqa = d.fqa.data();
  Run(s, [=](int i) { fc[i] = FramedVector{fqa[i].q * fa[i].v, fa[i].frame}; }, fc);
}

} // namespace

BENCHMARK(MatVec_Geom);
BENCHMARK(MatVec_Eigen);
BENCHMARK(MatVec_EigenFramed);
BENCHMARK(Unit_Geom);
BENCHMARK(Unit_Eigen);
BENCHMARK(Unit_EigenFramed);
BENCHMARK(Normalize_Geom);
BENCHMARK(Normalize_Eigen);
BENCHMARK(Normalize_EigenFramed);
BENCHMARK(Dot_Geom);
BENCHMARK(Dot_Eigen);
BENCHMARK(Dot_EigenFramed);
BENCHMARK(Cross_Geom);
BENCHMARK(Cross_Eigen);
BENCHMARK(Cross_EigenFramed);
BENCHMARK(Add_Geom);
BENCHMARK(Add_Eigen);
BENCHMARK(Add_EigenFramed);
BENCHMARK(Scale_Geom);
BENCHMARK(Scale_Eigen);
BENCHMARK(Scale_EigenFramed);
BENCHMARK(QuatProduct_Geom);
BENCHMARK(QuatProduct_Eigen);
BENCHMARK(QuatProduct_EigenFramed);
BENCHMARK(QuatRotate_Geom);
BENCHMARK(QuatRotate_Eigen);
BENCHMARK(QuatRotate_EigenFramed);

BENCHMARK_MAIN();
