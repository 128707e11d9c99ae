// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
// (This header is MIT; a program that links fretting::gsl links GSL, which is GPL-3.)
//
// The paper's own numerical route for the stick zone, independent of the closed forms of
// stick_zone.hpp / tangential_force.hpp / shear.hpp (used to check them, tests/gsl):
//
//   * eqn (12) by quadrature of the stick-zone reduction q' of eqn (8). Two forms:
//       - tangential_force_quadrature: the order of the integrations in (12) swapped
//         (PV int sqrt(1-t^2)/(s-t) dt = pi s), one QAG after s = -cos(theta):
//           1 - q0/(f p0) = (alpha/(2 pi)) int_{-1}^{1} s L(s) / sqrt(1 - s^2) ds,
//           L(s) = ln((1 - eps + alpha s)/(1 + eps - alpha s));
//       - tangential_force_nested: eqn (12) literally, an outer QAG over t of
//         sqrt(1 - t^2) I(alpha, eps, t), I by QAWC (below).
//   * (alpha, eps) from the pair (10a) + (12) by root finding: a 1-D Brent on alpha for
//     (alpha/(2 pi)) J(alpha, d(alpha)) = 1 - |tau| (the "1 -" form keeps the relative
//     accuracy of alpha as |tau| -> 1), with the near-side gap d = 1 - |eps| - alpha between
//     the stick zone and the contact edge it drifts to from eqn (10a) by an inner Brent on
//     u = sqrt(d) (ln(x_far/x_near) is decreasing in u on 0 <= d <= 1 - alpha). The bracket is
//     [0, alpha_max], alpha_max where the stick zone touches the contact edge (d = 0, also
//     found by Brent). A 1-D Brent rather than a 2x2 hybrids: it never leaves the domain
//     d >= 0 where the square roots of x-+ are real.
//     Gap parametrisation: everything is computed from (alpha, d) and the far gap
//     D = 2 (1 - alpha) - d, never from 1 - eps: (1 -+ eps)^2 - alpha^2 = g (g + 2 alpha),
//     x = alpha + g + sqrt(g (g + 2 alpha)), 1 -+ eps -+ alpha cos th = g + 2 alpha sin^2 or
//     cos^2 (th/2). Near the validity boundary d is far below the resolution of a double near
//     1 (d ~ 1e-19 at 1e-9 relative from it) while eqns (10a) and (12) depend on it like
//     sqrt(d): in (alpha, eps) that rounding alone costs ~5e-10 in alpha; in (alpha, d) the
//     route keeps its accuracy up to the boundary (docs/stick_zone.md, "Accuracy").
//   * q/(f p0) in the stick zone from eqn (8) by QAWC of its principal-value integrals
//     (the log term and the beta/f term, which vanishes analytically) after s = -cos(theta),
//     t = -cos(theta0), which removes the 1/sqrt(1 - s^2) end singularities:
//       PV int g(s) ds / (sqrt(1-s^2)(s-t)) = PV int_0^pi g(-cos th) dth / (cos th0 - cos th)
//       cos th0 - cos th = 2 sin((th + th0)/2) sin((th - th0)/2).
//
// Results carry GSL's error estimates (propagated to alpha and eps through the slope of the
// equations). Everything is in double, the precision of GSL.
#ifndef FRETTING_GSL_STICK_ZONE_ROUTE_HPP
#define FRETTING_GSL_STICK_ZONE_ROUTE_HPP

#include <fretting/constants.hpp>
#include <fretting/error.hpp>
#include <fretting/gsl/adapter.hpp>
#include <fretting/stick_zone.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace fretting {
namespace gsl {

/// Tolerances of the route: the quadratures, and the root finders (Brent's bracket test).
struct route_options {
    tolerances quad{0, 1e-13, 2000};  ///< J of eqn (12), relative
    double root_epsabs = 1e-17;       ///< absolute tolerance of the root finders
    double root_epsrel = 2e-15;       ///< relative tolerance of the root finders
    int max_iter = 300;               ///< iterations of each root finder
};

/// (alpha, eps) of the route with error estimates.
struct route_stick_zone {
    double alpha;              ///< b/a
    double eps;                ///< e/a, signed (pad frame, negative Q mirrored back)
    double alpha_abserr;       ///< final bracket + quadrature error / slope
    double eps_abserr;         ///< the same for eps (through d eps / d alpha of eqn 10a)
    integration_result force;  ///< the last J of eqn (12): value = 1 - |tau| reached
    int iterations;            ///< Brent iterations on alpha
    std::size_t evaluations;   ///< integrand evaluations of all quadratures
    double gap = 0;            ///< near-side gap 1 - |eps| - alpha, with relative accuracy
};

namespace detail {
/// Argument checks of the route helpers (input_error naming the helper): alpha in [0, 1] and
/// |eps| <= 1 - alpha as for the closed forms (fretting::detail::check_alpha_eps), lambda
/// finite, gaps finite and >= 0 up to rounding.
inline void check_lambda_finite(const char* function, double lambda) {
    fretting::detail::require_finite(function, "lambda", lambda);
}
inline void check_alpha(const char* function, double alpha) {
    fretting::detail::check_alpha_eps(function, alpha, 0.0);
}
inline void check_gap(const char* function, const char* parameter, double gap) {
    const double slack = 8 * std::numeric_limits<double>::epsilon();
    fretting::detail::require(std::isfinite(gap) && gap >= -slack && gap <= 2 + slack, function,
                              parameter, gap, "0 <= gap <= 2 (up to rounding)",
                              "the gap between the stick zone and a contact edge, in units of a");
}
/// Runs a quadrature; when GSL stops with GSL_EROUND (the tolerance is below what round-off
/// allows, which QAWC/QAG detect at about 1e-14 of the integral's absolute value), the value
/// and error estimate it reached are returned instead: the estimate stays honest.
template <class Call>
integration_result accept_roundoff(Call&& call) {
    try {
        return call();
    } catch (const gsl_error& e) {
        if (e.status() != GSL_EROUND || !std::isfinite(e.value()) || !std::isfinite(e.abserr()))
            throw;
        return {e.value(), e.abserr(), 0};
    }
}
/// L(s) = ln((1 - eps + alpha s)/(1 + eps - alpha s)), the log term of eqns (7), (8).
inline double log_ratio(double alpha, double eps, double s) {
    return std::log(((1 - eps) + alpha * s) / ((1 + eps) - alpha * s));
}
/// L(-cos theta) from the gaps gm = 1 - eps - alpha, gp = 1 + eps - alpha (>= 0) between the
/// stick zone and the edges xi = -1, +1, without cancellation at the ends:
/// 1 - eps - alpha cos(th) = gm + 2 alpha sin^2(th/2),
/// 1 + eps + alpha cos(th) = gp + 2 alpha cos^2(th/2).
inline double log_ratio_theta_gaps(double alpha, double gm, double gp, double th) {
    const double sn = std::sin(0.5 * th), cs = std::cos(0.5 * th);
    // On the validity boundary (gap 0) L is -inf or +inf at an end, an integrable log
    // singularity; Clenshaw-Curtis (QAWC) samples the ends, so the argument is kept >= the
    // smallest normal double there (its node weight makes that contribution negligible).
    constexpr double tiny = std::numeric_limits<double>::min();
    return std::log(std::fmax(gm + 2 * alpha * sn * sn, tiny) /
                    std::fmax(gp + 2 * alpha * cs * cs, tiny));
}
/// The same from (alpha, eps): the gaps formed as (1 -+ eps) - alpha (absolute accuracy).
inline double log_ratio_theta(double alpha, double eps, double th) {
    return log_ratio_theta_gaps(alpha, std::fmax((1 - eps) - alpha, 0.0),
                                std::fmax((1 + eps) - alpha, 0.0), th);
}
/// L(-cos theta) - L(0) from the gaps, with relative accuracy for small alpha (log1p) and at
/// the ends; 1 -+ eps = g + alpha. Takes c = cos(th), sn = sin(th/2), cs = cos(th/2), so that
/// near th = pi they can be formed from pi - th (exact: sin(th/2) = cos((pi - th)/2), ...).
inline double log_ratio_centred_gaps(double alpha, double gm, double gp, double c, double sn,
                                     double cs) {
    const double cm = gm + alpha, cp = gp + alpha;  // 1 - eps, 1 + eps (> 0 for alpha > 0)
    const double am = alpha / cm, ap = alpha / cp;  // (ratios first: no underflow of alpha sn^2)
    const double um = -am * c, up = ap * c;
    // (on the validity boundary, gap 0, the argument vanishes at the end: kept >= the smallest
    // normal double, as in log_ratio_theta_gaps)
    constexpr double tiny = std::numeric_limits<double>::min();
    const double lm =
        std::abs(um) < 0.5 ? std::log1p(um) : std::log(std::fmax(gm / cm + 2 * am * sn * sn, tiny));
    const double lp =
        std::abs(up) < 0.5 ? std::log1p(up) : std::log(std::fmax(gp / cp + 2 * ap * cs * cs, tiny));
    return lm - lp;
}
inline double log_ratio_theta_centred_gaps(double alpha, double gm, double gp, double th) {
    return log_ratio_centred_gaps(alpha, gm, gp, std::cos(th), std::sin(0.5 * th),
                                  std::cos(0.5 * th));
}
/// x = (1 -+ eps) + sqrt((1 -+ eps)^2 - alpha^2) from its gap g = 1 -+ eps - alpha >= 0.
inline double x_of_gap(double alpha, double g) {
    return alpha + g + std::sqrt(g * (g + 2 * alpha));
}
/// Eqn (10a) residual ln(x+/x-) - gamma, real for |eps| <= 1 - alpha.
inline double residual_10a(double alpha, double eps, double gamma) {
    auto root = [alpha](double c) {
        const double v = (c - alpha) * (c + alpha);
        return v > 0 ? std::sqrt(v) : 0.0;
    };
    const double xm = (1 - eps) + root(1 - eps);
    const double xp = (1 + eps) + root(1 + eps);
    return std::log(xp / xm) - gamma;
}
/// Eqn (10a) of the positive problem in the near-side gap, as a function of u = sqrt(d),
/// d = 1 - |eps| - alpha: ln(x_far/x_near) - |gamma|, decreasing in u on [0, sqrt(1 - alpha)].
/// x_near = alpha + d + u sqrt(d + 2 alpha) (linear in u at the edge, where d = 0), x_far
/// from the far gap D = 2 (1 - alpha) - d.
inline double residual_10a_near_gap(double alpha, double u, double abs_gamma) {
    const double d = u * u;
    const double far = 2 * (1 - alpha) - d;
    const double x_near = alpha + d + u * std::sqrt(d + 2 * alpha);
    return std::log(x_of_gap(alpha, std::fmax(far, 0.0)) / x_near) - abs_gamma;
}
}  // namespace detail

/// J = int_{-1}^{1} s L(s) / sqrt(1 - s^2) ds = int_0^pi s L(s) d theta (s = -cos theta) by QAG,
/// from alpha and the gaps gap_minus = 1 - eps - alpha, gap_plus = 1 + eps - alpha (>= 0;
/// relative accuracy of a small gap is kept), so that
/// 1 - q0/(f p0) = alpha J / (2 pi) (eqn 12 with the integrations swapped).
inline integration_result stick_reduction_integral_gaps(double alpha, double gap_minus,
                                                        double gap_plus,
                                                        tolerances tol = {0, 1e-13, 2000}) {
    // s = -cos(theta): the Chebyshev weight becomes d theta. Not QAWS: its Clenshaw-Curtis
    // rule samples the ends, where L is -inf on the validity boundary. Not QAGS: near the
    // validity boundary or complete stick L has a near-log singularity of width sqrt(gap) at an
    // end (gap = 1 - |eps| - alpha), and QAGS's Wynn extrapolation converges there to the
    // integral of the gap = 0 limit (measured: an error of 2 pi sqrt(2 gap), 6e-6 at
    // gap = 5e-13, with an estimate of 5e-13). QAG's plain adaptive bisection resolves it;
    // the ends are split off so that the bisection starts near them, and where the
    // singularity is much narrower than that piece (its width in theta is sqrt(2 gap/alpha))
    // a second split puts it in a piece of its own.
    constexpr const char* fn = "fretting::gsl::stick_reduction_integral_gaps";
    detail::check_alpha(fn, alpha);
    detail::check_gap(fn, "gap_minus", gap_minus);
    detail::check_gap(fn, "gap_plus", gap_plus);
    const double pi = fretting::numbers::pi<double>();
    const double gm = std::fmax(gap_minus, 0.0), gp = std::fmax(gap_plus, 0.0);
    // full slip: L is constant, J = 0 (exactly; the centred form would be 0/0 at a gap of 0)
    if (alpha == 0) return {0.0, 0.0, 0};
    // int s d theta = 0: the constant L(0) is left out (J ~ alpha without cancellation)
    auto f = [=](double th) {
        return -std::cos(th) * detail::log_ratio_theta_centred_gaps(alpha, gm, gp, th);
    };
    // the pieces at the ends in the distance x from the end (th = x or th = pi - x): a
    // singularity of width ~1e-16 at th = pi is then resolved in x (relative resolution)
    auto f0 = [=](double x) {
        const double c = std::cos(x);
        return -c * detail::log_ratio_centred_gaps(alpha, gm, gp, c, std::sin(0.5 * x),
                                                   std::cos(0.5 * x));
    };
    auto f1 = [=](double x) {
        const double c = -std::cos(x);  // cos(pi - x)
        return -c * detail::log_ratio_centred_gaps(alpha, gm, gp, c, std::cos(0.5 * x),
                                                   std::sin(0.5 * x));
    };
    const double gap = std::fmin(std::fmin(gm, gp), 1.0);
    const double w = std::fmin(0.25 * pi, 8 * std::sqrt(gap) + 1e-3);
    const double w0 = alpha > 0 ? 16 * std::sqrt(2 * gap / alpha) : w;
    const bool split = w0 > 0 && w0 < 0.01 * w;  // gap 0: a log singularity at the end
    integration_result r{0, 0, 0};
    auto add = [&](integration_result p) {
        r.value += p.value;
        r.abserr += p.abserr;
        r.evaluations += p.evaluations;
    };
    auto piece = [&](const auto& g, double lo, double hi) {
        add(detail::accept_roundoff([&] { return qag(g, lo, hi, tol, 6); }));
    };
    piece(f, w, pi - w);
    for (int end = 0; end < 2; ++end) {
        const auto run = [&](const auto& g) {
            if (split) {
                piece(g, 0.0, w0);
                piece(g, w0, w);
            } else {
                piece(g, 0.0, w);
            }
        };
        if (end == 0)
            run(f0);
        else
            run(f1);
    }
    return r;
}

/// J from (alpha, eps): the gaps formed as (1 -+ eps) - alpha.
inline integration_result stick_reduction_integral(double alpha, double eps,
                                                   tolerances tol = {0, 1e-13, 2000}) {
    fretting::detail::check_alpha_eps("fretting::gsl::stick_reduction_integral", alpha, eps);
    return stick_reduction_integral_gaps(alpha, (1 - eps) - alpha, (1 + eps) - alpha, tol);
}

/// Eqn (12) by quadrature from alpha and the gaps gap_minus = 1 - eps - alpha, gap_plus =
/// 1 + eps - alpha: q0/(f p0) = 1 - alpha J / (2 pi). value and abserr are those of q0/(f p0).
inline integration_result tangential_force_quadrature_gaps(double alpha, double gap_minus,
                                                           double gap_plus,
                                                           tolerances tol = {0, 1e-13, 2000}) {
    constexpr const char* fn = "fretting::gsl::tangential_force_quadrature_gaps";
    detail::check_alpha(fn, alpha);
    detail::check_gap(fn, "gap_minus", gap_minus);
    detail::check_gap(fn, "gap_plus", gap_plus);
    const double k = alpha / (2 * fretting::numbers::pi<double>());
    integration_result j = stick_reduction_integral_gaps(alpha, gap_minus, gap_plus, tol);
    return {1 - k * j.value, k * j.abserr, j.evaluations};
}

/// Eqn (12) by quadrature: q0/(f p0) = 1 - alpha J / (2 pi), from (alpha, eps). value and
/// abserr are those of q0/(f p0).
inline integration_result tangential_force_quadrature(double alpha, double eps,
                                                      tolerances tol = {0, 1e-13, 2000}) {
    fretting::detail::check_alpha_eps("fretting::gsl::tangential_force_quadrature", alpha, eps);
    return tangential_force_quadrature_gaps(alpha, (1 - eps) - alpha, (1 + eps) - alpha, tol);
}

/// I(alpha, eps, t) of the paper (the PV integral of eqn 8, log term) times sqrt(1 - t^2),
/// plus the beta/f term pi lambda PV int ds/(sqrt(1-s^2)(s-t)) (zero analytically), by QAWC
/// in theta, from alpha and the gaps gap_minus = 1 - eps - alpha, gap_plus = 1 + eps - alpha
/// (>= 0, positive problem; their relative accuracy is kept, as in
/// stick_reduction_integral_gaps). Returns sqrt(1 - t^2) [I + pi lambda PV...]; 0 at |t| = 1.
inline integration_result stick_pv_integral_gaps(double alpha, double gap_minus, double gap_plus,
                                                 double lambda, double t,
                                                 tolerances tol = {1e-15, 1e-13, 2000}) {
    constexpr const char* fn = "fretting::gsl::stick_pv_integral_gaps";
    detail::check_alpha(fn, alpha);
    detail::check_gap(fn, "gap_minus", gap_minus);
    detail::check_gap(fn, "gap_plus", gap_plus);
    detail::check_lambda_finite(fn, lambda);
    fretting::detail::require(std::isfinite(t) && std::abs(t) <= 1, fn, "t", t, "-1 <= t <= 1");
    if (std::abs(t) == 1) return {0.0, 0.0, 0};
    // PV(alpha, eps, lambda; t) = PV(alpha, -eps, -lambda; -t) (s -> -s; the gaps swap):
    // evaluate with t <= 0 so that theta0 = acos(-t) is small near t = 1 and computed with
    // relative accuracy (near pi it would carry an absolute error of eps_d pi, fatal at
    // t = 1 - 1e-12).
    if (t > 0) return stick_pv_integral_gaps(alpha, gap_plus, gap_minus, -lambda, -t, tol);
    const double gm = std::fmax(gap_minus, 0.0), gp = std::fmax(gap_plus, 0.0);
    const double pi = fretting::numbers::pi<double>();
    const double th0 = std::acos(-t);
    // sin(th0) / (cos th0 - cos th) = (cot((th - th0)/2) - cot((th + th0)/2)) / 2: the factor
    // sqrt(1 - t^2) = sin(th0) cancels, and the second cotangent has its pole outside
    // [0, pi], at -th0 or 2 pi - th0: a QAWC with c outside the interval resolves it as t -> +-1.
    auto g = [=](double th) {
        return detail::log_ratio_theta_gaps(alpha, gm, gp, th) + pi * lambda;
    };
    auto xcot = [](double d) { return d == 0 ? 1.0 : d * std::cos(d) / std::sin(d); };  // d cot d
    const double c2 = th0 < 0.5 * pi ? -th0 : 2 * pi - th0;
    const auto f1 = [=](double th) { return 2 * g(th) * xcot(0.5 * (th - th0)); };
    const auto f2 = [=](double th) {
        const double d = 0.5 * (th + th0);
        const double dc = 0.5 * (th - c2);  // cot(d) = cot(dc), period pi
        return 2 * g(th) * (dc == 0 ? 1.0 : dc * std::cos(d) / std::sin(d));
    };
    // On the validity limit (a gap of 0, or below 1e-32) L has a log singularity at the end
    // th = 0 (gap_minus) or pi (gap_plus), at which QAWC's subdivision around the pole fails
    // (GSL_ESING): that end is split off, [0, th0/2] or [(pi + th0)/2, pi], away from the pole,
    // and integrated by QAGS, whose extrapolation converges to the integral of the gap = 0 limit
    // (as in stick_reduction_integral_gaps: off by ~2 pi sqrt(2 gap), below 1e-15 there, added to
    // the estimate). Larger gaps QAWC resolves as it is.
    // Gaps in [1e-32, 1e-8) leave a near-singularity of width w = sqrt(2 gap/alpha) in theta at
    // that end (gap + 2 alpha sin^2(theta/2) ~ gap + alpha theta^2/2), too narrow for QAWC's
    // bisection as well (GSL_ESING at gap = 3.9e-32): that end is split off too and integrated
    // by QAG on pieces graded from the end (w, 4 w, 16 w, ...), exact for the gap given.
    constexpr double log_gap = 1e-32, near_gap = 1e-8;
    const double lo = gm < near_gap ? 0.5 * th0 : 0.0;
    const double hi = gp < near_gap ? 0.5 * (pi + th0) : pi;
    integration_result p1{0, 0, 0}, p2{0, 0, 0};
    const auto add = [](integration_result& to, const integration_result& r) {
        to.value += r.value;
        to.abserr += r.abserr;
        to.evaluations += r.evaluations;
    };
    // The end theta = pi of the graded pieces in u = pi - theta, exact: theta itself carries an
    // absolute error of eps_d pi there, as wide as the near-singularity.
    const auto g_u = [=](double u) {
        const double sn = std::cos(0.5 * u), cs = std::sin(0.5 * u);
        constexpr double tiny = std::numeric_limits<double>::min();
        return std::log(std::fmax(gm + 2 * alpha * sn * sn, tiny) /
                        std::fmax(gp + 2 * alpha * cs * cs, tiny)) +
               pi * lambda;
    };
    const double pm0 = pi - th0;  // theta - th0 = pm0 - u
    const auto f1u = [=](double u) {
        const double dd = pm0 - u;
        return 2 * g_u(u) * xcot(0.5 * dd) / dd;
    };
    const auto f2u = [=](double u) {
        const double th = pi - u, d = 0.5 * (th + th0), dc = 0.5 * (th - c2);
        return 2 * g_u(u) * (dc == 0 ? 1.0 : dc * std::cos(d) / std::sin(d)) / (th - c2);
    };
    const std::array<std::array<double, 2>, 2> ends{{{0.0, lo}, {hi, pi}}};
    for (std::size_t i = 0; i < 2; ++i) {
        const double a = ends[i][0], b = ends[i][1];
        if (!(b > a)) continue;
        const double gap = i == 0 ? gm : gp;
        const auto run = [&](const auto& h, const auto& hu) {
            if (gap < log_gap) {
                integration_result r = detail::accept_roundoff([&] { return qags(h, a, b, tol); });
                r.abserr += 2 * pi * std::sqrt(2 * gap);
                return r;
            }
            integration_result r{0, 0, 0};
            const double width = b - a, w = std::sqrt(2 * gap / alpha);
            for (double d0 = 0, d1 = w; d0 < width; d0 = d1, d1 *= 4) {
                const double da = std::fmin(d1, width);
                // (each piece smooth on its scale: QAG, 21 points; QAGS's extrapolation
                // reported GSL_ESING on pieces of width 1e-15 whose estimate was 1e-28)
                add(r, detail::accept_roundoff([&] {
                        return i == 0 ? qag(h, a + d0, a + da, tol, 2) : qag(hu, d0, da, tol, 2);
                    }));
            }
            return r;
        };
        add(p1, run([=](double th) { return f1(th) / (th - th0); }, f1u));
        add(p2, run([=](double th) { return f2(th) / (th - c2); }, f2u));
    }
    add(p1, detail::accept_roundoff([&] { return qawc(f1, lo, hi, th0, tol); }));
    add(p2, detail::accept_roundoff([&] { return qawc(f2, lo, hi, c2, tol); }));
    return {0.5 * (p1.value - p2.value), 0.5 * (p1.abserr + p2.abserr),
            p1.evaluations + p2.evaluations};
}

/// The same from (alpha, eps): the gaps formed as (1 -+ eps) - alpha (an absolute error of about
/// eps_d, which next to an edge the shear feels like gap^-1/2: stick_pv_integral_gaps there).
inline integration_result stick_pv_integral(double alpha, double eps, double lambda, double t,
                                            tolerances tol = {1e-15, 1e-13, 2000}) {
    constexpr const char* fn = "fretting::gsl::stick_pv_integral";
    fretting::detail::check_alpha_eps(fn, alpha, eps);
    detail::check_lambda_finite(fn, lambda);
    fretting::detail::require(std::isfinite(t) && std::abs(t) <= 1, fn, "t", t, "-1 <= t <= 1");
    return stick_pv_integral_gaps(alpha, std::fmax((1 - eps) - alpha, 0.0),
                                  std::fmax((1 + eps) - alpha, 0.0), lambda, t, tol);
}

/// q/(f p0) of the positive problem at the stick-zone coordinate t from eqn (8):
/// q = 1 - q'/(f p0) = 1 - sqrt(1 - t^2) PV.. / pi^2.
inline integration_result shear_route(double alpha, double eps, double lambda, double t,
                                      tolerances tol = {1e-15, 1e-13, 2000}) {
    constexpr const char* fn = "fretting::gsl::shear_route";
    fretting::detail::check_alpha_eps(fn, alpha, eps);
    detail::check_lambda_finite(fn, lambda);
    const double pi = fretting::numbers::pi<double>();
    integration_result r = stick_pv_integral(alpha, eps, lambda, t, tol);
    return {1 - r.value / (pi * pi), r.abserr / (pi * pi), r.evaluations};
}

/// Eqn (8) as shear_route, from alpha and the gaps gap_minus = 1 - eps - alpha, gap_plus =
/// 1 + eps - alpha of the positive problem (>= 0; as tangential_force_quadrature_gaps): next to
/// a contact edge the shear depends on the near-side gap like gap^-1/2, and the gaps formed from
/// a rounded (alpha, eps) carry an absolute error of about eps_d; given with their relative
/// accuracy (gsl::route_stick_zone::gap, near_gap_from_consistency) the route keeps its accuracy
/// up to the validity limit.
inline integration_result shear_route_gaps(double alpha, double gap_minus, double gap_plus,
                                           double lambda, double t,
                                           tolerances tol = {1e-15, 1e-13, 2000}) {
    const double pi = fretting::numbers::pi<double>();
    integration_result r = stick_pv_integral_gaps(alpha, gap_minus, gap_plus, lambda, t, tol);
    return {1 - r.value / (pi * pi), r.abserr / (pi * pi), r.evaluations};
}

/// Eqn (12) literally: 1 - alpha/(2 pi^2) int_{-1}^{1} sqrt(1-t^2) I(alpha, eps, t) dt, the
/// outer integral by QAG (t = -cos(theta)), the inner I by QAWC. abserr: outer estimate plus
/// the largest inner estimate times the interval length.
inline integration_result tangential_force_nested(double alpha, double eps,
                                                  tolerances outer = {1e-13, 1e-12, 500},
                                                  tolerances inner = {1e-15, 1e-13, 2000}) {
    fretting::detail::check_alpha_eps("fretting::gsl::tangential_force_nested", alpha, eps);
    const double pi = fretting::numbers::pi<double>();
    double inner_err = 0;
    std::size_t inner_evals = 0;
    auto G = [&](double th) {
        integration_result r = stick_pv_integral(alpha, eps, 0.0, -std::cos(th), inner);
        inner_err = std::fmax(inner_err, r.abserr);
        inner_evals += r.evaluations;
        return r.value * std::sin(th);
    };
    integration_result o = qag(G, 0.0, pi, outer, 2);
    const double k = alpha / (2 * pi * pi);
    return {1 - k * o.value, k * (o.abserr + pi * inner_err), o.evaluations + inner_evals};
}

/// The near-side gap d = 1 - |eps| - alpha (>= 0) between the stick zone and the contact
/// edge it drifts to (xi = -1 for lambda > 0, +1 for lambda < 0) from eqn (10a) at a given
/// alpha, by Brent on u = sqrt(d) in [0, sqrt(1 - alpha)] (positive problem, lambda signed).
/// root, lower, upper are d and its final bracket. With relative accuracy of d as d -> 0 (near
/// the validity boundary), where 1 - |eps| - alpha formed from a double eps cannot resolve it.
/// lambda = 0: d = 1 - alpha (eps = 0) exactly.
inline root_result near_gap_from_consistency(double alpha, double lambda,
                                             const route_options& opt = {}) {
    constexpr const char* fn = "fretting::gsl::near_gap_from_consistency";
    detail::check_alpha(fn, alpha);
    detail::check_lambda_finite(fn, lambda);
    const double g = std::abs(fretting::numbers::pi<double>() * lambda);
    const double room = 1 - alpha;  // d + |eps|
    if (g == 0 || room == 0) return {room, room, room, 0, 0};
    const double umax = std::sqrt(room);
    // at alpha = 0 (full slip) x_near = 2 d: stay off d = 0, where ln(x_far/x_near) = inf
    const double umin = alpha > 0 ? 0.0 : 1e-150;
    auto r = [=](double u) { return detail::residual_10a_near_gap(alpha, u, g); };
    // at alpha_max (the stick zone touches an edge) the root is an end, up to rounding
    if (r(umin) <= 0) return {umin * umin, umin * umin, umin * umin, 0, 1};
    if (r(umax) >= 0) return {room, room, room, 0, 2};
    const root_result u = brent(r, umin, umax, opt.root_epsabs, opt.root_epsrel, opt.max_iter);
    return {u.root * u.root, u.lower * u.lower, u.upper * u.upper, u.iterations, u.evaluations + 2};
}

/// eps from eqn (10a) at a given alpha (signed gamma = pi lambda, positive problem), through
/// the near-side gap: eps = sign(lambda) (1 - alpha - d). root, lower, upper in eps.
inline root_result eps_from_consistency(double alpha, double lambda,
                                        const route_options& opt = {}) {
    constexpr const char* fn = "fretting::gsl::eps_from_consistency";
    detail::check_alpha(fn, alpha);
    detail::check_lambda_finite(fn, lambda);
    const root_result d = near_gap_from_consistency(alpha, lambda, opt);
    const double sg = lambda < 0 ? -1.0 : 1.0, room = 1 - alpha;
    const double e = sg * (room - d.root), e_lo = sg * (room - d.lower),
                 e_hi = sg * (room - d.upper);
    return {e, std::fmin(e_lo, e_hi), std::fmax(e_lo, e_hi), d.iterations, d.evaluations};
}

/// The largest alpha for which eqn (10a) has a solution with |eps| <= 1 - alpha: there the
/// stick zone touches a contact edge (1 for lambda = 0). Refuses (input_error) a non-finite
/// lambda and tanh(pi |lambda| / 2) == 1.
inline double alpha_max_route(double lambda, const route_options& opt = {}) {
    constexpr const char* fn = "fretting::gsl::alpha_max_route";
    detail::check_lambda_finite(fn, lambda);
    // as solve_stick_zone (classify_load): with tanh(pi |lambda| / 2) == 1 the stick point of
    // full slip is on the edge and alpha_max (~ 4 exp(-pi |lambda|)) is below what the bracket
    // resolves
    fretting::detail::require(classify_load(1.0, lambda).status != load_status::lambda_too_large,
                              fn, "lambda", lambda, "tanh(pi |lambda| / 2) < 1 in this precision",
                              "the full-slip stick point would lie on a contact edge");
    const double g = std::abs(fretting::numbers::pi<double>() * lambda);
    if (g == 0) return 1.0;
    // eps = 1 - alpha: x- = alpha, x+ = 2 - alpha + 2 sqrt(1 - alpha); ln(x+/alpha) = |gamma|
    auto h = [=](double a) { return std::log((2 - a + 2 * std::sqrt(1 - a)) / a) - g; };
    return brent(h, 1e-300, 1.0, opt.root_epsabs, opt.root_epsrel, opt.max_iter).root;
}

/// (alpha, eps) from tau (signed) and lambda = beta/f + bulk_term by the paper's route:
/// Brent on alpha for eqn (12) by QAG, the near-side gap d(alpha) (so eps) from eqn (10a) by
/// Brent, all in (alpha, d) (accurate up to the validity boundary). Refuses the inputs
/// solve_stick_zone refuses.
inline route_stick_zone solve_stick_zone_route(double tau, double beta_over_f, double bulk_term = 0,
                                               const route_options& opt = {}) {
    constexpr const char* fn = "fretting::gsl::solve_stick_zone_route";
    // the library's rules (classify_load), as solve_stick_zone applies them
    const load_check<double> load = classify_load(tau, beta_over_f, bulk_term);
    if (!load.ok()) fretting::detail::refuse_load(fn, load, beta_over_f, bulk_term);
    const double lambda = load.lambda;
    const double t = std::abs(tau), sign = tau < 0 ? -1.0 : 1.0;
    std::size_t evals = 0;
    integration_result last{0, 0, 0};
    const double sg = lambda < 0 ? -1.0 : 1.0;  // side the stick zone drifts to
    // the gaps (gm, gp) = (1 - eps - alpha, 1 + eps - alpha) of the positive problem at alpha,
    // from the near-side gap d of eqn (10a): never through 1 - eps
    struct gaps {
        double d, gm, gp;
    };
    auto gaps_of = [&](double a) {
        const double d = near_gap_from_consistency(a, lambda, opt).root;
        const double far = 2 * (1 - a) - d;  // 1 + |eps| - alpha
        return sg > 0 ? gaps{d, d, far} : gaps{d, far, d};
    };
    auto eps_of = [&](double a) { return sg * ((1 - a) - gaps_of(a).d); };
    // G(alpha) = alpha J / (2 pi) - (1 - |tau|): increasing from -(1 - |tau|) at alpha = 0
    auto G = [&](double a) {
        const gaps g = gaps_of(a);
        integration_result j = stick_reduction_integral_gaps(a, g.gm, g.gp, opt.quad);
        evals += j.evaluations;
        last = j;
        return a * j.value / (2 * fretting::numbers::pi<double>()) - (1 - t);
    };
    const double amax = alpha_max_route(lambda, opt);
    double alpha, lo, hi;
    int iterations = 0;
    if (t == 1) {
        alpha = lo = hi = 0;
    } else if (t == 0) {
        alpha = lo = hi = 1;
    } else {
        // Near the validity boundary G(alpha_max) = |tau| - validity_limit is tiny: when it
        // comes out <= 0 (rounding of alpha_max) the root is alpha_max itself.
        if (G(amax) <= 0) {
            alpha = lo = hi = amax;
        } else {
            const root_result r =
                brent(G, 0.0, amax, opt.root_epsabs, opt.root_epsrel, opt.max_iter);
            alpha = r.root;
            lo = r.lower;
            hi = r.upper;
            iterations = r.iterations;
        }
    }
    const gaps g = gaps_of(alpha);
    const double eps = sg * ((1 - alpha) - g.d);
    // error propagation: G's quadrature error over its slope; eps through d eps/d alpha.
    double alpha_err = hi - lo, eps_err = 1e-16;
    if (alpha > 0) {
        // one-sided (backward) differences when alpha is within h of alpha_max
        const double h = 1e-6 * alpha;
        const double a2 = alpha + h <= amax ? alpha + h : alpha;
        const double a1 = alpha - h;
        const double slope = (G(a2) - G(a1)) / (a2 - a1);
        integration_result j = stick_reduction_integral_gaps(alpha, g.gm, g.gp, opt.quad);
        evals += j.evaluations;
        last = j;
        const double g_err = alpha * j.abserr / (2 * fretting::numbers::pi<double>());
        alpha_err += g_err / std::abs(slope);
        const double deda = (eps_of(a2) - eps_of(a1)) / (a2 - a1);
        eps_err += std::abs(deda) * alpha_err;
    }
    return {alpha, sign * eps, alpha_err, eps_err, last, iterations, evals, g.d};
}

}  // namespace gsl
}  // namespace fretting

#endif
