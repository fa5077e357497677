// Restriction and prolongation between a coarse cell and its children
// (kernels/amr/coarse_fine_ops.hpp): restriction of prolongation is the identity, central
// prolongation reproduces a linear field exactly and, with its cross terms, the cell averages
// of a quadratic one; limited prolongation creates no new extrema and equals central where
// the field is monotone; a state's density and partial densities, prolonged with one limiter
// factor, keep every child's mass fractions summing to 1; with a smooth range, stencils that
// vary by less than it keep their central children and the others stay bounded. References are exact: the cell average of a linear field is its
// value at the cell centre, and that of a quadratic adds (c_xx + c_yy + c_zz) h^2 / 12 for a
// cube of side h (the mean of (x - x_c)^2 over the cell; the mixed terms average to zero).
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "amr/coarse_fine_ops.hpp"

using namespace pbxshock;

namespace {

// A periodic coarse grid of n^dim cells on the host.
struct Grid {
  int dim, n;
  std::vector<double> v;
  Grid(int dim_, int n_) : dim(dim_), n(n_), v(std::size_t(std::pow(n_, dim_)), 0.0) {}
  double& operator()(int i, int j, int k) {
    auto w = [this](int c) { return ((c % n) + n) % n; };
    return v[(std::size_t(dim >= 3 ? w(k) : 0) * (dim >= 2 ? n : 1) + (dim >= 2 ? w(j) : 0)) * n + w(i)];
  }
};

// The children of coarse cell (i, j, k), in child-bit order (x lowest).
// smooth_range: as the ghost cells' (0: the strict bound).
std::vector<double> children(Grid& g, int i, int j, int k, ProlongationSlope slope, double smooth_range = 0) {
  auto at = [&](int ox, int oy, int oz) { return g(i + ox, j + oy, k + oz); };
  std::vector<double> out;
  for (int c = 0; c < (1 << g.dim); ++c)
    out.push_back(prolonged_value(at, g.dim, c & 1, (c >> 1) & 1, (c >> 2) & 1, slope, smooth_range));
  return out;
}

double restrict_children(const std::vector<double>& kids, int dim) {
  auto at = [&](int i, int j, int k) { return kids[std::size_t(i + 2 * j + 4 * k)]; };
  return restricted_value(at, dim);
}

}  // namespace

TEST(CoarseFineOps, RestrictionOfProlongationIsTheIdentity) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> value(-3.0, 7.0);
  for (int dim : {1, 2, 3}) {
    Grid g(dim, 6);
    for (double& x : g.v) x = value(rng);
    for (auto slope : {ProlongationSlope::limited, ProlongationSlope::central}) {
      double worst = 0;
      for (int k = 0; k < (dim >= 3 ? g.n : 1); ++k)
        for (int j = 0; j < (dim >= 2 ? g.n : 1); ++j)
          for (int i = 0; i < g.n; ++i)
            worst = std::max(worst, std::abs(restrict_children(children(g, i, j, k, slope), dim) - g(i, j, k)));
      // Round-off of 2^dim additions of values of order 10 (an ulp of 10 is 1.8e-15).
      EXPECT_LT(worst, 2e-14) << "dim " << dim;
    }
  }
}

TEST(CoarseFineOps, CentralProlongationIsExactForLinearFields) {
  for (int dim : {1, 2, 3}) {
    const int n = 8;
    const double h = 0.125, a = 1.5, b[3] = {2.0, -0.75, 0.3};
    auto f = [&](double x, double y, double z) { return a + b[0] * x + b[1] * y + (dim >= 3 ? b[2] * z : 0) * 1; };
    // No wrap: interior coarse cells only, so the field is linear on every stencil.
    auto coarse_at = [&](int i, int j, int k) {
      return f((i + 0.5) * h, dim >= 2 ? (j + 0.5) * h : 0, dim >= 3 ? (k + 0.5) * h : 0);
    };
    double worst[2] = {0, 0};
    for (int k = 1; k < (dim >= 3 ? n - 1 : 2); ++k)
      for (int j = 1; j < (dim >= 2 ? n - 1 : 2); ++j)
        for (int i = 1; i < n - 1; ++i) {
          const int kk = dim >= 3 ? k : 0, jj = dim >= 2 ? j : 0;
          auto at = [&](int ox, int oy, int oz) { return coarse_at(i + ox, jj + oy, kk + oz); };
          for (int c = 0; c < (1 << dim); ++c) {
            const int cb[3] = {c & 1, (c >> 1) & 1, (c >> 2) & 1};
            const double exact = f((i + 0.25 + 0.5 * cb[0]) * h, dim >= 2 ? (jj + 0.25 + 0.5 * cb[1]) * h : 0,
                                   dim >= 3 ? (kk + 0.25 + 0.5 * cb[2]) * h : 0);
            int s = 0;
            for (auto slope : {ProlongationSlope::central, ProlongationSlope::limited}) {
              const double got = prolonged_value(at, dim, cb[0], cb[1], cb[2], slope);
              worst[s] = std::max(worst[s], std::abs(got - exact));
              ++s;
            }
          }
        }
    // Central: exact to round-off. Limited also, since the field is monotone on every stencil
    // linear field (b has no zero component, so no slope is clipped).
    EXPECT_LT(worst[0], 1e-14) << "dim " << dim;
    EXPECT_LT(worst[1], 1e-14) << "dim " << dim;
  }
}

TEST(CoarseFineOps, CentralProlongationIsExactForQuadraticFields) {
  // f = 1 + 2x - 0.75y + 2.5z + 0.9xy - 0.4xz + 0.6yz + 1.1x^2 + 0.5y^2 - 0.2z^2 on coarse
  // cells of side h = 1/8: the children's exact averages against central prolongation, and
  // limited prolongation where the field is monotone over the stencil (x, y, z in [0.44, 1.56],
  // where every first derivative keeps its sign: df/dx = 2 + 2.2x + 0.9y - 0.4z >= 1.8,
  // df/dy = -0.75 + 0.9x + y + 0.6z >= 0.34, df/dz = 2.5 - 0.4x + 0.6y - 0.4z >= 1.5).
  const double h = 0.125;
  for (int dim : {2, 3}) {
    auto f = [&](double x, double y, double z) {
      if (dim < 3) z = 0;
      return 1 + 2 * x - 0.75 * y + 2.5 * z + 0.9 * x * y - 0.4 * x * z + 0.6 * y * z + 1.1 * x * x + 0.5 * y * y - 0.2 * z * z;
    };
    const double curvature = 1.1 + 0.5 - (dim >= 3 ? 0.2 : 0.0);  // c_xx + c_yy + c_zz
    auto average = [&](double x, double y, double z, double side) { return f(x, y, z) + curvature * side * side / 12; };
    double worst[2] = {0, 0};
    for (int k = 4; k < (dim >= 3 ? 12 : 5); ++k)
      for (int j = 4; j < 12; ++j)
        for (int i = 4; i < 12; ++i) {
          auto at = [&](int ox, int oy, int oz) {
            return average((i + ox + 0.5) * h, (j + oy + 0.5) * h, dim >= 3 ? (k + oz + 0.5) * h : 0, h);
          };
          for (int c = 0; c < (1 << dim); ++c) {
            const int cb[3] = {c & 1, (c >> 1) & 1, (c >> 2) & 1};
            const double exact = average((i + 0.25 + 0.5 * cb[0]) * h, (j + 0.25 + 0.5 * cb[1]) * h,
                                         dim >= 3 ? (k + 0.25 + 0.5 * cb[2]) * h : 0, h / 2);
            worst[0] = std::max(worst[0], std::abs(prolonged_value(at, dim, cb[0], cb[1], cb[2], ProlongationSlope::central) - exact));
            worst[1] = std::max(worst[1], std::abs(prolonged_value(at, dim, cb[0], cb[1], cb[2], ProlongationSlope::limited) - exact));
          }
        }
    // Round-off on values of order 5.
    EXPECT_LT(worst[0], 1e-13) << "dim " << dim;
    EXPECT_LT(worst[1], 1e-13) << "dim " << dim;
  }
}

TEST(CoarseFineOps, LimitedProlongationCreatesNoNewExtrema) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> value(0.0, 1.0);
  for (int dim : {1, 2, 3}) {
    Grid g(dim, 7);
    for (double& x : g.v) x = value(rng);
    long clipped = 0;
    for (int k = 0; k < (dim >= 3 ? g.n : 1); ++k)
      for (int j = 0; j < (dim >= 2 ? g.n : 1); ++j)
        for (int i = 0; i < g.n; ++i) {
          // The stencil the prolongation reads: the cell and its face neighbours.
          double lo = g(i, j, k), hi = lo;
          for (int d = 0; d < dim; ++d)
            for (int s : {-1, 1}) {
              const double v = g(i + s * (d == 0), j + s * (d == 1), k + s * (d == 2));
              lo = std::min(lo, v), hi = std::max(hi, v);
            }
          for (double kid : children(g, i, j, k, ProlongationSlope::limited)) {
            EXPECT_GE(kid, lo - 1e-15);
            EXPECT_LE(kid, hi + 1e-15);
          }
          for (double kid : children(g, i, j, k, ProlongationSlope::central)) clipped += kid < lo - 1e-15 || kid > hi + 1e-15;
        }
    // The same random field does give new extrema with the central slope: the bound is the
    // limiter's doing.
    EXPECT_GT(clipped, 0) << "dim " << dim;
  }
  // At a local maximum the limited children are all the coarse value (its central children
  // rise above it, so the limiter's factor is 0).
  Grid g(2, 3);
  g(1, 1, 0) = 2.0;
  g(0, 1, 0) = 1.0, g(2, 1, 0) = 1.5, g(1, 0, 0) = 0.5, g(1, 2, 0) = 1.9;
  for (double kid : children(g, 1, 1, 0, ProlongationSlope::limited)) EXPECT_EQ(kid, 2.0);
}

TEST(CoarseFineOps, SmoothRangeKeepsCentralChildrenOnlyWhereTheStencilVariesLittle) {
  // The ghost cells' smooth range (coarse_fine_ops.hpp): a stencil spanning at most
  // smooth_range of its largest magnitude keeps its central children, any other is limited.
  const double range = 0.05;
  // A smooth maximum: 1 + 0.01 (1 - r^2/4) sampled off-centre, spanning 1 % of its value. The
  // strict bound flattens its children (all 1.0099); the smooth range gives the central ones,
  // which rise above the stencil (the shape of the peak, not an oscillation).
  Grid peak(2, 3);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const double x = i - 1 + 0.3, y = j - 1 - 0.2;
      peak(i, j, 0) = 1.0 + 0.01 * (1.0 - (x * x + y * y) / 4.0);
    }
  const std::vector<double> central = children(peak, 1, 1, 0, ProlongationSlope::central);
  const std::vector<double> smooth = children(peak, 1, 1, 0, ProlongationSlope::limited, range);
  const std::vector<double> strict = children(peak, 1, 1, 0, ProlongationSlope::limited, 0.0);
  double top = 0;
  for (double v : peak.v) top = std::max(top, v);
  bool rises = false;
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(smooth[c], central[c]);
    EXPECT_LE(strict[c], top);
    rises = rises || central[c] > top;
  }
  EXPECT_TRUE(rises) << "the central children of an off-centre peak rise above its cells";
  // A 10 % jump beside the cell is limited with the smooth range as without it: every child
  // within its face neighbours' range.
  Grid jump(2, 3);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) jump(i, j, 0) = (i == 2 ? 1.1 : 1.0) + 0.001 * j;
  const std::vector<double> limited = children(jump, 1, 1, 0, ProlongationSlope::limited, range);
  const std::vector<double> bounded = children(jump, 1, 1, 0, ProlongationSlope::limited, 0.0);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(limited[c], bounded[c]);
  // Random stencils of positive values spanning at most the range: in 2D the children stay
  // within 9/32 of the stencil's span W of it (W/8 per slope, W/32 for the cross term; a
  // stencil with the centre, its upper face neighbours and the like diagonals at the top and
  // the rest at the bottom reaches it), in 3D 15/32 W, so they stay positive.
  std::mt19937 rng(3);
  for (int dim : {2, 3}) {
    std::uniform_real_distribution<double> value(1.0, 1.0 + range);
    Grid g(dim, 5);
    for (double& v : g.v) v = value(rng);
    const double bound = (dim == 2 ? 9.0 : 15.0) / 32 + 1e-12;
    double worst = 0;
    for (int k = 0; k < (dim >= 3 ? g.n : 1); ++k)
      for (int j = 0; j < g.n; ++j)
        for (int i = 0; i < g.n; ++i) {
          double lo = 1e300, hi = -1e300;
          for (int oz = (dim >= 3 ? -1 : 0); oz <= (dim >= 3 ? 1 : 0); ++oz)
            for (int oy = -1; oy <= 1; ++oy)
              for (int ox = -1; ox <= 1; ++ox) lo = std::min(lo, g(i + ox, j + oy, k + oz)), hi = std::max(hi, g(i + ox, j + oy, k + oz));
          for (double kid : children(g, i, j, k, ProlongationSlope::limited, range))
            worst = std::max(worst, std::max(lo - kid, kid - hi) / (hi - lo));
        }
    EXPECT_LE(worst, bound) << "dim " << dim;
    EXPECT_GT(worst, 0.0) << "dim " << dim << ": the random stencils should overshoot somewhere";
  }
}

TEST(CoarseFineOps, TiedSpeciesKeepEveryChildsMassFractionsSummingToOne) {
  // A state of 5 hydro variables and 4 partial densities rho Y_i on a random coarse grid:
  // rho in [1, 3], Y_i random, scaled to sum to 1 in every coarse cell. prolong_state ties
  // rho and the rho Y_i to one limiter factor, so every child's rho Y_i sum to its rho, to
  // round-off (bound 1e-14 relative: a few operations on values of order 1). Without the tie
  // (each variable limited alone, as before) the same field breaks the sum by far more, and
  // every variable stays within its own stencil's range with the tie too, and the tied
  // children still average back to their parent.
  const int nv = 9, species0 = 5;
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> density(1.0, 3.0), fraction(0.0, 1.0), other(-2.0, 2.0);
  for (int dim : {1, 2, 3}) {
    std::vector<Grid> var(nv, Grid(dim, 5));
    for (std::size_t c = 0; c < var[0].v.size(); ++c) {
      const double rho = density(rng);
      double y[4], sum = 0;
      for (double& f : y) sum += f = fraction(rng) * fraction(rng);  // products: many near 0
      var[0].v[c] = rho;
      for (int v = 1; v < species0; ++v) var[v].v[c] = other(rng);
      for (int s = 0; s < 4; ++s) var[species0 + s].v[c] = rho * y[s] / sum;
    }
    double tied_worst = 0, untied_worst = 0;
    for (int k = 0; k < (dim >= 3 ? 5 : 1); ++k)
      for (int j = 0; j < (dim >= 2 ? 5 : 1); ++j)
        for (int i = 0; i < 5; ++i) {
          auto at = [&](int v, int ox, int oy, int oz) { return var[v](i + ox, j + oy, k + oz); };
          std::vector<double> family[nv];  // the tied children, in child-bit order
          for (auto& f : family) f.assign(std::size_t(1) << dim, 0.0);
          for (int c = 0; c < (1 << dim); ++c) {
            for (int tie : {-1, species0}) {  // the tied children last: family keeps them
              double kid[nv];
              prolong_state(at, dim, nv, tie, c & 1, (c >> 1) & 1, (c >> 2) & 1, ProlongationSlope::limited,
                            [&](int v, double value) { kid[v] = value; });
              double sum = 0;
              for (int s = 0; s < 4; ++s) sum += kid[species0 + s];
              double& worst = tie < 0 ? untied_worst : tied_worst;
              worst = std::max(worst, std::abs(sum / kid[0] - 1.0));
              for (int v = 0; v < nv; ++v) family[v][c] = kid[v];
              for (int v = 0; v < nv; ++v) {
                double lo = var[v](i, j, k), hi = lo;
                for (int d = 0; d < dim; ++d)
                  for (int sgn : {-1, 1}) {
                    const double x = var[v](i + sgn * (d == 0), j + sgn * (d == 1), k + sgn * (d == 2));
                    lo = std::min(lo, x), hi = std::max(hi, x);
                  }
                EXPECT_GE(kid[v], lo - 1e-15) << "dim " << dim << " var " << v;
                EXPECT_LE(kid[v], hi + 1e-15) << "dim " << dim << " var " << v;
              }
            }
          }
          // The tied children still average back to their parent (values of order 1 to 3: a few
          // ulps).
          for (int v = 0; v < nv; ++v)
            EXPECT_NEAR(restrict_children(family[v], dim), var[v](i, j, k), 1e-14) << "dim " << dim << " var " << v;
        }
    EXPECT_LT(tied_worst, 1e-14) << "dim " << dim;
    EXPECT_GT(untied_worst, 1e-3) << "dim " << dim;
  }
}

TEST(CoarseFineOps, RunInsideAKernel) {
  // The operators in a Kokkos kernel of the default execution space: prolong a coarse
  // periodic 2D field onto its fine grid, restrict it back, and reduce the largest change.
  const int n = 16;
  Kokkos::View<double**> coarse("coarse", n, n), fine("fine", 2 * n, 2 * n);
  auto coarse_host = Kokkos::create_mirror_view(coarse);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) coarse_host(j, i) = std::sin(0.7 * i) + 0.3 * std::cos(1.3 * j) + 0.01 * i * j;
  Kokkos::deep_copy(coarse, coarse_host);
  Kokkos::parallel_for("prolong", Kokkos::MDRangePolicy<Kokkos::Rank<2>>({0, 0}, {2 * n, 2 * n}),
                       KOKKOS_LAMBDA(int jf, int if_) {
                         const int i = if_ / 2, j = jf / 2;
                         auto at = [&](int ox, int oy, int) { return coarse((j + oy + n) % n, (i + ox + n) % n); };
                         fine(jf, if_) = prolonged_value(at, 2, if_ % 2, jf % 2, 0, ProlongationSlope::limited);
                       });
  double worst = 0;
  Kokkos::parallel_reduce(
      "restrict", Kokkos::MDRangePolicy<Kokkos::Rank<2>>({0, 0}, {n, n}),
      KOKKOS_LAMBDA(int j, int i, double& w) {
        auto at = [&](int a, int b, int) { return fine(2 * j + b, 2 * i + a); };
        const double change = math::fabs(restricted_value(at, 2) - coarse(j, i));
        if (change > w) w = change;
      },
      Kokkos::Max<double>(worst));
  EXPECT_LT(worst, 1e-15);
}
