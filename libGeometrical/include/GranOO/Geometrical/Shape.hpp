#pragma once

#include "GranOO/Geometrical/BoundingBox.hpp"
#include "GranOO/Geometrical/Frame.hpp"
#include "GranOO/Geometrical/Point.hpp"
#include "GranOO/Geometrical/Quaternion.hpp"

#include <Eigen/Core>

namespace Geom {

// Abstract shape (thesis §2.4.1, Fig 2.8). A shape owns a Frame that places and orients it: the
// shape is described in that local frame (e.g. the axis of a Cylinder is the local x axis). The
// placement is copied in at construction; coordinates may be expressed in GetFrame() as long as
// the shape lives.
class Shape {
public:
  virtual ~Shape() = default;

  const Frame& GetFrame() const { return frame_; }
  // Translate the shape: the new origin of its frame, given in any frame.
  void SetOrigin(const Point& origin) { frame_.SetOrigin(origin); }
  // Rotate the shape: the new orientation of its frame, given in any frame.
  virtual void SetOrientation(const Quaternion& orientation) { frame_.SetOrientation(orientation); }

  // Exact axis-aligned bounding box in the global frame.
  virtual BoundingBox GetBoundingBox() const = 0;
  // Whether the point (expressed in any frame) belongs to the shape; the boundary counts as
  // inside.
  virtual bool Contains(const Point& p) const = 0;
  // "Sphere", "Box", ...
  virtual const char* GetTypeName() const = 0;

protected:
  explicit Shape(const Frame& placement) : frame_(placement) {}
  Shape(const Shape&) = default;
  Shape& operator=(const Shape&) = default;

  // Coordinates of p in the shape's local frame.
  Eigen::Vector3d ToLocal(const Point& p) const {
    return Frame::ConvertPoint(p.GetEigen(), p.GetFrame(), frame_);
  }
  // Unit local axes expressed in the global frame.
  Eigen::Vector3d GlobalAxis(int i) const {
    return frame_.VectorToGlobal(Eigen::Vector3d::Unit(i));
  }

private:
  Frame frame_;
};

} // namespace Geom
