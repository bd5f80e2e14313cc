// CvKalman: the constant-velocity filter, checked against matrices computed by hand (block
// formulas for F P F^T + Q, the Joseph form for the update) rather than the code's own loops.

#include "tracking/cv_kalman.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace intent::tracking {
namespace {

using Mat4 = std::array<double, 16>;

double at(const CvKalman& k, int r, int c) { return k.p[r * 4 + c]; }

Mat4 matmul(const Mat4& a, const Mat4& b) {
  Mat4 out{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) out[i * 4 + j] += a[i * 4 + k] * b[k * 4 + j];
  return out;
}

Mat4 transpose(const Mat4& a) {
  Mat4 out{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out[j * 4 + i] = a[i * 4 + j];
  return out;
}

// A symmetric positive definite covariance with every entry non-zero: A A^T for a fixed A.
CvKalman generalFilter() {
  const Mat4 a{1.0, 0.2, -0.3, 0.1, 0.4, 0.9, 0.2, -0.5, 0.3, -0.1, 1.2, 0.6, -0.2, 0.3, 0.1, 0.8};
  const Mat4 p = matmul(a, transpose(a));
  CvKalman k;
  k.x[0] = 1.0, k.x[1] = -2.0, k.x[2] = 0.7, k.x[3] = 0.3;
  std::copy(p.begin(), p.end(), k.p);
  return k;
}

void expectSymmetric(const CvKalman& k) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < i; ++j) EXPECT_NEAR(at(k, i, j), at(k, j, i), 1e-12) << i << "," << j;
}

TEST(CvKalman, StartPlacesStateAndCovarianceInTheirSlots) {
  const CvKalman k = CvKalman::start({3.0, 4.0}, {0.5, 0.1, 0.25}, {1.0, -2.0}, 1.5);
  EXPECT_EQ(k.position(), (Vec2{3.0, 4.0}));
  EXPECT_EQ(k.velocity(), (Vec2{1.0, -2.0}));
  const Covariance2 c = k.positionCovariance();
  EXPECT_EQ(c.xx, 0.5);
  EXPECT_EQ(c.xy, 0.1);
  EXPECT_EQ(c.yy, 0.25);
  EXPECT_EQ(at(k, 1, 0), 0.1);
  EXPECT_EQ(at(k, 2, 2), 2.25);
  EXPECT_EQ(at(k, 3, 3), 2.25);
  // Position and velocity start uncorrelated, and the two velocity axes too.
  for (int i = 0; i < 2; ++i)
    for (int j = 2; j < 4; ++j) {
      EXPECT_EQ(at(k, i, j), 0.0);
      EXPECT_EQ(at(k, j, i), 0.0);
    }
  EXPECT_EQ(at(k, 2, 3), 0.0);
}

TEST(CvKalman, PredictMatchesHandComputedNumbers) {
  // Per axis: var(p) = 1 (x), 0.5 (y); var(v) = 4; dt = 0.5 s; acceleration std 2 (q = 4).
  CvKalman k = CvKalman::start({3.0, 4.0}, {1.0, 0.0, 0.5}, {1.0, -2.0}, 2.0);
  k.predict(0.5, 2.0);
  EXPECT_DOUBLE_EQ(k.x[0], 3.5);
  EXPECT_DOUBLE_EQ(k.x[1], 3.0);
  EXPECT_DOUBLE_EQ(k.x[2], 1.0);
  EXPECT_DOUBLE_EQ(k.x[3], -2.0);
  // var(p) + dt^2 var(v) + q dt^4 / 4;  dt var(v) + q dt^3 / 2;  var(v) + q dt^2.
  EXPECT_DOUBLE_EQ(at(k, 0, 0), 1.0 + 1.0 + 0.0625);
  EXPECT_DOUBLE_EQ(at(k, 1, 1), 0.5 + 1.0 + 0.0625);
  EXPECT_DOUBLE_EQ(at(k, 0, 2), 2.0 + 0.25);
  EXPECT_DOUBLE_EQ(at(k, 2, 0), 2.25);
  EXPECT_DOUBLE_EQ(at(k, 1, 3), 2.25);
  EXPECT_DOUBLE_EQ(at(k, 3, 1), 2.25);
  EXPECT_DOUBLE_EQ(at(k, 2, 2), 5.0);
  EXPECT_DOUBLE_EQ(at(k, 3, 3), 5.0);
  // The axes stay independent: the noise couples each position only with its own velocity.
  EXPECT_EQ(at(k, 0, 1), 0.0);
  EXPECT_EQ(at(k, 0, 3), 0.0);
  EXPECT_EQ(at(k, 1, 2), 0.0);
  EXPECT_EQ(at(k, 2, 3), 0.0);
}

TEST(CvKalman, PredictOfAFullCovarianceIsFPFtPlusQ) {
  const CvKalman before = generalFilter();
  CvKalman k = before;
  const double dt = 0.2, sigma = 1.5, q = sigma * sigma;
  k.predict(dt, sigma);
  // Blocks (p = position, v = velocity, each 2x2): Ppp + dt (Ppv + Pvp) + dt^2 Pvv, Ppv + dt Pvv,
  // Pvv; plus Q = q [dt^4/4 I, dt^3/2 I; dt^3/2 I, dt^2 I].
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const double pp = at(before, i, j), pv = at(before, i, j + 2), vp = at(before, i + 2, j),
                   vv = at(before, i + 2, j + 2);
      const double diag = i == j ? 1.0 : 0.0;
      EXPECT_NEAR(at(k, i, j), pp + dt * (pv + vp) + dt * dt * vv + diag * q * std::pow(dt, 4) / 4, 1e-12);
      EXPECT_NEAR(at(k, i, j + 2), pv + dt * vv + diag * q * std::pow(dt, 3) / 2, 1e-12);
      EXPECT_NEAR(at(k, i + 2, j), vp + dt * vv + diag * q * std::pow(dt, 3) / 2, 1e-12);
      EXPECT_NEAR(at(k, i + 2, j + 2), vv + diag * q * dt * dt, 1e-12);
    }
  EXPECT_NEAR(k.x[0], 1.0 + dt * 0.7, 1e-15);
  EXPECT_NEAR(k.x[1], -2.0 + dt * 0.3, 1e-15);
  expectSymmetric(k);
}

TEST(CvKalman, PredictingNoTimeChangesNothing) {
  const CvKalman before = generalFilter();
  CvKalman k = before;
  k.predict(0.0, 3.0);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(k.x[i], before.x[i]);
  for (int i = 0; i < 16; ++i) EXPECT_DOUBLE_EQ(k.p[i], before.p[i]);
}

TEST(CvKalman, CorrectMatchesTheHandComputedGain) {
  // Each axis: var(p) = 2, cov(p, v) = 1, var(v) = 3, measured with variance 1: S = 3,
  // K = (2/3, 1/3).
  CvKalman k;
  k.p[0] = k.p[5] = 2.0;
  k.p[2] = k.p[8] = k.p[7] = k.p[13] = 1.0;
  k.p[10] = k.p[15] = 3.0;
  k.correct({3.0, -6.0}, {1.0, 0.0, 1.0});
  EXPECT_DOUBLE_EQ(k.x[0], 2.0);
  EXPECT_DOUBLE_EQ(k.x[2], 1.0);
  EXPECT_DOUBLE_EQ(k.x[1], -4.0);
  EXPECT_DOUBLE_EQ(k.x[3], -2.0);
  // P' = P - K H P: var(p) 2 - 4/3, cov 1 - 2/3, var(v) 3 - 1/3.
  EXPECT_DOUBLE_EQ(at(k, 0, 0), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(at(k, 0, 2), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(at(k, 2, 0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(at(k, 2, 2), 8.0 / 3.0);
  EXPECT_DOUBLE_EQ(at(k, 1, 1), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(at(k, 3, 3), 8.0 / 3.0);
  EXPECT_EQ(at(k, 0, 1), 0.0);
}

TEST(CvKalman, CorrectOfAFullCovarianceEqualsTheJosephForm) {
  CvKalman k = generalFilter();
  const Covariance2 r{0.3, -0.1, 0.5};
  const Vec2 z{1.4, -1.1};
  // S = H P H^T + R and its inverse, then K = P H^T S^-1, all by hand.
  const double s00 = k.p[0] + r.xx, s01 = k.p[1] + r.xy, s11 = k.p[5] + r.yy;
  const double det = s00 * s11 - s01 * s01;
  const double i00 = s11 / det, i01 = -s01 / det, i11 = s00 / det;
  double gain[4][2];
  for (int i = 0; i < 4; ++i) {
    gain[i][0] = k.p[i * 4 + 0] * i00 + k.p[i * 4 + 1] * i01;
    gain[i][1] = k.p[i * 4 + 0] * i01 + k.p[i * 4 + 1] * i11;
  }
  const double y0 = z.x - k.x[0], y1 = z.y - k.x[1];
  double expected_x[4];
  for (int i = 0; i < 4; ++i) expected_x[i] = k.x[i] + gain[i][0] * y0 + gain[i][1] * y1;
  // Joseph form: (I - K H) P (I - K H)^T + K R K^T, equal to P - K H P for the optimal gain.
  Mat4 ikh{}, p{}, krk{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      ikh[i * 4 + j] = (i == j ? 1.0 : 0.0) - (j == 0 ? gain[i][0] : j == 1 ? gain[i][1] : 0.0);
      p[i * 4 + j] = k.p[i * 4 + j];
      krk[i * 4 + j] =
          gain[i][0] * (r.xx * gain[j][0] + r.xy * gain[j][1]) + gain[i][1] * (r.xy * gain[j][0] + r.yy * gain[j][1]);
    }
  const Mat4 joseph = matmul(matmul(ikh, p), transpose(ikh));
  k.correct(z, r);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(k.x[i], expected_x[i], 1e-12) << i;
  for (int i = 0; i < 16; ++i) EXPECT_NEAR(k.p[i], joseph[i] + krk[i], 1e-12) << i;
  expectSymmetric(k);
}

TEST(CvKalman, ASharpMeasurementWinsAndAVagueOneBarelyMoves) {
  CvKalman sharp = CvKalman::start({0.0, 0.0}, {1.0, 0.0, 1.0}, {}, 1.0);
  CvKalman vague = sharp;
  sharp.correct({2.0, 1.0}, {1e-8, 0.0, 1e-8});
  vague.correct({2.0, 1.0}, {1e8, 0.0, 1e8});
  EXPECT_NEAR(sharp.position().x, 2.0, 1e-7);
  EXPECT_NEAR(sharp.position().y, 1.0, 1e-7);
  EXPECT_LT(sharp.positionCovariance().xx, 1e-7);
  EXPECT_NEAR(vague.position().x, 0.0, 1e-7);
  EXPECT_NEAR(vague.positionCovariance().xx, 1.0, 1e-7);
  // Equal confidence: halfway, with half the variance.
  CvKalman even = CvKalman::start({0.0, 0.0}, {1.0, 0.0, 1.0}, {}, 1.0);
  even.correct({2.0, 1.0}, {1.0, 0.0, 1.0});
  EXPECT_DOUBLE_EQ(even.position().x, 1.0);
  EXPECT_DOUBLE_EQ(even.position().y, 0.5);
  EXPECT_DOUBLE_EQ(even.positionCovariance().xx, 0.5);
}

TEST(CvKalman, MahalanobisUsesTheInnovationCovariance) {
  const CvKalman k = CvKalman::start({1.0, 1.0}, {1.0, 0.0, 4.0}, {}, 1.0);
  // S = diag(2, 4): (2^2)/2 + (4^2)/4.
  EXPECT_DOUBLE_EQ(k.mahalanobisSq({3.0, 5.0}, {1.0, 0.0, 0.0}), 6.0);
  EXPECT_EQ(k.mahalanobisSq({1.0, 1.0}, {1.0, 0.0, 0.0}), 0.0);
  // Correlated: S = [2 1; 1 2], d = (1, 1): d^T S^-1 d = 2/3; d = (1, -1) (across the
  // correlation): 2.
  const CvKalman c = CvKalman::start({0.0, 0.0}, {1.0, 0.5, 1.0}, {}, 1.0);
  EXPECT_NEAR(c.mahalanobisSq({1.0, 1.0}, {1.0, 0.5, 1.0}), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(c.mahalanobisSq({1.0, -1.0}, {1.0, 0.5, 1.0}), 2.0, 1e-15);
}

TEST(CvKalman, ADegenerateInnovationIsInfinitelyFarAndCarriesNoInformation) {
  const double inf = std::numeric_limits<double>::infinity();
  const CvKalman zero = CvKalman::start({0.0, 0.0}, {}, {1.0, 0.0}, 1.0);
  EXPECT_EQ(zero.mahalanobisSq({0.0, 0.0}, {}), inf);
  // Singular (perfectly correlated axes) and not positive definite.
  EXPECT_EQ(zero.mahalanobisSq({1.0, 0.0}, {1.0, 1.0, 1.0}), inf);
  EXPECT_EQ(zero.mahalanobisSq({1.0, 0.0}, {-1.0, 0.0, -1.0}), inf);
  EXPECT_EQ(zero.mahalanobisSq({1.0, 0.0}, {std::nan(""), 0.0, 1.0}), inf);
  CvKalman k = generalFilter();
  const CvKalman before = k;
  // R cancelling P's position block exactly: S = 0.
  k.correct({5.0, 5.0}, {-k.p[0], -k.p[1], -k.p[5]});
  for (int i = 0; i < 4; ++i) EXPECT_EQ(k.x[i], before.x[i]);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(k.p[i], before.p[i]);
}

TEST(CvKalman, TracksAConstantVelocityTargetFromRest) {
  CvKalman k = CvKalman::start({0.0, 0.0}, {0.01, 0.0, 0.01}, {}, 1.5);
  const Vec2 velocity{1.2, -0.4};
  const double dt = 0.1;
  for (int step = 1; step <= 100; ++step) {
    k.predict(dt, 0.2);
    const Vec2 truth = velocity * (dt * step);
    k.correct(truth, {0.01, 0.0, 0.01});
  }
  EXPECT_NEAR(k.velocity().x, 1.2, 0.01);
  EXPECT_NEAR(k.velocity().y, -0.4, 0.01);
  EXPECT_NEAR(k.position().x, 12.0, 0.01);
  expectSymmetric(k);
  // Settled: the position variance is below the measurement's.
  EXPECT_LT(k.positionCovariance().xx, 0.01);
  EXPECT_GT(k.positionCovariance().xx, 0.0);
}

}  // namespace
}  // namespace intent::tracking
