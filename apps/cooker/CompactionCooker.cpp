#include "CompactionCooker.hpp"

#include "DynamicCompaction.hpp"
#include "GridPlacement.hpp"
#include "GrowthCompaction.hpp"
#include "SampleCutter.hpp"
#include "SampleBuilder.hpp"

#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/ResourceLimits.hpp"

#include <chrono>
#include <cmath>
#include <string>

namespace {

constexpr double BulkFraction = 0.655;  // interior fraction of the cooked samples (chi 0.25)
constexpr double WallLayer = 0.25;      // depleted layer at the walls [mean radii], calibrated
constexpr double NarrowestDiameters = 4.; // the narrowest dimension spans at least 4 mean diameters
constexpr double CutMargin = 1.5;       // cut samples: compaction walls this far out [mean radii]
constexpr double CutDepth = 0.6;        // ... and centres kept this deep in the target [mean radii]

std::string Text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

void CheckPositive(double value, const std::string& what) {
  if (!(value > 0.) || !std::isfinite(value))
    throw Util::Error(what + " must be positive and finite, got " + Text(value), {},
                      "run 'cooker --help'");
}

double Volume(const CookOptions& o) {
  return o.shape == Container::Kind::Cylinder ? M_PI * o.radius * o.radius * o.length
                                              : o.size.prod();
}

// The walls' area over the volume (a periodic box has no walls across its periodic axes).
double SurfaceOverVolume(const CookOptions& o) {
  if (o.shape == Container::Kind::Cylinder) return 2. / o.length + 2. / o.radius;
  double sum = 0.;
  for (int a = 0; a < 3; ++a)
    if (!o.periodic[a]) sum += 2. / o.size[a];
  return sum;
}

double Narrowest(const CookOptions& o) {
  return o.shape == Container::Kind::Cylinder ? std::min(2. * o.radius, o.length) : o.size.minCoeff();
}

// Mean radius for a volume fraction f: N 4/3 pi E[r^3] = f V with E[r^3] = r^3 (1 + chi^2 / 4)
// for the uniform law of dispersion chi.
double RadiusFor(const CookOptions& o, double fraction) {
  const double moment = 1. + o.dispersion * o.dispersion / 4.;
  return std::cbrt(fraction * Volume(o) / (static_cast<double>(o.count) * 4. / 3. * M_PI * moment));
}

} // namespace

double CompactionCooker::ExpectedFraction(const CookOptions& o) {
  if (o.surface == CookOptions::Surface::Cut) return BulkFraction; // no depleted wall layer
  double fraction = BulkFraction;
  for (int it = 0; it < 20; ++it)
    fraction = BulkFraction * std::max(0.5, 1. - WallLayer * SurfaceOverVolume(o) * RadiusFor(o, fraction));
  return fraction;
}

double CompactionCooker::MeanRadius(const CookOptions& o) { return RadiusFor(o, ExpectedFraction(o)); }

void CompactionCooker::Check(const CookOptions& o) {
  if (o.shape == Container::Kind::Cylinder) {
    CheckPositive(o.length, "--length");
    CheckPositive(o.radius, "--radius");
  } else {
    for (int a = 0; a < 3; ++a) CheckPositive(o.size[a], "--size");
  }
  CheckPositive(o.density, "--density");
  if (o.periodic[0] || o.periodic[1] || o.periodic[2]) {
    if (o.shape != Container::Kind::Box)
      throw Util::Error("--periodic needs a box", {}, "cooker box --size LX LY LZ --periodic xz");
    if (o.method != CookOptions::Method::Growth || o.surface != CookOptions::Surface::Walls)
      throw Util::Error("--periodic compacts by radius growth between walls on the other axes",
                        {}, "add --method growth --surface walls");
  }
  if (o.count < 2) throw Util::Error("--count must be at least 2, got " + std::to_string(o.count));
  if (o.count > 50'000'000) throw Util::Error("--count " + std::to_string(o.count) + " is too large");
  if (!(o.dispersion >= 0. && o.dispersion <= 1.))
    throw Util::Error("--dispersion must be in [0, 1] (chi = (Rmax - Rmin) / mean R), got " +
                      Text(o.dispersion));
  if (!(o.contactTolerance >= 0. && o.contactTolerance <= 0.5))
    throw Util::Error("--contact-tolerance must be in [0, 0.5] mean radii, got " + Text(o.contactTolerance));
  const double r = MeanRadius(o);
  if (Narrowest(o) < 2. * NarrowestDiameters * r) {
    // the smallest count whose mean radius fits
    CookOptions probe = o;
    long lo = o.count, hi = o.count;
    while (Narrowest(probe) < 2. * NarrowestDiameters * MeanRadius(probe)) probe.count = hi *= 2;
    while (hi - lo > 1) {
      probe.count = (lo + hi) / 2;
      (Narrowest(probe) < 2. * NarrowestDiameters * MeanRadius(probe) ? lo : hi) = probe.count;
    }
    throw Util::Error("--count " + std::to_string(o.count) + " is too small for this " +
                          (o.shape == Container::Kind::Cylinder ? "cylinder" : "box") +
                          ": the elements' mean radius would be " + Text(r) +
                          " m, and the narrowest dimension (" + Text(Narrowest(o)) +
                          " m) must span at least " + Text(NarrowestDiameters) + " mean diameters",
                      {}, "use --count " + std::to_string(hi) + " or more, or a larger shape");
  }
}

namespace {

// The target (reduced units: lengths over `unit`), axis x from 0, centred on y = z = 0,
// grown by `margin` on every face.
Container Target(const CookOptions& o, double unit, double margin) {
  Container c;
  c.kind = o.shape;
  if (o.shape == Container::Kind::Cylinder) {
    c.xLo = -margin, c.xHi = o.length / unit + margin;
    c.radius = o.radius / unit + margin;
  } else {
    c.xLo = -margin, c.xHi = o.size.x() / unit + margin;
    c.yHi = 0.5 * o.size.y() / unit + margin, c.yLo = -c.yHi;
    c.zHi = 0.5 * o.size.z() / unit + margin, c.zLo = -c.zHi;
    c.periodic = o.periodic;
  }
  return c;
}

// Volume and area of a container grown (or shrunk, margin < 0) by margin.
double VolumeOf(const Container& c) { return c.Volume(); }
double AreaOf(const Container& c) { return 2. * c.EndArea() + c.LateralArea(); }

} // namespace

CompactionCooker::Result CompactionCooker::Cook(const CookOptions& o) {
  Check(o);
  const auto start = std::chrono::steady_clock::now();
  Result result;
  result.expectedFraction = ExpectedFraction(o);
  const double unit = MeanRadius(o);
  result.lengthUnit = unit;
  const bool cut = o.surface == CookOptions::Surface::Cut;

  // Cut samples are compacted in walls CutMargin larger; enough elements are compacted for
  // `count` of them to lie CutDepth deep in the target at the bulk density (the container's
  // wall layer is depleted), plus 2%.
  const Container target = Target(o, unit, 0.);
  const Container container = Target(o, unit, cut ? CutMargin : 0.);
  std::size_t total = static_cast<std::size_t>(o.count);
  if (cut) {
    const Container kept = Target(o, unit, -CutDepth);
    const double wallLoss = 1. - WallLayer * AreaOf(container) / VolumeOf(container);
    total = static_cast<std::size_t>(std::ceil(
        1.02 * static_cast<double>(o.count) * VolumeOf(container) * wallLoss / VolumeOf(kept)));
  }
  Random random(o.seed);
  const std::vector<double> radii = GridPlacement::DrawRadii(total, o.dispersion, random);
  result.outcome = o.method == CookOptions::Method::Dynamic
                       ? DynamicCompaction::Run(container, radii, o.parameters, random, o.verbose)
                       : GrowthCompaction::Run(container, radii, o.parameters, random, o.verbose);
  SampleBuilder::FaceRule faces;
  if (cut) {
    const SampleCutter::Result c = SampleCutter::Run(result.outcome.packing, target,
                                                     static_cast<std::size_t>(o.count), CutDepth);
    result.cutScale = c.scale;
    result.dropped = c.dropped;
    faces.radiusWeight = 0., faces.band = CutDepth + 1.;
  }
  result.domain = SampleBuilder::Build(result.outcome.packing, target, unit, o.density,
                                       o.contactTolerance, faces);
  result.outcome.packing = Packing();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void CompactionCooker::RequireMemory(double count, const std::string& countText) {
  Util::ResourceLimits::RequireMemory(8.5e3 * count, "cooking " + countText + " elements",
                                      "cook fewer elements, or on a larger machine");
}
