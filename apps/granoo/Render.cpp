#include "Commands.hpp"
#include "SphereRenderer.hpp"

#include "GranOO/DEM/DomainFile.hpp"
#include "GranOO/Util/Error.hpp"

#include <iostream>

namespace App {
namespace {

const char* const RenderUsage =
    "usage: granoo render FILE.gdd --out PICTURE.png [--color-by FIELD] [--view x|y|z|iso]\n"
    "                     [--size WxH] [--broken-bonds]\n"
    "\n"
    "Draws the spheres of a .gdd sample or frame (orthographic, shaded) into a PNG picture, no\n"
    "ParaView needed; a plane element (the tool) is its plane, translucent blue over what lies\n"
    "behind it, or a dark line seen edge-on. FIELD colours the spheres with a colour map (dark blue = lowest, yellow =\n"
    "highest; the range is written at the ends of the bar below):\n"
    "  radius        the element radius [m]\n"
    "  displacement  |x - x0|, the distance from the initial position [m]\n"
    "  velocity      |v| [m/s]\n"
    "  set:NAME      the elements of the element set NAME in orange, the others in grey\n"
    "Without --color-by the spheres are plain grey-blue.\n"
    "\n"
    "  --out FILE        the PNG to write (required)\n"
    "  --view V          x, y or z: looking along that axis (x from +x with y right; y from -y\n"
    "                    with x right; z from +z with x right), iso: from (1,-1,1) (default)\n"
    "  --size WxH        picture size in pixels (default 800x600)\n"
    "  --broken-bonds    a red mark where each broken bond was when it broke, drawn on top\n"
    "  --help            prints this help\n";

SphereRenderer::View ParseView(const std::string& text) {
  if (text == "x") return SphereRenderer::View::X;
  if (text == "y") return SphereRenderer::View::Y;
  if (text == "z") return SphereRenderer::View::Z;
  if (text == "iso") return SphereRenderer::View::Iso;
  throw Util::Error("unknown view '" + text + "'", {}, "--view takes x, y, z or iso");
}

void ParseSize(const std::string& text, int& width, int& height) {
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &width, &height, &tail) != 2 || width < 16 ||
      height < 16 || width > 16384 || height > 16384)
    throw Util::Error("bad picture size '" + text + "'",
                      {}, "--size takes WxH in pixels, each 16..16384, e.g. --size 800x600");
}

// The colours of the spheres: the field of each element, or the membership of a set.
void ColourBy(const DEM::DiscreteDomain& domain, const std::string& field,
              SphereRenderer::Scene& scene, const std::vector<std::uint32_t>& shown) {
  const DEM::ElementArrays& e = domain.Elements();
  if (field.empty()) return;
  if (field.rfind("set:", 0) == 0) {
    const DEM::ElementSet set = domain.GetElementSet(field.substr(4));
    for (std::uint32_t i : shown) scene.values.push_back(set.Contains(i) ? 1. : 0.);
    scene.categorical = true;
    return;
  }
  for (std::uint32_t i : shown) {
    if (field == "radius") scene.values.push_back(e.radius[i]);
    else if (field == "displacement")
      scene.values.push_back((e.position.Get(i) - e.initialPosition.Get(i)).norm());
    else scene.values.push_back(e.velocity.Get(i).norm());
  }
}

const std::string& CheckField(const std::string& field) {
  if (field != "radius" && field != "displacement" && field != "velocity" &&
      (field.rfind("set:", 0) != 0 || field.size() == 4))
    throw Util::Error("unknown field '" + field + "'", {},
                      "--color-by takes radius, displacement, velocity or set:NAME");
  return field;
}

} // namespace

int RenderCommand(const std::vector<std::string>& arguments) {
  const Util::CommandLine a =
      ParseArguments("render", arguments,
                     {{"--out", 1}, {"--color-by", 1}, {"--view", 1}, {"--size", 1},
                      {"--broken-bonds", 0}},
                     1);
  if (a.Has("--help") || a.Has("-h")) {
    std::cout << RenderUsage;
    return 0;
  }
  if (a.Positionals().empty())
    throw Util::Error("no sample file given", {},
                      "usage: granoo render FILE.gdd --out PICTURE.png");
  const std::string& file = a.Positionals().front();
  const std::string out = a.Text("--out", std::string());
  if (out.empty()) throw Util::Error("no output given", {}, "add --out PICTURE.png");
  const std::string field = a.Has("--color-by") ? CheckField(a.Text("--color-by")) : "";
  const SphereRenderer::View view =
      a.Has("--view") ? ParseView(a.Text("--view")) : SphereRenderer::View::Iso;
  int width = 800, height = 600;
  if (a.Has("--size")) ParseSize(a.Text("--size"), width, height);
  const bool brokenBonds = a.Has("--broken-bonds");

  const DEM::DiscreteDomain domain = DEM::DomainFile::Load(file);
  const DEM::ElementArrays& e = domain.Elements();
  SphereRenderer::Scene scene;
  std::vector<std::uint32_t> shown;
  for (std::uint32_t i = 0; i < e.Size(); ++i)
    if (e.shape[i] == DEM::ElementShape::Sphere) {
      shown.push_back(i);
      scene.centres.push_back(e.position.Get(i));
      scene.radii.push_back(e.radius[i]);
    } else {
      scene.planes.push_back({e.position.Get(i), e.PlaneNormal(i)});
    }
  ColourBy(domain, field, scene, shown);
  if (brokenBonds) {
    const DEM::BondArrays& b = domain.Bonds();
    for (std::size_t k = 0; k < b.Size(); ++k)
      if (b.broken[k]) scene.markers.push_back(b.brokenPosition.Get(k));
  }
  SphereRenderer(view, width, height).Render(scene).Save(out);
  std::cout << out << '\n';
  return 0;
}

} // namespace App
