// Fatigue over the fretting cycle, closed form (fretting/fatigue.hpp, fretting/cycle_contact.hpp):
// beta/f = 0 and full slip, where the residual traction vanishes. Checked against closed forms
// written out here (the Flamant strip integrals of full slip, eqn (15) with eqn (1b) for similar
// materials), against brute-force scans over planes and over the cycle, against the crack solver
// with more points, and the refusals. The numerical residual (beta/f != 0) is checked in
// tests/gsl/test_fatigue.cpp, the 50-digit references in tests/mp/test_fatigue_highprec.cpp.
#include "catch.hpp"

#include <fretting/cycle_contact.hpp>
#include <fretting/fatigue.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

using Catch::Matchers::Contains;
using fretting::contact_edge;
using fretting::cycle_branch;
using fretting::cycle_state;

namespace {

const double pi = 3.141592653589793;

using bulk = fretting::bulk_stress_over_p0<double>;

/// The specimen's stress (p0) under full slip, written out: uniform pressure p0 and the pad's
/// shear q = sgn f p0 on [-1, 1] (the specimen receives -q), bulk stress bulk_value, y > 0.
/// Flamant kernels integrated over X = xi - s from xi - 1 to xi + 1 (r^2 = X^2 + y^2):
///   int X^2 y / r^4 = (atan(X/y) - X y/r^2)/2,   int y^3 / r^4 = (atan(X/y) + X y/r^2)/2,
///   int X y^2 / r^4 = -y^2/(2 r^2),              int X^3 / r^4 = ln(r^2)/2 + y^2/(2 r^2).
fretting::stress_state<double> full_slip_stress(double f, double sgn, double bulk_value, double xi,
                                                double y) {
    auto F = [&](double X, int which) {
        const double r2 = X * X + y * y;
        switch (which) {
            case 0:
                return 0.5 * (std::atan(X / y) - X * y / r2);
            case 1:
                return 0.5 * (std::atan(X / y) + X * y / r2);
            case 2:
                return -y * y / (2 * r2);
            default:
                return 0.5 * std::log(r2) + y * y / (2 * r2);
        }
    };
    auto I = [&](int which) { return F(xi + 1, which) - F(xi - 1, which); };
    const double c = 2 / pi;
    // pressure (normal force into the body): -(2/pi) (X^2 y, y^3, X y^2)/r^4
    // shear on the specimen -sgn f along +x: -(-sgn f)(2/pi) (X^3, X y^2, X^2 y)/r^4
    return {-c * I(0) + sgn * f * c * I(3) + bulk_value, -c * I(1) + sgn * f * c * I(2),
            -c * I(2) + sgn * f * c * I(0)};
}

/// dg/dx of the paper's solution for similar materials (lambda = 0), written out from eqn (15):
/// pi g' = ln((1 + t + w)/(1 + t + w')) - ln((1 + t - w)/(1 + t - w')),
/// w = u + sgn(u) sqrt(u^2 - alpha^2), w' = alpha^2/w, alpha = sqrt(1 - t^2); 0 in the stick zone.
double similar_slip_gradient(double t, double u) {
    const double alpha = std::sqrt(1 - t * t);
    if (std::fabs(u) <= alpha) return 0;
    const double w = u + (u > 0 ? 1 : -1) * std::sqrt(u * u - alpha * alpha),
                 wp = alpha * alpha / w;
    return (std::log((1 + t + w) / (1 + t + wp)) - std::log((1 + t - w) / (1 + t - wp))) / pi;
}

/// Half-increments for a brute-force scan of a steady half-cycle at xi: uniform, plus points
/// graded geometrically (1e-2 down to 1e-14) on both sides of the instant at which xi starts
/// to slip (found here by bisection on the increment's stick zone): the stress history has a
/// narrow cusp there.
std::vector<double> brute_half_increments(const fretting::steady_cycle<double>& c, double xi,
                                          int uniform) {
    const double tau0 = c.tau0();
    std::vector<double> tts;
    for (int i = 0; i <= uniform; ++i) tts.push_back(tau0 * i / uniform);
    if (std::fabs(xi) >= 1) return tts;
    auto inside = [&](double tt) {
        const auto z = fretting::detail::cycle_increment_zone(tt, tau0, c.bulk_term());
        return xi > z.lower() && xi < z.upper();
    };
    double lo = 1e-9, hi = tau0;
    if (!(inside(lo) && !inside(hi))) return tts;
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (inside(mid) ? lo : hi) = mid;
    }
    for (int k = 0; k <= 240; ++k) {
        const double d = 1e-2 * std::pow(1e-12, k / 240.0);
        for (double t : {lo - d, hi + d, lo, hi})
            if (t > 0 && t < tau0) tts.push_back(t);
    }
    return tts;
}

double rel(const fretting::stress_state<double>& a, const fretting::stress_state<double>& b) {
    return std::max({std::fabs(a.xx - b.xx), std::fabs(a.yy - b.yy), std::fabs(a.xy - b.xy)});
}

}  // namespace

TEST_CASE("beta/f = 0: the extremes are the paper's solution and its opposite, closed form",
          "[fatigue]") {
    for (double S : {0.0, 0.15, -0.15}) {
        const double tau0 = 0.6, f = 0.8, b = S * 4 * f;  // similar materials: S = b/(4 f)
        const auto c = fretting::solve_steady_cycle(tau0, 0.0, S);
        const auto fat = fretting::solve_cycle_fatigue(c, f, bulk{b});
        const auto& inc = c.increment();
        double worst = 0;
        for (double xi : {-0.99, -0.7, -0.3, 0.0, 0.4, 0.8, 0.999}) {
            // tractions: q(first_max) = q(steady_max) = q~, q(steady_min) = q(first_min) = -q~
            const double q = fretting::shear(inc, xi);
            CHECK(fat.shear(cycle_state::first_max, xi) == q);
            CHECK(fat.shear(cycle_state::steady_max, xi) == q);
            CHECK(fat.shear(cycle_state::steady_min, xi) == -q);
            CHECK(fat.shear(cycle_state::first_min, xi) == -q);
            for (double y : {0.0, 0.01, 0.3, 2.0}) {
                const auto p = fretting::specimen_stress_pressure(xi, y);
                const auto s = fretting::specimen_stress_shear(inc, xi, y);
                const fretting::stress_state<double> want_max{p.xx + f * s.xx + b, p.yy + f * s.yy,
                                                              p.xy + f * s.xy};
                const fretting::stress_state<double> want_min{p.xx - f * s.xx - b, p.yy - f * s.yy,
                                                              p.xy - f * s.xy};
                worst = std::max(worst, rel(fat.stress(cycle_state::steady_max, xi, y), want_max));
                worst = std::max(worst, rel(fat.stress(cycle_state::first_max, xi, y), want_max));
                worst = std::max(worst, rel(fat.stress(cycle_state::steady_min, xi, y), want_min));
                const auto r = fat.stress_range(xi, y);
                const fretting::stress_state<double> want_r{2 * (f * s.xx + b), 2 * f * s.yy,
                                                            2 * f * s.xy};
                worst = std::max(worst, rel(r, want_r));
                const auto m = fat.stress_mean(xi, y);
                worst = std::max(worst, rel(m, p));
                // the branches end at the turning points
                worst = std::max(
                    worst, rel(fat.stress_on_branch(cycle_branch::loading, tau0, xi, y), want_max));
                worst = std::max(
                    worst,
                    rel(fat.stress_on_branch(cycle_branch::loading, -tau0, xi, y), want_min));
                worst = std::max(
                    worst,
                    rel(fat.stress_on_branch(cycle_branch::unloading, -tau0, xi, y), want_min));
            }
        }
        CHECK(worst < 1e-13);
        // the first unloading is a steady half-cycle
        const auto u = fat.first_unloading();
        const auto range = fretting::cyclic_edge_slip_range(c);
        CHECK(u.lower == c.lower());
        CHECK(u.upper == c.upper());
        CHECK(u.edge_slip.leading == -range.leading);
        CHECK(u.edge_slip.trailing == -range.trailing);
        CHECK(u.energy == Approx(fretting::cycle_energy(c) / 2).epsilon(1e-15));
        CHECK(fat.slip_range(0.95) == fretting::cyclic_slip_range(c, 0.95));
    }
}

TEST_CASE("full slip: the stresses at both extremes against the strip integrals written out",
          "[fatigue]") {
    // tau0 = 1: no stick zone at either extreme, q = +-f p0 uniformly, whatever beta/f (the
    // residual vanishes: zero_residual accepts any beta/f here)
    double worst = 0;
    for (double beta_over_f : {0.0, -0.22, 0.3}) {
        for (double b : {0.0, 0.4, -0.3}) {
            const double f = 0.5, S = 0.05 * (b > 0 ? 1 : (b < 0 ? -1 : 0));
            const auto c = fretting::solve_steady_cycle(1.0, beta_over_f, S);
            const auto fat = fretting::solve_cycle_fatigue(c, f, bulk{b});
            for (double xi : {-2.5, -1.01, -0.99, -0.4, 0.0, 0.7, 1.0, 1.3})
                for (double y : {1e-3, 0.05, 0.5, 3.0}) {
                    worst = std::max(worst, rel(fat.stress(cycle_state::steady_max, xi, y),
                                                full_slip_stress(f, 1, b, xi, y)));
                    worst = std::max(worst, rel(fat.stress(cycle_state::first_max, xi, y),
                                                full_slip_stress(f, 1, b, xi, y)));
                    worst = std::max(worst, rel(fat.stress(cycle_state::steady_min, xi, y),
                                                full_slip_stress(f, -1, -b, xi, y)));
                }
            // surface: sigma_xx = -1 inside + (2 f q/pi) ln|(xi + 1)/(xi - 1)| + bulk
            for (double xi : {-1.5, -0.999, -0.3, 0.5, 0.9999, 1.2}) {
                const double p = std::fabs(xi) < 1 ? -1.0 : 0.0;
                const double L = 2 * f / pi * std::log(std::fabs((xi + 1) / (xi - 1)));
                worst = std::max(
                    worst,
                    std::fabs(fat.surface_stress_xx(cycle_state::steady_max, xi) - (p + L + b)));
                worst = std::max(
                    worst,
                    std::fabs(fat.surface_stress_xx(cycle_state::steady_min, xi) - (p - L - b)));
            }
        }
    }
    WARN("full slip, stresses against the strip integrals written out: " << worst << " p0");
    CHECK(worst < 1e-13);
}

TEST_CASE("similar materials: the surface range is eqn (15) through eqn (1b)", "[fatigue]") {
    // sigma_xx(steady_max) - sigma_xx(steady_min) = 4 f H[q~] + 2 b and H[q~] = g~' - S (eqn 1b);
    // with S = 0: 4 f g~' (eqn 15 written out above) in the slip zones, 0 in the stick zone
    double worst = 0;
    for (double tau0 : {0.2, 0.6, 0.95}) {
        const double f = 0.7;
        const auto c = fretting::solve_steady_cycle(tau0, 0.0);
        const auto fat = fretting::solve_cycle_fatigue(c, f);
        for (int i = -60; i <= 60; ++i) {
            const double xi = 0.9999 * i / 60.0;
            const double want = 4 * f * similar_slip_gradient(tau0, xi);
            worst = std::max(worst, std::fabs(fat.surface_stress_xx_range(xi) - want));
        }
    }
    // with the bulk term: -4 f S + 2 b in the stick zone, 4 f (g~' - S) + 2 b everywhere
    for (double S : {-0.1, 0.12}) {
        const double f = 0.6, b = 0.35 * (S > 0 ? 1 : -1), tau0 = 0.7;
        const auto c = fretting::solve_steady_cycle(tau0, 0.0, S);
        const auto fat = fretting::solve_cycle_fatigue(c, f, bulk{b});
        for (int i = -60; i <= 60; ++i) {
            const double xi = 0.9999 * i / 60.0;
            const double want = 4 * f * (fretting::slip_gradient(c.increment(), xi) - S) + 2 * b;
            worst = std::max(worst, std::fabs(fat.surface_stress_xx_range(xi) - want));
        }
        const double mid = 0.5 * (c.lower() + c.upper());
        CHECK(fat.surface_stress_xx_range(mid) == Approx(-4 * f * S + 2 * b).margin(1e-13));
    }
    WARN("surface range against eqn (15) through eqn (1b): " << worst << " p0");
    CHECK(worst < 1e-12);
}

TEST_CASE("the edge singularity: exact coefficient and regular parts, error O(d)", "[fatigue]") {
    const double f = 0.8, b = 0.25;
    const auto c = fretting::solve_steady_cycle(0.6, 0.0, 0.08);
    const auto fat = fretting::solve_cycle_fatigue(c, f, bulk{b});
    for (auto state : {cycle_state::first_max, cycle_state::steady_min}) {
        for (auto edge : {contact_edge::leading, contact_edge::trailing}) {
            const auto a = fat.edge_stress_xx(state, edge);
            const double xe = fretting::edge_position<double>(edge);
            const double sgn = state == cycle_state::steady_min ? -1 : 1;
            // tension at the trailing edge at +Q0 (the specimen is pulled along -x), at the
            // leading edge at -Q0
            CHECK(a.log_coefficient == Approx(sgn * xe * 2 * f / pi).epsilon(1e-14));
            CHECK(a.outside - a.inside == Approx(1.0).epsilon(1e-14));
            std::array<double, 2> err{};
            for (int k = 0; k < 2; ++k) {
                const double d = k == 0 ? 1e-6 : 1e-7;
                const double in = fat.surface_stress_xx(state, xe - xe * d);
                const double out = fat.surface_stress_xx(state, xe + xe * d);
                const double L = a.log_coefficient * std::log(1 / d);
                err[static_cast<std::size_t>(k)] =
                    std::max(std::fabs(in - L - a.inside), std::fabs(out - L - a.outside));
            }
            CHECK(err[0] < 2e-5);
            CHECK(err[1] < 2e-6);
            CHECK(err[0] / err[1] > 5);  // first order in d
        }
    }
    const auto r = fat.edge_stress_xx_range(contact_edge::trailing);
    CHECK(r.inside == r.outside);
    const double d = 1e-7;
    CHECK(fat.surface_stress_xx_range(1 - d) ==
          Approx(r.log_coefficient * std::log(1 / d) + r.inside).margin(2e-6));
}

TEST_CASE("extremes over the whole cycle: brute force along both branches", "[fatigue]") {
    // A point that sticks first and slips later in a half-cycle does not see its extreme
    // sigma_xx at a turning point: the closed-form path, sampled densely here, is the reference.
    const double f = 0.7, b = -0.5, S = b / (f * 2.7), tau0 = 0.95;
    const auto c = fretting::solve_steady_cycle(tau0, 0.0, S);
    const auto fat = fretting::solve_cycle_fatigue(c, f, bulk{b});
    double worst = 0, overshoot = 0;
    for (double xi : {-0.9, -0.65, -0.2, 0.3, 0.649, 0.8, 0.97}) {
        double lo = 1e300, hi = -1e300;
        for (double tt : brute_half_increments(c, xi, 4000)) {
            for (auto br : {cycle_branch::loading, cycle_branch::unloading}) {
                const double tau = br == cycle_branch::loading ? 2 * tt - tau0 : tau0 - 2 * tt;
                const double v = fat.stress_on_branch(br, tau, xi, 0.0).xx;
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        }
        const auto e = fat.surface_stress_xx_extremes(xi);
        worst = std::max({worst, std::fabs(e.min - lo), std::fabs(e.max - hi)});
        // at the cusp the history is sqrt-like in time: the library evaluates it at the onset
        // instant (at the stick zone's own end), so that no sample of the brute force, whose
        // stresses next to the cusp carry rounding of order sqrt(eps) towards the inside of the
        // range, lies beyond the extremes by more than rounding
        CHECK(e.max >= hi - 1e-13);
        CHECK(e.min <= lo + 1e-13);
        const double smax = fat.surface_stress_xx(cycle_state::steady_max, xi);
        const double smin = fat.surface_stress_xx(cycle_state::steady_min, xi);
        overshoot =
            std::max({overshoot, e.max - std::max(smax, smin), std::min(smax, smin) - e.min});
    }
    WARN(
        "surface sigma_xx over the cycle: extremes against 4001 loads per branch and 960 "
        "graded at the slip onset: "
        << worst << " p0; largest overshoot beyond the turning points " << overshoot << " p0");
    // two-sided: the brute force's own samples next to the cusp are accurate to ~sqrt(eps) only
    CHECK(worst < 1e-8);
    CHECK(overshoot > 0.05);  // this case is not monotone: the turning points are not enough
}

TEST_CASE("SWT and Fatemi-Socie: critical plane against a brute-force scan", "[fatigue]") {
    // Brute force: 3600 planes, and the cycle sampled at 2000 half-increments per branch plus
    // 400 graded towards the instant at which the point starts to slip (the stick-zone end of
    // the increment passes it: the stress history has a narrow cusp there, sqrt-like in time).
    const fretting::elastic_specimen<double> al{0.33};
    const fretting::fatemi_socie_constants<double> fs{0.6, 3.0};
    double worst_swt = 0, worst_fs = 0;
    for (double b : {0.0, 0.3}) {
        const double f = 0.75, tau0 = 0.55, S = b / (4 * f);
        const auto c = fretting::solve_steady_cycle(tau0, 0.0, S);
        const auto fat = fretting::solve_cycle_fatigue(c, f, bulk{b});
        for (auto pt : std::vector<std::array<double, 2>>{
                 {0.99, 0.0}, {-0.95, 0.0}, {1.05, 0.0}, {0.5, 0.0}, {0.98, 0.02}, {-0.6, 0.3}}) {
            const double xi = pt[0], y = pt[1];
            const std::vector<double> tts = brute_half_increments(c, xi, 2000);
            std::vector<fretting::stress_state<double>> s, e;
            for (double tt : tts)
                for (auto br : {cycle_branch::loading, cycle_branch::unloading}) {
                    const double tau = br == cycle_branch::loading ? 2 * tt - tau0 : tau0 - 2 * tt;
                    s.push_back(fat.stress_on_branch(br, tau, xi, y));
                    e.push_back(fretting::detail::hooke_strain(s.back(), al));
                }
            double best_swt = 0, best_fs = -1e300;
            for (int j = 0; j < 3600; ++j) {
                const double th = pi * j / 3600.0, cs = std::cos(th), sn = std::sin(th);
                double smax = -1e300, emin = 1e300, emax = -1e300, gmin = 1e300, gmax = -1e300;
                for (std::size_t k = 0; k < s.size(); ++k) {
                    smax = std::max(smax,
                                    s[k].xx * cs * cs + s[k].yy * sn * sn + 2 * s[k].xy * cs * sn);
                    const double en = e[k].xx * cs * cs + e[k].yy * sn * sn + 2 * e[k].xy * cs * sn;
                    const double et = (e[k].yy - e[k].xx) * cs * sn + e[k].xy * (cs * cs - sn * sn);
                    emin = std::min(emin, en);
                    emax = std::max(emax, en);
                    gmin = std::min(gmin, et);
                    gmax = std::max(gmax, et);
                }
                best_swt = std::max(best_swt, std::max(smax, 0.0) * (emax - emin) / 2);
                best_fs = std::max(best_fs, (gmax - gmin) * (1 + fs.k * smax / fs.yield_stress));
            }
            const auto p = fat.swt(al, xi, y);
            const auto q = fat.fatemi_socie(al, fs, xi, y);
            INFO("xi = " << xi << ", y = " << y << ": SWT " << p.value << " vs " << best_swt
                         << ", FS " << q.value << " vs " << best_fs);
            // the library refines what the scan samples: it may only be larger, and by little
            CHECK(p.value >= best_swt * (1 - 1e-8));
            CHECK(q.value >= best_fs * (1 - 1e-8));
            if (best_swt > 0) worst_swt = std::max(worst_swt, (p.value - best_swt) / best_swt);
            worst_fs = std::max(worst_fs, (q.value - best_fs) / best_fs);
            CHECK(p.angle >= 0.0);
            CHECK(p.angle < pi);
        }
    }
    WARN("critical plane against 3600 planes x the graded cycle: SWT larger by at most "
         << worst_swt << ", Fatemi-Socie by " << worst_fs << " (relative)");
    CHECK(worst_swt < 1e-4);
    CHECK(worst_fs < 1e-4);
}

TEST_CASE("Ruiz parameters: the definitions and their maxima", "[fatigue]") {
    const double f = 0.8, tau0 = 0.6, b = 0.2, S = b / (4 * f);
    const auto c = fretting::solve_steady_cycle(tau0, 0.0, S);
    const auto fat = fretting::solve_cycle_fatigue(c, f, bulk{b});
    for (double xi : {-0.97, -0.9, 0.0, 0.85, 0.99}) {
        const auto r = fat.ruiz(xi);
        const auto e = fat.surface_stress_xx_extremes(xi);
        CHECK(r.sigma == std::max(e.max, 0.0));
        double qpeak = 0;
        for (int i = 0; i <= 2000; ++i) {
            const double tau = -tau0 + 2 * tau0 * i / 2000.0;
            const double ql = fat.shear(cycle_state::steady_min, xi) +
                              fretting::steady_shear_increment(c, tau, cycle_branch::loading, xi);
            const double qu = fat.shear(cycle_state::steady_max, xi) +
                              fretting::steady_shear_increment(c, tau, cycle_branch::unloading, xi);
            qpeak = std::max({qpeak, std::fabs(ql), std::fabs(qu)});
        }
        CHECK(r.shear == Approx(qpeak).margin(1e-9));
        CHECK(r.slip_range == fretting::cyclic_slip_range(c, xi));
        CHECK(r.sigma_shear == r.sigma * r.shear);
        CHECK(r.shear_slip == r.shear * r.slip_range);
        CHECK(r.sigma_shear_slip == r.sigma * r.shear * r.slip_range);
    }
    // in the steady stick zone there is no cyclic slip
    CHECK(fat.ruiz(0.5 * (c.lower() + c.upper())).shear_slip == 0.0);
    const auto m = fat.ruiz_max(1e-3);
    // the maxima lie at the stated distance from an edge (sigma_xx is log-singular there)
    CHECK(m.sigma_shear_slip.at_edge_distance);
    CHECK(std::fabs(std::fabs(m.sigma_shear_slip.position) - (1 - 1e-3)) < 1e-12);
    CHECK(m.sigma_shear_slip.value ==
          Approx(fat.ruiz(m.sigma_shear_slip.position).sigma_shear_slip));
    // no sample of a fine scan exceeds the maximum
    for (int i = 1; i < 4000; ++i) {
        const double xi = -1 + 1e-3 + (2 - 2e-3) * i / 4000.0;
        CHECK(fat.ruiz(xi).shear_slip <= m.shear_slip.value * (1 + 1e-12));
    }
}

TEST_CASE("largest tensile stress: at the tensile edge, growing like its log coefficient",
          "[fatigue]") {
    const double f = 0.8;
    const auto c = fretting::solve_steady_cycle(0.6, 0.0);
    const auto fat = fretting::solve_cycle_fatigue(c, f);
    const auto p3 = fat.largest_tensile_stress(cycle_state::steady_max, 1e-3);
    const auto p6 = fat.largest_tensile_stress(cycle_state::steady_max, 1e-6);
    CHECK(p3.at_edge_distance);
    // at +Q0 the tensile edge is the trailing one; the pressure jump puts the peak just outside
    CHECK(p3.position == Approx(1 + 1e-3).epsilon(1e-14));
    const auto a = fat.edge_stress_xx(cycle_state::steady_max, contact_edge::trailing);
    // sigma_xx(1 + d) = c ln(1/d) + C_outside + O(d)
    CHECK(std::fabs(p3.value - (a.log_coefficient * std::log(1e3) + a.outside)) < 5e-3);
    CHECK(std::fabs(p6.value - (a.log_coefficient * std::log(1e6) + a.outside)) < 5e-6);
    // at -Q0 the leading edge
    const auto m3 = fat.largest_tensile_stress(cycle_state::steady_min, 1e-3);
    CHECK(m3.position == Approx(-1 - 1e-3).epsilon(1e-14));
    // over the whole cycle, and the range
    CHECK(fat.largest_tensile_stress(1e-3).value >= p3.value - 1e-12);
    const auto r = fat.largest_stress_range(1e-3);
    CHECK(r.at_edge_distance);
    CHECK(r.value >= std::fabs(fat.surface_stress_xx_range(1 - 1e-3)) - 1e-12);
}

TEST_CASE("edge crack over the cycle: K at the extremes, closure, Delta K and its error",
          "[fatigue][crack]") {
    static const auto rules = fretting::make_cycle_crack_rules<64>();
    static const auto r256 = fretting::make_edge_crack_rule<256, double>();
    static const auto r128 = fretting::make_edge_crack_rule<128, double>();
    const double f = 0.8, b = 0.3, tau0 = 0.6, S = b / (4 * f);
    const auto c = fretting::solve_steady_cycle(tau0, 0.0, S);
    const auto fat = fretting::solve_cycle_fatigue(c, f, bulk{b});
    double worst_ratio = 0;
    for (double depth : {0.01, 0.1, 0.5, 2.0, 10.0}) {
        const auto k = fat.crack(rules, depth);
        CHECK(k.depth == depth);
        CHECK(k.edge == contact_edge::trailing);
        // the reference: the same stresses through a 256-point rule, Richardson with 128
        auto ref = [&](cycle_state st) {
            auto sigma = [&](double y) { return fat.stress(st, 1.0, y); };
            const auto kf = fretting::edge_crack_sif<256, double>(r256, sigma, depth);
            const auto kc = fretting::edge_crack_sif<128, double>(r128, sigma, depth);
            return fretting::stress_intensity<double>{(4 * kf.K_I - kc.K_I) / 3,
                                                      (4 * kf.K_II - kc.K_II) / 3};
        };
        for (auto st : {cycle_state::steady_max, cycle_state::steady_min}) {
            const auto want = ref(st);
            const auto& got = st == cycle_state::steady_max ? k.steady_max : k.steady_min;
            INFO("c = " << depth << ": K_I " << got.K_I << " +- " << got.K_I_error << " vs "
                        << want.K_I);
            // the stated error bounds the actual one (it overestimates it about 3 times)
            CHECK(std::fabs(got.K_I - want.K_I) <= got.K_I_error);
            CHECK(std::fabs(got.K_II - want.K_II) <= got.K_II_error);
            worst_ratio = std::max(worst_ratio, std::fabs(got.K_I - want.K_I) / got.K_I_error);
        }
        // the range of an open crack is the K of the stress range (closed form, superposition)
        auto range = [&](double y) { return fat.stress_range(1.0, y); };
        const auto kr = fretting::edge_crack_sif<256, double>(r256, range, depth);
        const auto kr2 = fretting::edge_crack_sif<128, double>(r128, range, depth);
        CHECK(k.open_delta_K_I == Approx((4 * kr.K_I - kr2.K_I) / 3)
                                      .margin(k.steady_max.K_I_error + k.steady_min.K_I_error));
        // closure: K_I < 0 at -Q0 near the compressed mouth; the range counts the opening only
        auto open = [](double v) { return std::max(v, 0.0); };
        CHECK(k.delta_K_I ==
              Approx(std::fabs(open(k.cycle_max.K_I) - open(k.cycle_min.K_I))).margin(1e-15));
        CHECK(k.closes() == (k.cycle_min.K_I < 0));
        CHECK(k.delta_K_II == Approx(k.cycle_max.K_II - k.cycle_min.K_II).margin(1e-15));
        CHECK(k.turning_points_extreme);
        CHECK(k.cycle_max.K_I == Approx(k.steady_max.K_I).margin(1e-13));
        CHECK(k.cycle_min.K_I == Approx(k.steady_min.K_I).margin(1e-13));
    }
    WARN("cycle crack: actual error / stated error at most " << worst_ratio);
    // a closed crack at -Q0: Delta K_I is K_I(+Q0) alone
    const auto k = fat.crack(rules, 0.1);
    CHECK(k.steady_min.closed());
    CHECK(k.delta_K_I == Approx(k.steady_max.K_I).margin(1e-14));
    // the leading edge is the tensile one at -Q0
    const auto kl = fat.crack(rules, contact_edge::leading, 0.1);
    CHECK(kl.steady_min.K_I > 0);
    CHECK(kl.steady_max.closed());
}

TEST_CASE("contact_cycle: SI units of the closed-form cycle", "[fatigue][contact]") {
    using fretting::material;
    using fretting::plane_state;
    const material<double> steel{210e9, 0.3};
    const double P = 2e5, Q = 1e5, a = 0.635e-3, f = 0.8, sigma = 60e6;
    // similar materials: beta = 0, the closed form holds
    const fretting::contact<double> ct(steel, steel, plane_state::plane_strain, P, Q, a, f,
                                       fretting::specimen_bulk_stress<double>{sigma});
    const fretting::contact_cycle<double> cy(ct);
    const auto& n = cy.normalised();
    const double p0 = ct.p0();
    CHECK(cy.amplitude() == Q);
    CHECK(n.cycle().tau0() == ct.tau());
    CHECK(n.bulk_stress() == Approx(sigma / p0).epsilon(1e-15));
    CHECK(n.cycle().bulk_term() == ct.bulk_term());
    CHECK(cy.stick_lower() == a * n.cycle().lower());
    CHECK(cy.edge_slip_range().trailing ==
          Approx(ct.slip_unit() * fretting::cyclic_edge_slip_range(n.cycle()).trailing));
    const double W = fretting::cycle_energy(n.cycle()) * ct.A() * std::pow(f * p0, 2) * a * a;
    CHECK(cy.energy_per_cycle() == Approx(W).epsilon(1e-14));
    CHECK(cy.first_unloading().energy == Approx(W / 2).epsilon(1e-14));
    const auto s = cy.stress(cycle_state::steady_max, 0.3 * a, 0.1 * a);
    const auto sn = n.stress(cycle_state::steady_max, 0.3, 0.1);
    CHECK(s.xx == Approx(p0 * sn.xx).epsilon(1e-15));
    CHECK(cy.shear(cycle_state::steady_min, 0.9 * a) ==
          Approx(ct.shear_unit() * n.shear(cycle_state::steady_min, 0.9)).epsilon(1e-15));
    const auto rules = fretting::make_cycle_crack_rules<64>();
    const auto k = cy.crack(rules, 0.05 * a);
    const auto kn = n.crack(rules, 0.05);
    CHECK(k.delta_K_I == Approx(kn.delta_K_I * p0 * std::sqrt(a)).epsilon(1e-14));
    CHECK(k.depth == 0.05 * a);
    {
        // every K of the result in Pa sqrt(m): the five states and the ranges
        const double unit = p0 * std::sqrt(a);
        using state = fretting::sif_estimate<double> fretting::cycle_crack<double>::*;
        for (state m :
             {&fretting::cycle_crack<double>::first_max, &fretting::cycle_crack<double>::steady_max,
              &fretting::cycle_crack<double>::steady_min, &fretting::cycle_crack<double>::cycle_max,
              &fretting::cycle_crack<double>::cycle_min}) {
            CHECK((k.*m).K_I == Approx((kn.*m).K_I * unit).epsilon(1e-14));
            CHECK((k.*m).K_II == Approx((kn.*m).K_II * unit).epsilon(1e-14));
            // the error estimates are differences of extrapolations of K: rounding of c/a moves
            // them by a few eps of K itself, not of the estimate
            CHECK((k.*m).K_I_error ==
                  Approx((kn.*m).K_I_error * unit).margin(1e-14 * std::abs((kn.*m).K_I) * unit));
            CHECK((k.*m).K_II_error ==
                  Approx((kn.*m).K_II_error * unit).margin(1e-14 * std::abs((kn.*m).K_II) * unit));
        }
        CHECK(k.open_delta_K_I == Approx(kn.open_delta_K_I * unit).epsilon(1e-14));
        CHECK(k.delta_K_II == Approx(kn.delta_K_II * unit).epsilon(1e-14));
    }
    const auto sw = cy.swt(0.99 * a, 0.0);
    const auto swn = n.swt({0.3}, 0.99, 0.0);
    CHECK(sw.value == Approx(swn.value * p0 * p0 / steel.E).epsilon(1e-14));
    CHECK(sw.strain_amplitude == Approx(swn.strain_amplitude * p0 / steel.E).epsilon(1e-14));
    const auto rm = cy.ruiz_max(1e-3 * a);
    CHECK(rm.sigma_shear_slip.position == Approx(a * n.ruiz_max(1e-3).sigma_shear_slip.position));
    const auto e = cy.edge_stress_xx(cycle_state::steady_max, contact_edge::trailing);
    const double d = 1e-7 * a;
    CHECK(cy.surface_stress_xx(cycle_state::steady_max, a - d) ==
          Approx(e.log_coefficient * std::log(a / d) + e.inside).margin(1e-5 * p0));
    CHECK(cy.first_loading().tau() == ct.tau());
}

TEST_CASE("fatigue: refusals name the function, the parameter and the range", "[fatigue]") {
    const auto c = fretting::solve_steady_cycle(0.6, 0.0);
    const auto fat = fretting::solve_cycle_fatigue(c, 0.8);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // beta/f != 0 needs the numerical route
    const auto cb = fretting::solve_steady_cycle(0.6, -0.2);
    CHECK_THROWS_WITH(fretting::solve_cycle_fatigue(cb, 0.8), Contains("fretting::zero_residual") &&
                                                                  Contains("beta_over_f") &&
                                                                  Contains("route_residual"));
    CHECK_NOTHROW(fretting::solve_cycle_fatigue(fretting::solve_steady_cycle(1.0, -0.2), 0.5));
    // a residual of another cycle
    CHECK_THROWS_WITH(fretting::cycle_fatigue<double>(
                          c, 0.8, bulk{0.0},
                          fretting::zero_residual<double>(fretting::solve_steady_cycle(0.5, 0.0))),
                      Contains("residual"));
    CHECK_THROWS_WITH(fretting::solve_cycle_fatigue(c, 0.0),
                      Contains("f = 0") && Contains("0 < f"));
    CHECK_THROWS_WITH(fretting::solve_cycle_fatigue(c, 0.8, bulk{nan}), Contains("bulk_stress"));
    // f or |b| beyond sqrt(max)/1e4: the quadratic parameters would overflow (they returned inf:
    // b = DBL_MAX gave stress_range = 2 (f q + b), float f = 2.7e23 an infinite SWT)
    const double big = std::sqrt(std::numeric_limits<double>::max()) / 1e4;
    CHECK_THROWS_WITH(fretting::solve_cycle_fatigue(c, 2 * big),
                      Contains("fretting::cycle_fatigue: f = ") && Contains("sqrt(max)/1e4"));
    CHECK_THROWS_WITH(
        fretting::solve_cycle_fatigue(c, 0.8, bulk{-std::numeric_limits<double>::max()}),
        Contains("bulk_stress = -1.797") && Contains("overflow"));
    CHECK_NOTHROW(fretting::solve_cycle_fatigue(c, big, bulk{-big}));
    {
        const auto cf = fretting::solve_steady_cycle(0.6f, 0.0f);
        CHECK_THROWS_WITH(fretting::solve_cycle_fatigue(cf, 2.7e23f), Contains("f = 2.7"));
        // the largest accepted f in float: SWT finite at the centre of the contact
        const float fbig = std::sqrt(std::numeric_limits<float>::max()) / 1e4f;
        const auto ff = fretting::solve_cycle_fatigue(cf, fbig);
        CHECK(std::isfinite(ff.swt({0.3f}, 0.0f, 0.0f).value));
    }
    CHECK_THROWS_WITH(fat.stress(cycle_state::steady_max, 1.0, 0.0),
                      Contains("fretting::cycle_fatigue::stress") && Contains("xi"));
    CHECK_THROWS_WITH(fat.stress(cycle_state::steady_max, 0.0, -1.0), Contains("y = -1"));
    CHECK_THROWS_WITH(fat.shear(cycle_state::steady_max, 1.5), Contains("-1 <= xi <= 1"));
    CHECK_THROWS_WITH(fat.ruiz(1.0), Contains("fretting::cycle_fatigue::ruiz"));
    CHECK_THROWS_WITH(fat.stress_on_branch(cycle_branch::loading, 0.7, 0.0, 0.1),
                      Contains("stress_on_branch") && Contains("tau"));
    CHECK_THROWS_WITH(fat.largest_tensile_stress(cycle_state::steady_max, 0.0),
                      Contains("edge_distance") && Contains("<= edge_distance <= 0.25"));
    CHECK_THROWS_WITH(fat.ruiz_max(0.3), Contains("edge_distance"));
    CHECK_THROWS_WITH(fat.swt({0.7}, 0.5, 0.1), Contains("specimen.nu") && Contains("0.7"));
    CHECK_THROWS_WITH(fat.fatemi_socie({0.3}, {0.5, 0.0}, 0.5, 0.1), Contains("yield_stress"));
    CHECK_THROWS_WITH(fat.fatemi_socie({0.3}, {-1.0, 1.0}, 0.5, 0.1), Contains("k = -1"));
    const auto rules = fretting::make_cycle_crack_rules<64>();
    CHECK_THROWS_WITH(fat.crack(rules, 0.0),
                      Contains("fretting::cycle_fatigue::crack") && Contains("c = 0"));
    CHECK_THROWS_WITH(fat.crack(rules, 21.0), Contains("N^2/200") && Contains("20.48"));
    CHECK_THROWS_WITH(fat.crack(rules, nan), Contains("c = nan"));
    // the cycle's own refusals reach the facade with the numbers
    using fretting::material;
    const material<double> steel{210e9, 0.3};
    const fretting::contact<double> ct(steel, steel, fretting::plane_state::plane_strain, 2e5, -1e5,
                                       1e-3, 0.8);
    CHECK_THROWS_WITH(fretting::contact_cycle<double>(ct),
                      Contains("fretting::contact_cycle") && Contains("Q = -100000"));
    const auto fc = fretting::contact<double>::from_constants(
        1e-11, 0.0, 2e5, 1e5, 1e-3, 0.8, fretting::specimen_bulk_strain<double>{1e-4});
    CHECK_THROWS_WITH(fretting::contact_cycle<double>(fc), Contains("bulk_strain"));
    const auto fc0 = fretting::contact<double>::from_constants(1e-11, 0.0, 2e5, 1e5, 1e-3, 0.8);
    const fretting::contact_cycle<double> cy0(fc0);
    CHECK_THROWS_WITH(cy0.swt(0.0, 1e-4), Contains("specimen") && Contains("materials"));
    CHECK_THROWS_WITH(cy0.stress(cycle_state::steady_max, 1e-3, 0.0), Contains("x != -a"));
    CHECK_THROWS_WITH(cy0.crack(rules, 1.0), Contains("a N^2/200"));
    CHECK_THROWS_WITH(cy0.ruiz_max(1e-3), Contains("a/4"));
    // between the thresholds of an in-phase bulk strain: no closed-form steady state
    const fretting::contact<double> late(steel, steel, fretting::plane_state::plane_strain, 2e5,
                                         0.47 * 0.8 * 2e5, 1e-3, 0.8,
                                         fretting::specimen_bulk_stress<double>{-1e8});
    CHECK_THROWS_WITH(fretting::contact_cycle<double>(late),
                      Contains("fretting::contact_cycle") && Contains("pi |bulk_term| / 2"));
}

TEST_CASE("fatigue in float and long double", "[fatigue]") {
    const auto cf = fretting::solve_steady_cycle(0.6f, 0.0f, 0.05f);
    const auto ff =
        fretting::solve_cycle_fatigue(cf, 0.8f, fretting::bulk_stress_over_p0<float>{0.2f});
    const auto cl = fretting::solve_steady_cycle(0.6L, 0.0L, 0.05L);
    const auto fl =
        fretting::solve_cycle_fatigue(cl, 0.8L, fretting::bulk_stress_over_p0<long double>{0.2L});
    const auto c = fretting::solve_steady_cycle(0.6, 0.0, 0.05);
    const auto fd = fretting::solve_cycle_fatigue(c, 0.8, bulk{0.2});
    const auto sd = fd.stress(cycle_state::steady_max, 0.9, 0.05);
    CHECK(ff.stress(cycle_state::steady_max, 0.9f, 0.05f).xx == Approx(sd.xx).epsilon(1e-5));
    CHECK(static_cast<double>(fl.stress(cycle_state::steady_max, 0.9L, 0.05L).xx) ==
          Approx(sd.xx).epsilon(1e-14));
    CHECK(ff.swt({0.3f}, 0.9f, 0.05f).value ==
          Approx(fd.swt({0.3}, 0.9, 0.05).value).epsilon(1e-4));
    const auto rf = fretting::make_cycle_crack_rules<64, float>();
    CHECK(ff.crack(rf, 0.1f).delta_K_I ==
          Approx(fd.crack(fretting::make_cycle_crack_rules<64>(), 0.1).delta_K_I).epsilon(1e-4));
}
