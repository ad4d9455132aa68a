#include "GranOO/Geometrical/Matrix.hpp"

#include <ostream>

namespace Geom {

namespace {

// Matrix whose columns are the axes of `frame` expressed in the global frame.
Eigen::Matrix3d AxesInGlobal(const Frame& frame) {
  return frame.GetOrientationEigen().toRotationMatrix();
}

} // namespace

Matrix::Matrix(const Matrix& m, const Frame& target) : m_(m.m_), frame_(&target) {
  const Frame& source = *m.frame_;
  if (&source == &target) return;
  // P maps components in the source frame to components in the target frame.
  Eigen::Matrix3d p = Eigen::Matrix3d::Identity();
  if (!source.IsGlobal()) p = AxesInGlobal(source);
  if (!target.IsGlobal()) p = AxesInGlobal(target).transpose() * p;
  m_ = p * m.m_ * p.transpose();
}

Matrix Matrix::Inverse() const {
  GRANOO_REQUIRE(m_.determinant() != 0., "cannot invert a singular matrix");
  return Matrix(m_.inverse(), *frame_);
}

std::ostream& operator<<(std::ostream& out, const Matrix& m) {
  const Eigen::Matrix3d& e = m.GetEigen();
  for (int i = 0; i < 3; ++i) {
    out << (i == 0 ? "[" : " ") << e(i, 0) << ", " << e(i, 1) << ", " << e(i, 2)
        << (i == 2 ? "]" : ";\n");
  }
  return out;
}

} // namespace Geom
