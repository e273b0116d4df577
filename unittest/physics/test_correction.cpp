#include "particles.h"
#include "physics/correction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <Eigen/Geometry>

using ssph_test::gradient_sums;
using ssph_test::lattice_ball;

namespace {

Eigen::Matrix3d arbitrary_gradient(int dim)
{
  Eigen::Matrix3d A;
  A << 0.3, -1.2, 0.7, 0.5, 0.9, -0.4, -0.8, 0.2, 1.1;
  if (dim == 2) {
    A.row(2).setZero();
    A.col(2).setZero();
  }
  return A;
}

struct GradientErrors {
  double corrected_max = 0.0;     // max |L - A| / |A| where the correction applied
  double uncorrected_surface = 0.0;    // max error of the plain SPH gradient at the surface
  double uncorrected_interior = 0.0;
  int n_fallback = 0, n_surface = 0, n_interior = 0;
};

GradientErrors measure(int dim, unsigned seed)
{
  const double dx = 0.1, R = 0.55, h = 1.3 * dx;
  auto p = lattice_ball(dim, dx, R, 0.15, seed);
  const Eigen::Matrix3d A = arbitrary_gradient(dim);
  const Eigen::Vector3d v0(0.2, -0.1, dim == 3 ? 0.05 : 0.0);
  std::vector<Eigen::Vector3d> v;
  for (auto &x : p.x) v.push_back(v0 + A * x);
  ssph::CubicSpline W(dim, h);

  GradientErrors e;
  for (std::size_t i = 0; i < p.x.size(); i++) {
    Eigen::Matrix3d G, B;
    gradient_sums(p, v, W, i, G, B);
    const bool surface = p.x[i].norm() > R - 2.0 * h;
    const auto c = ssph::correction_tensor(B, dim, 5.0);
    const double err_plain = (G - A).norm() / A.norm();
    if (surface) {
      e.n_surface++;
      e.uncorrected_surface = std::max(e.uncorrected_surface, err_plain);
    } else {
      e.n_interior++;
      e.uncorrected_interior = std::max(e.uncorrected_interior, err_plain);
    }
    if (!c.corrected) {
      e.n_fallback++;
      continue;
    }
    e.corrected_max = std::max(e.corrected_max, (G * c.C - A).norm() / A.norm());
  }
  return e;
}

}    // namespace

// First-order consistency: the corrected gradient of a linear field is exact
// to round-off (relative 1e-12 allows ~1e4 ulp from the sums and the
// eigen-decomposition) at interior and surface particles of a perturbed ball;
// the plain SPH gradient is wrong by tens of per cent at the surface, where
// half the kernel support is empty.
TEST(Correction, LinearFieldExact3D)
{
  const auto e = measure(3, 7);
  std::printf("3D: corrected max rel. error %.3g, plain surface %.3g, plain interior %.3g, "
              "fallback %d of %d surface particles\n",
              e.corrected_max, e.uncorrected_surface, e.uncorrected_interior, e.n_fallback, e.n_surface);
  ASSERT_GT(e.n_surface, 100);
  ASSERT_GT(e.n_interior, 20);
  EXPECT_LT(e.corrected_max, 1e-12);
  EXPECT_GT(e.uncorrected_surface, 0.3);
  EXPECT_GT(e.uncorrected_interior, 1e-3);    // jitter alone spoils the plain gradient
  // with limit 5 almost every particle of the ball is corrected
  EXPECT_LT(e.n_fallback, e.n_surface / 10);
}

TEST(Correction, LinearFieldExact2D)
{
  const auto e = measure(2, 11);
  std::printf("2D: corrected max rel. error %.3g, plain surface %.3g, fallback %d of %d surface\n",
              e.corrected_max, e.uncorrected_surface, e.n_fallback, e.n_surface);
  ASSERT_GT(e.n_surface, 20);
  EXPECT_LT(e.corrected_max, 1e-12);
  EXPECT_GT(e.uncorrected_surface, 0.3);
  EXPECT_LT(e.n_fallback, e.n_surface / 10);
}

// Fallback: no neighbours (B = 0) and a single pair (B of rank 1) give the
// identity, never NaN or Inf.
TEST(Correction, FallbackIsolatedAndPair)
{
  for (int dim : {2, 3}) {
    const auto iso = ssph::correction_tensor(Eigen::Matrix3d::Zero(), dim, 5.0);
    EXPECT_FALSE(iso.corrected);
    EXPECT_TRUE(iso.C.isIdentity(0.0));

    ssph_test::Particles p;
    p.x = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0.02, 0.0)};
    p.volume = 1e-3;
    std::vector<Eigen::Vector3d> v = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)};
    ssph::CubicSpline W(dim, 0.13);
    Eigen::Matrix3d G, B;
    ssph_test::gradient_sums(p, v, W, 0, G, B);
    const auto pair = ssph::correction_tensor(B, dim, 5.0);
    EXPECT_FALSE(pair.corrected);
    EXPECT_TRUE(pair.C.allFinite());
    EXPECT_TRUE((G * pair.C).allFinite());
    EXPECT_TRUE(pair.C.isIdentity(0.0));
  }
}

// The thresholds: eigenvalues of B inside [1/limit, limit] are accepted.
TEST(Correction, Thresholds)
{
  Eigen::Matrix3d B = Eigen::Matrix3d::Identity();
  B(2, 2) = 0.21;
  EXPECT_TRUE(ssph::correction_tensor(B, 3, 5.0).corrected);
  B(2, 2) = 0.19;
  EXPECT_FALSE(ssph::correction_tensor(B, 3, 5.0).corrected);
  EXPECT_TRUE(ssph::correction_tensor(B, 2, 5.0).corrected);    // 2D ignores zz
  B(2, 2) = 1.0;
  B(0, 0) = 5.5;
  EXPECT_FALSE(ssph::correction_tensor(B, 3, 5.0).corrected);
  const auto c = ssph::correction_tensor(Eigen::Matrix3d::Identity() * 2.0, 3, 5.0);
  EXPECT_TRUE(c.corrected);
  EXPECT_NEAR((c.C - 0.5 * Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
}

// The bounds test without eigenvalues (Sylvester's criterion) decides as the
// eigenvalues do, for random symmetric matrices with eigenvalues spread over
// and beyond [1/5, 5] (rotated diagonals), in 3D and in the 2x2 block of 2D;
// only matrices with an eigenvalue within 1e-9 of a bound are left out (there
// round-off may decide either way).
TEST(Correction, BoundsByMinorsAgreeWithTheEigenvalues)
{
  std::srand(7);
  auto uniform = [] { return std::rand() / (double) RAND_MAX; };
  int tested = 0, inside = 0;
  for (int n = 0; n < 20000; n++) {
    const int dim = n % 2 ? 3 : 2;
    Eigen::Vector3d lam(std::exp(uniform() * 4.0 - 2.5), std::exp(uniform() * 4.0 - 2.0), std::exp(uniform() * 4.0 - 1.5));
    if (dim == 2) lam(2) = 0.0;
    Eigen::Matrix3d Q = Eigen::Quaterniond(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5, uniform() - 0.5)
                            .normalized()
                            .toRotationMatrix();
    if (dim == 2) {
      const double t = uniform() * 6.283185307179586;
      Q << std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t), 0, 0, 0, 1;
    }
    const Eigen::Matrix3d B = Q * lam.asDiagonal() * Q.transpose();
    const double lo = 0.2, hi = 5.0;
    double lmin = lam.head(dim).minCoeff(), lmax = lam.head(dim).maxCoeff();
    if (std::fabs(lmin - lo) < 1e-9 || std::fabs(lmax - hi) < 1e-9) continue;
    tested++;
    EXPECT_EQ(ssph::eigenvalues_above(B, lo, dim), lmin > lo) << B;
    EXPECT_EQ(ssph::eigenvalues_below(B, hi, dim), lmax < hi) << B;
    if (lmin > lo && lmax < hi) inside++;
  }
  EXPECT_GT(tested, 19000);
  EXPECT_GT(inside, 2000);    // both outcomes occur often
  EXPECT_LT(inside, 18000);
}
