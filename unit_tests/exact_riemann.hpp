// Exact solution of the 1D Riemann problem for a stiffened gas (the ideal gas is p_inf = 0),
// written for the tests and independent of the code under test. Method: Toro, "Riemann
// Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., ch. 4 (Newton iteration on the
// star pressure, then sampling). A stiffened gas is an ideal gas in pbar = p + p_inf for these
// wave curves (Ivings, Causon & Toro, Int. J. Numer. Meth. Fluids 28 (1998)), so Toro's
// formulas are used in pbar.
#pragma once
#include <cmath>
#include <stdexcept>

namespace exact {

struct State {
  double rho, u, p;
};

class RiemannSolution {
 public:
  RiemannSolution(State left, State right, double gamma, double p_inf) : L_(left), R_(right), g_(gamma), pinf_(p_inf) {
    cL_ = std::sqrt(g_ * (L_.p + pinf_) / L_.rho);
    cR_ = std::sqrt(g_ * (R_.p + pinf_) / R_.rho);
    solve_star();
  }
  double star_pressure() const { return pstar_ - pinf_; }
  double star_velocity() const { return ustar_; }

  // State at similarity coordinate xi = (x - x0) / t.
  State sample(double xi) const {
    const double g = g_;
    if (xi <= ustar_) {  // left of the contact
      const double pbar = L_.p + pinf_;
      if (pstar_ > pbar) {  // left shock
        const double ratio = pstar_ / pbar, gr = (g - 1) / (g + 1);
        const double speed = L_.u - cL_ * std::sqrt((g + 1) / (2 * g) * ratio + (g - 1) / (2 * g));
        if (xi < speed) return L_;
        return State{L_.rho * (ratio + gr) / (gr * ratio + 1), ustar_, star_pressure()};
      }
      const double head = L_.u - cL_, cstar = cL_ * std::pow(pstar_ / pbar, (g - 1) / (2 * g)), tail = ustar_ - cstar;
      if (xi < head) return L_;
      if (xi > tail) return State{L_.rho * std::pow(pstar_ / pbar, 1 / g), ustar_, star_pressure()};
      const double c = 2 / (g + 1) * (cL_ + (g - 1) / 2 * (L_.u - xi));
      const double rho = L_.rho * std::pow(c / cL_, 2 / (g - 1));
      return State{rho, 2 / (g + 1) * (cL_ + (g - 1) / 2 * L_.u + xi), pbar * std::pow(c / cL_, 2 * g / (g - 1)) - pinf_};
    }
    const double pbar = R_.p + pinf_;
    if (pstar_ > pbar) {  // right shock
      const double ratio = pstar_ / pbar, gr = (g - 1) / (g + 1);
      const double speed = R_.u + cR_ * std::sqrt((g + 1) / (2 * g) * ratio + (g - 1) / (2 * g));
      if (xi > speed) return R_;
      return State{R_.rho * (ratio + gr) / (gr * ratio + 1), ustar_, star_pressure()};
    }
    const double head = R_.u + cR_, cstar = cR_ * std::pow(pstar_ / pbar, (g - 1) / (2 * g)), tail = ustar_ + cstar;
    if (xi > head) return R_;
    if (xi < tail) return State{R_.rho * std::pow(pstar_ / pbar, 1 / g), ustar_, star_pressure()};
    const double c = 2 / (g + 1) * (cR_ - (g - 1) / 2 * (R_.u - xi));
    const double rho = R_.rho * std::pow(c / cR_, 2 / (g - 1));
    return State{rho, 2 / (g + 1) * (-cR_ + (g - 1) / 2 * R_.u + xi), pbar * std::pow(c / cR_, 2 * g / (g - 1)) - pinf_};
  }

 private:
  // Toro eq. 4.6-4.7 in pbar, and its derivative.
  void f_side(const State& s, double c, double p, double& f, double& df) const {
    const double g = g_, pbar = s.p + pinf_;
    if (p > pbar) {
      const double A = 2 / ((g + 1) * s.rho), B = (g - 1) / (g + 1) * pbar, q = std::sqrt(A / (p + B));
      f = (p - pbar) * q;
      df = q * (1 - (p - pbar) / (2 * (B + p)));
    } else {
      f = 2 * c / (g - 1) * (std::pow(p / pbar, (g - 1) / (2 * g)) - 1);
      df = 1 / (s.rho * c) * std::pow(p / pbar, -(g + 1) / (2 * g));
    }
  }
  void solve_star() {
    double p = 0.5 * (L_.p + R_.p) + pinf_;
    for (int it = 0; it < 100; ++it) {
      double fL, dL, fR, dR;
      f_side(L_, cL_, p, fL, dL);
      f_side(R_, cR_, p, fR, dR);
      const double next = std::fmax(p - (fL + fR + R_.u - L_.u) / (dL + dR), 1e-12 * p);
      if (std::fabs(next - p) < 1e-15 * p) { p = next; break; }
      p = next;
    }
    double fL, dL, fR, dR;
    f_side(L_, cL_, p, fL, dL);
    f_side(R_, cR_, p, fR, dR);
    pstar_ = p;
    ustar_ = 0.5 * (L_.u + R_.u) + 0.5 * (fR - fL);
  }
  State L_, R_;
  double g_, pinf_, cL_, cR_, pstar_ = 0, ustar_ = 0;
};

}  // namespace exact
