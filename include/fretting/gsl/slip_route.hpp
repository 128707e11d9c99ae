// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
// (This header is MIT; a program that links fretting::gsl links GSL, which is GPL-3.)
//
// The paper's numerical route for the slip, eqn (15), by GSL quadrature: an independent check
// of the closed forms of slip.hpp (which it does not use).
//
//   (1/(A f p0)) dg/dx = lambda + (1/pi) ln((1 - eps + x)/(1 + eps - x))
//                        - (1/pi^3) int_{-1}^{1} sqrt(1 - s^2) I(alpha, eps, s) / (x/b - s) ds,
//   sqrt(1 - s^2) I(alpha, eps, s) = 2 pi K(s),
//   K(s) = atan(alpha sqrt(1 - s^2)/(x- + alpha s)) + atan(alpha sqrt(1 - s^2)/(x+ - alpha s)),
//
// (paper coordinates a = 1, x from the stick-zone centre, x-+ as printed below eqn (8)). The
// slip is g(x) = int_{+-b}^{x} dg/dx; its stick-zone term is integrated over x inside the
// s-integral (Fubini), int_{xs}^{x} dv/(v/b - s) = b ln((x/b - s)/(xs/b - s)). The elementary
// terms (lambda and the logarithm of the uniform shear) are integrated analytically; the
// stick-zone term, the one under test, is one QAGS integral on pieces graded towards s = +-1:
//
//   g = lambda (x - xs) + (1/pi) int_{xs}^{x} ln((1 - eps + v)/(1 + eps - v)) dv
//       - (2 alpha / pi^2) int_{-1}^{1} K(s) ln((X - s)/(Xs - s)) ds,   X = x/b, Xs = +-1.
// Tolerance: epsrel 1e-12 per integral (1e-13 meets GSL's roundoff limit in some cases).
//
// Positive problem (Q > 0); a negative Q is the mirror image with g negated, as in slip.hpp.
#ifndef FRETTING_GSL_SLIP_ROUTE_HPP
#define FRETTING_GSL_SLIP_ROUTE_HPP

#include <fretting/detail/functions.hpp>
#include <fretting/gsl/adapter.hpp>
#include <fretting/slip.hpp>
#include <fretting/stick_zone.hpp>

#include <cmath>

namespace fretting {
namespace gsl {

/// A quadrature value with GSL's error estimate (sum of the estimates of the parts).
struct slip_route_result {
    double value;   ///< the quadrature value
    double abserr;  ///< the summed GSL error estimates
};

namespace detail {

struct route_frame {
    double alpha, eps, lambda, xm, xp;
    double gm, gp;  ///< x- - alpha, x+ - alpha: the kernel's denominators at s = -1, +1
};

inline route_frame make_route_frame(const stick_zone<double>& s) {
    using access = fretting::detail::stick_zone_access;
    const double e = access::eps_pos(s), al = s.alpha();
    // x-+ as defined below eqn (8); x-+ = alpha / r1,2 from the stick zone's own derived members
    // (stick_zone.hpp), which keep full accuracy when the stick zone is next to an edge, where
    // the printed 1 -+ eps + sqrt((1 -+ eps)^2 - alpha^2) from the rounded alpha, eps would not.
    const double xm = al > 0 ? al / access::r1(s) : 2.0 * (1.0 - e);
    const double xp = al > 0 ? al / access::r2(s) : 2.0 * (1.0 + e);
    return {al, e, s.lambda(), xm, xp, std::fmax(xm - al, 0.0), std::fmax(xp - al, 0.0)};
}

/// A point s of [-1, 1] with 1 - s and 1 + s, exact where they are small: next to an end the
/// route integrates in the distance from it, which s itself resolves only to eps_d.
struct kernel_point {
    double s, one_minus_s, one_plus_s;
};

/// K(s) = sqrt(1 - s^2) I(alpha, eps, s) / (2 pi), the arctangent form of I quoted below eqn (8),
/// its denominators x- + alpha s = (x- - alpha) + alpha (1 + s) and x+ - alpha s = (x+ - alpha) +
/// alpha (1 - s) formed from the distance to the nearer end. At the end of a stick zone that
/// touches a contact edge (x- = alpha, or x+ = alpha) the denominator and r vanish together: the
/// term is its limit pi/2 there.
inline double stick_kernel(const route_frame& fr, const kernel_point& p) {
    const double r = fr.alpha * std::sqrt(p.one_minus_s * p.one_plus_s);
    const double d1 = p.s < 0 ? fr.gm + fr.alpha * p.one_plus_s : fr.xm + fr.alpha * p.s;
    const double d2 = p.s > 0 ? fr.gp + fr.alpha * p.one_minus_s : fr.xp - fr.alpha * p.s;
    const double half_pi = 0.5 * fretting::numbers::pi<double>();
    return (d1 > 0 ? std::atan(r / d1) : half_pi) + (d2 > 0 ? std::atan(r / d2) : half_pi);
}

/// QAGS; where GSL reports that roundoff stops it short of tol.epsrel (GSL_EROUND, GSL_ESING), the
/// tolerance is relaxed tenfold (at most twice), then GSL's value is accepted when its own error
/// estimate is within 1e-10 relative; otherwise the gsl_error propagates.
template <class F>
integration_result qags_robust(F&& f, double lo, double hi, tolerances tol) {
    for (int attempt = 0;; ++attempt) {
        try {
            return qags(f, lo, hi, tol);
        } catch (const gsl_error& e) {
            const bool roundoff = e.status() == GSL_EROUND || e.status() == GSL_ESING;
            if (!roundoff) throw;
            if (attempt >= 2) {
                // GSL's estimate says the value is good to 1e-10 (or to epsabs): take it.
                if (std::isfinite(e.value()) &&
                    e.abserr() <= std::fmax(tol.epsabs, 1e-10 * std::fabs(e.value()))) {
                    return {e.value(), e.abserr(), 0};
                }
                throw;
            }
            tol.epsrel *= 10;
        }
    }
}

/// int_{-1}^{1} f over [-1, 0] and [0, 1], each in the distance v from its end (-1, +1), v in
/// [0, 1], split geometrically at v = 10^k d (d = d_lower, d_upper > 0): resolves
/// near-singularities of width d at the ends, which QAGS alone under-resolves: the kernel
/// 1/(X - s) or ln(X - s) at X = +-(1 + d), and the boundary layer of K(s) of width
/// ~(x-+ - alpha)^2/alpha^2 when the stick zone is next to an edge. f takes a kernel_point: in
/// v the abscissas keep their relative resolution down to d (a double s = 1 - v would not below
/// eps_d, where a 1/(X - s) of X = 1 + 1e-17 is a step function). Each piece after the first
/// needs only the relative tolerance of the sum so far.
template <class F>
integration_result qags_graded(F&& f, double d_lower, double d_upper, tolerances tol) {
    integration_result total{0.0, 0.0, 0};
    for (int side = 0; side < 2; ++side) {
        const double d = side == 0 ? d_lower : d_upper;
        // s = -1 + v (side 0) or 1 - v (side 1): 1 + s or 1 - s is v exactly
        const auto g = [&f, side](double v) {
            const double w = 2.0 - v;
            return side == 0 ? f(kernel_point{-1.0 + v, w, v}) : f(kernel_point{1.0 - v, v, w});
        };
        // distances 0 < d < 10 d < ... < 10^(n-1) d < 0.1, then 1
        int n = 0;
        while (n < 400 && d * std::pow(10.0, n) < 0.1) ++n;
        for (int k = n; k >= 0; --k) {
            const double outer = k == n ? 1.0 : d * std::pow(10.0, k);
            const double inner = k == 0 ? 0.0 : d * std::pow(10.0, k - 1);
            if (!(outer > inner)) continue;
            tolerances t = tol;
            t.epsabs = std::fmax(tol.epsabs, 0.1 * tol.epsrel * std::fabs(total.value));
            const integration_result r = qags_robust(g, inner, outer, t);
            total.value += r.value;
            total.abserr += r.abserr;
            total.evaluations += r.evaluations;
        }
    }
    return total;
}

/// Widths of the near-singularities of the stick-zone kernel at s = -1, +1 (see qags_graded):
/// the boundary layer of K, where alpha sqrt(2 v) ~ x-+ - alpha, and the distance of the kernel's
/// pole or log singularity X from the zone (X - 1 or -X - 1, passed exactly as dX_upper,
/// dX_lower where |X| > 1, else a value >= 1).
inline void kernel_widths(const route_frame& fr, double dX_lower, double dX_upper, double& d_lower,
                          double& d_upper) {
    const double bl = fr.gm / fr.alpha, bu = fr.gp / fr.alpha;
    d_lower = std::fmin(0.5 * bl * bl, dX_lower);
    d_upper = std::fmin(0.5 * bu * bu, dX_upper);
    d_lower = std::fmax(d_lower, 1e-300);
    d_upper = std::fmax(d_upper, 1e-300);
}

}  // namespace detail

/// Eqn (15) by quadrature: (dg/dx)/(A f p0) at pad-centred xi, 0 in the stick zone (as
/// fretting::slip_gradient). |xi| < 1.
inline slip_route_result slip_gradient_route(const stick_zone<double>& s, double xi,
                                             tolerances tol = {0.0, 1e-12, 1000}) {
    fretting::detail::require(std::isfinite(xi) && std::fabs(xi) < 1.0,
                              "fretting::gsl::slip_gradient_route", "xi", xi, "-1 < xi < 1");
    const detail::route_frame fr = detail::make_route_frame(s);
    const double sign = fretting::detail::stick_zone_access::sign(s);
    const double u = sign * xi + fr.eps;
    if (fr.alpha > 0.0 && std::fabs(u) <= fr.alpha) return {0.0, 0.0};
    const double pi = fretting::numbers::pi<double>();
    double stick = 0, err = 0;
    const double xp = sign * xi;  // 1 - eps + x = 1 + xp, 1 + eps - x = 1 - xp (exact)
    if (fr.alpha > 0.0) {
        // X = u/b, |X| > 1; X - s from the distance of X from the zone's end, (|u| - b)/b, and
        // the exact 1 -+ s of the kernel point. |u| - b = gap - (1 -+ xp) from the exact gap
        // between the zone and the near edge (as slip_gradient forms it): from the rounded eps
        // and alpha it would carry their rounding, the whole error next to a tiny gap. A point
        // of the rounded slip zone inside the exact stick zone has gradient 0.
        const auto zf = fretting::detail::make_slip_frame(s);
        const double dU = u > 0 ? zf.gp - (1.0 - xp) : zf.gm - (1.0 + xp);
        if (!(dU > 0.0)) return {0.0, 0.0};
        const double dX = dU / fr.alpha;
        double dl = 0, du = 0;
        detail::kernel_widths(fr, u < 0 ? dX : 1.0, u > 0 ? dX : 1.0, dl, du);
        const integration_result r = detail::qags_graded(
            [&](const detail::kernel_point& p) {
                const double k = detail::stick_kernel(fr, p);
                return u > 0 ? k / (dX + p.one_minus_s) : -k / (dX + p.one_plus_s);
            },
            dl, du, tol);
        stick = 2.0 / (pi * pi) * r.value;
        err = 2.0 / (pi * pi) * r.abserr;
    }
    const double value = fr.lambda + std::log((1.0 + xp) / (1.0 - xp)) / pi - stick;
    return {value, err};
}

/// g/(A f p0 a) at pad-centred xi (|xi| <= 1) by quadrature of eqn (15) from the stick-zone end
/// on the side of xi (the stick point at full slip); 0 in the stick zone.
inline slip_route_result slip_route(const stick_zone<double>& s, double xi,
                                    tolerances tol = {0.0, 1e-12, 1000}) {
    fretting::detail::check_pad_position("fretting::gsl::slip_route", xi);
    const detail::route_frame fr = detail::make_route_frame(s);
    const double sign = fretting::detail::stick_zone_access::sign(s);
    const double u = sign * xi + fr.eps;
    if (fr.alpha > 0.0 && std::fabs(u) <= fr.alpha) return {0.0, 0.0};
    const double pi = fretting::numbers::pi<double>();
    const double us = u > 0 ? fr.alpha : -fr.alpha;
    // Elementary terms (the uniform shear f p0 over the contact and beta p0) integrated
    // analytically: int ln((1 + x)/(1 - x)) dx = [Y ln Y + Z ln Z], Y = 1 + x, Z = 1 - x, the
    // differences over [xs, xp] formed without cancellation (y2 ln y2 - y1 ln y1 =
    // h ln y2 + y1 log1p(h/y1)); the exact 1 -+ xp at the contact edges. Only the stick-zone
    // term, the one under test, is left to quadrature.
    const double xs = us - fr.eps, xp = sign * xi, D = u - us;
    const auto plogp_diff = [](double y1, double y2) {  // y2 ln y2 - y1 ln y1, y1, y2 >= 0
        if (y2 == 0.0) return y1 == 0.0 ? 0.0 : -y1 * std::log(y1);
        if (y1 == 0.0) return y2 * std::log(y2);
        const double h = (y2 - y1) / y1;
        if (std::fabs(h) > 0.5) return y2 * std::log(y2) - y1 * std::log(y1);
        return (y2 - y1) * std::log(y2) + y1 * std::log1p(h);
    };
    // [F]_{xs}^{xp}, F = Y ln Y + Z ln Z: the exact 1 - xp (right zone) or 1 + xp (left zone)
    // at the end nearer to the contact edge, the other end by adding |D|
    const double elem =
        D > 0 ? plogp_diff(1.0 + xs, (1.0 + xs) + D) + plogp_diff((1.0 - xp) + D, 1.0 - xp)
              : plogp_diff((1.0 + xp) - D, 1.0 + xp) + plogp_diff(1.0 - xs, (1.0 - xs) - D);
    double value = fr.lambda * D + elem / pi;
    double err = 0.0;
    if (fr.alpha > 0.0) {
        // ln((X - s)/(Xs - s)) = log1p((X - Xs)/(Xs - s)) with X - Xs = (x - xs)/b formed
        // directly: the plain ratio loses ~1/(X - Xs) next to the stick-zone end.
        // Xs - s = 1 - s or -(1 + s), exact from the kernel point
        const double dX = D / fr.alpha;
        double dl = 0, du = 0;
        detail::kernel_widths(fr, u < 0 ? -dX : 1.0, u > 0 ? dX : 1.0, dl, du);
        const integration_result r = detail::qags_graded(
            [&](const detail::kernel_point& p) {
                const double k = detail::stick_kernel(fr, p);
                const double Xs_minus_s = u > 0 ? p.one_minus_s : -p.one_plus_s;
                return k == 0.0 ? 0.0 : k * std::log1p(dX / Xs_minus_s);  // K(+-1) = 0
            },
            dl, du, tol);
        value -= 2.0 * fr.alpha / (pi * pi) * r.value;
        err += 2.0 * fr.alpha / (pi * pi) * r.abserr;
    }
    return {sign * value, err};
}

/// Both edge slips g(-1), g(+1) by the route.
inline edge_slips<double> edge_slip_route(const stick_zone<double>& s,
                                          tolerances tol = {0.0, 1e-12, 1000}) {
    return {slip_route(s, -1.0, tol).value, slip_route(s, 1.0, tol).value};
}

}  // namespace gsl
}  // namespace fretting

#endif
