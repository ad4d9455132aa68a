#pragma once

#include "GranOO/Util/MathFunction.hpp"

#include <memory>
#include <vector>

namespace Util {

// Linear interpolation in a table of points, constant (first or last y) outside the table.
// At least two points, strictly increasing in x.
// XML: <PiecewiseLinear [VariableRef=".."]> <Point X=".." Y=".."/> ... </PiecewiseLinear>
class PiecewiseLinearFunction : public MathFunction {
public:
  struct Point {
    double x;
    double y;
  };

  // Throws Util::Error for fewer than two points or x not strictly increasing.
  explicit PiecewiseLinearFunction(std::vector<Point> points,
                                   Variable variable = Variable::Iteration);

  double Value(double x) const override;
  const std::vector<Point>& Points() const { return points_; }

  static std::unique_ptr<PiecewiseLinearFunction> FromXml(const XmlElement& kindElement);

private:
  std::vector<Point> points_;
};

} // namespace Util
