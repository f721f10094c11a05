#include <Eigen/Geometry>
#include <cmath>

#include "algorithms/estimation/so3.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(So3){};

TEST(So3, ExpOfZeroIsExactlyIdentity) {
  const Eigen::Matrix3d R = estimation::so3_exp(Eigen::Vector3d::Zero());
  CHECK(R == Eigen::Matrix3d::Identity());
  CHECK(estimation::so3_log(Eigen::Matrix3d::Identity()).isZero(0.0));
}

TEST(So3, ExpMatchesAngleAxisAtSmallAndLargeAngles) {
  const double angles[] = {1e-12, 1e-8, 9.9e-5, 1.01e-4, 1e-3, 0.1, 1.0, 3.0};
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (double a : angles) {
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(a, axis).toRotationMatrix();
    const Eigen::Matrix3d R = estimation::so3_exp(a * axis);
    CHECK((R - expected).cwiseAbs().maxCoeff() < 1e-15 + 1e-15 * a);
    CHECK((estimation::so3_log(R) - a * axis).norm() < 1e-12 * (1.0 + a));
  }
}

TEST(So3, SkewIsTheCrossProduct) {
  const Eigen::Vector3d a(1.0, -2.0, 0.5), b(-0.3, 0.7, 2.0);
  CHECK((estimation::skew(a) * b - a.cross(b)).norm() < 1e-15);
}

TEST(So3, OrthonormalizeRepairsRounding) {
  Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix();
  R(0, 1) += 1e-6;
  const Eigen::Matrix3d Q = estimation::orthonormalize(R);
  CHECK((Q.transpose() * Q - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-15);
  DOUBLES_EQUAL(1.0, Q.determinant(), 1e-15);
}
