#pragma once

// Helpers for writing plugins, shared by the standard ones and installed for users' own
// (examples/custom-plugin): attributes read with their declared defaults, checks that name
// the attribute, file names in OutDir, set lookups, renumbering after removals.

#include "GranOO/DEM/ComputeProblem.hpp"
#include "GranOO/DEM/Renumbering.hpp"
#include "GranOO/Util/AttributeSpec.hpp"
#include "GranOO/Util/Error.hpp"
#include "GranOO/Util/XmlElement.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace Plugins {

// The attribute name of specs, or a programming error.
const Util::AttributeSpec& FindSpec(const std::vector<Util::AttributeSpec>& specs,
                                    const std::string& name);

// The value of a declared attribute: as written in the element, else the declaration's default
// (so each default is written once, in the plugin's declaration). A required attribute that is
// absent throws at the element.
double ReadDouble(const Util::XmlElement& element, const std::vector<Util::AttributeSpec>& specs,
                  const std::string& name);
int ReadInt(const Util::XmlElement& element, const std::vector<Util::AttributeSpec>& specs,
            const std::string& name);
bool ReadBool(const Util::XmlElement& element, const std::vector<Util::AttributeSpec>& specs,
              const std::string& name);
std::string ReadString(const Util::XmlElement& element,
                       const std::vector<Util::AttributeSpec>& specs, const std::string& name);

// A declared attribute naming one axis (X, Y or Z, either case): 0, 1 or 2 (else Util::Error).
int ReadAxis(const Util::XmlElement& element, const std::vector<Util::AttributeSpec>& specs,
             const std::string& name);

// Throws Util::Error(message, element.Where(attribute), hint) unless ok.
void Require(bool ok, const Util::XmlElement& element, const std::string& attribute,
             const std::string& message, const std::string& hint);

// A number for messages ("1.2e-06"), six significant digits.
std::string Text(double value);

// "OutDir/<name>_<iteration zero-padded to 8 digits><extension>", so that the names sort.
std::string IterationFile(const DEM::ComputeProblem& problem, const std::string& name,
                          std::int64_t iteration, const std::string& extension = ".gdd");

// A declared attribute naming a file prefix in OutDir: plain and non-empty (else Util::Error).
std::string ReadFilePrefix(const Util::XmlElement& element,
                           const std::vector<Util::AttributeSpec>& specs, const std::string& name);

// The indices of an element set of the domain (Util::Error listing the known sets otherwise).
std::vector<std::uint32_t> ElementIndices(const DEM::DiscreteDomain& domain, const std::string& id);

// The mean radius of the spheres among `members` (planes left out); 1 when there is none.
double MeanSphereRadius(const DEM::DiscreteDomain& domain, const std::vector<std::uint32_t>& members);

using DEM::KeepIf;
using DEM::KeepRenumbered;

// The Util::Error of a plugin that cannot follow a removal of elements.
Util::Error CannotFollowRemoval(const std::string& plugin, const std::string& why);

// Sums the domain's kinetic energy again (thesis eq D.8) after a plugin imposed velocities.
void SumKineticEnergy(DEM::DiscreteDomain& domain);

// Rotation vector (axis * angle, angle in [0, pi]) of a unit quaternion: the inverse of
// DEM::RotationMath::FromRotationVector.
Eigen::Vector3d RotationVector(const Eigen::Quaterniond& q);

} // namespace Plugins
