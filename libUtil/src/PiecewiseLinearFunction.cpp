#include "GranOO/Util/PiecewiseLinearFunction.hpp"

#include "GranOO/Util/StringConversion.hpp"
#include "GranOO/Util/XmlElement.hpp"

#include <algorithm>
#include <utility>

namespace Util {
namespace {

void CheckIncreasing(const std::vector<PiecewiseLinearFunction::Point>& points) {
  if (points.size() < 2)
    throw Error("a piecewise-linear function needs at least two points, got " +
                std::to_string(points.size()));
  for (std::size_t i = 1; i < points.size(); ++i)
    if (!(points[i].x > points[i - 1].x))
      throw Error(
          "point " + std::to_string(i + 1) + " has X = " + StringConversion::ToText(points[i].x) +
              ", not greater than the previous X = " + StringConversion::ToText(points[i - 1].x),
          {}, "list the points in strictly increasing X");
}

} // namespace

PiecewiseLinearFunction::PiecewiseLinearFunction(std::vector<Point> points, Variable variable)
    : MathFunction(variable), points_(std::move(points)) {
  CheckIncreasing(points_);
}

double PiecewiseLinearFunction::Value(double x) const {
  if (x <= points_.front().x) return points_.front().y;
  if (x >= points_.back().x) return points_.back().y;
  // First point with X > x; x lies in [previous X, its X).
  const auto after = std::upper_bound(points_.begin(), points_.end(), x,
                                      [](double value, const Point& p) { return value < p.x; });
  const Point& a = *(after - 1);
  const Point& b = *after;
  return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
}

std::unique_ptr<PiecewiseLinearFunction>
PiecewiseLinearFunction::FromXml(const XmlElement& kindElement) {
  kindElement.CheckAttributes({"VariableRef"});
  kindElement.CheckChildren({"Point"});
  const Variable variable = ReadVariableRef(kindElement);
  std::vector<Point> points;
  for (const XmlElement& point : kindElement.Children("Point")) {
    point.CheckAttributes({"X", "Y"});
    points.push_back({point.Get<double>("X"), point.Get<double>("Y")});
    if (points.size() > 1 && !(points.back().x > points[points.size() - 2].x))
      throw Error("X must be greater than the previous point's X", point.Where("X"),
                  "list the points in strictly increasing X");
  }
  if (points.size() < 2)
    throw Error("a piecewise-linear function needs at least two <Point X=\"..\" Y=\"..\"/>",
                kindElement.Where());
  return std::make_unique<PiecewiseLinearFunction>(std::move(points), variable);
}

} // namespace Util
