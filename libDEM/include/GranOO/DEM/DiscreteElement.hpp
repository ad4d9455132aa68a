#pragma once

#include "GranOO/DEM/DiscreteDomain.hpp"
#include "GranOO/Geometrical/Point.hpp"
#include "GranOO/Geometrical/Quaternion.hpp"
#include "GranOO/Geometrical/Vector.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace DEM {

// Handle over one element of a DiscreteDomain: cheap to copy, valid while the element exists.
// Geometry is returned as libGeometrical entities in the global frame.
class DiscreteElement {
public:
  DiscreteElement(DiscreteDomain& domain, std::uint32_t index) : domain_(&domain), index_(index) {
    domain.CheckElementIndex(index, "DiscreteElement");
  }

  std::uint32_t GetIndex() const { return index_; }
  ElementShape GetShape() const { return E().shape[index_]; }
  Geom::Point GetGravityCenter() const { return Geom::Point(E().position.Get(index_)); }
  void SetGravityCenter(const Geom::Point& p) { E().position.Set(index_, p.GetEigen()); }
  Geom::Quaternion GetOrientation() const;
  void SetOrientation(const Geom::Quaternion& q);
  Geom::Vector GetVelocity() const { return Geom::Vector(E().velocity.Get(index_)); }
  void SetVelocity(const Geom::Vector& v) { E().velocity.Set(index_, v.GetEigen()); }
  Geom::Vector GetAngularVelocity() const { return Geom::Vector(E().angularVelocity.Get(index_)); }
  void SetAngularVelocity(const Geom::Vector& w) { E().angularVelocity.Set(index_, w.GetEigen()); }
  Geom::Vector GetForce() const { return Geom::Vector(E().force.Get(index_)); }
  Geom::Vector GetTorque() const { return Geom::Vector(E().torque.Get(index_)); }
  void AddForce(const Geom::Vector& f) { E().force.Add(index_, f.GetEigen()); }
  void AddTorque(const Geom::Vector& t) { E().torque.Add(index_, t.GetEigen()); }
  Geom::Vector GetDisplacement() const;
  double GetRadius() const { return E().radius[index_]; }
  double GetDensity() const { return E().density[index_]; }
  void SetDensity(double density) { domain_->SetDensity(index_, density); }
  double GetMass() const { return E().mass[index_]; }
  double GetInertia() const { return E().inertia[index_]; }
  // Bonds tied to this element (broken ones included).
  std::vector<std::uint32_t> GetBondList() const;
  std::vector<std::string> GetSets() const { return domain_->SetsOfElement(index_); }

private:
  ElementArrays& E() const { return domain_->Elements(); }
  DiscreteDomain* domain_;
  std::uint32_t index_;
};

} // namespace DEM
