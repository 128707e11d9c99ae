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
//     (alpha/(2 pi)) J(alpha, eps(alpha)) = 1 - |tau| (the "1 -" form keeps the relative
//     accuracy of alpha as |tau| -> 1), with eps(alpha) from eqn (10a) by an inner Brent
//     (ln(x+/x-) is increasing in eps on |eps| <= 1 - alpha). The bracket is [0, alpha_max],
//     alpha_max where the stick zone touches the contact edge (also found by Brent). A 1-D
//     Brent rather than a 2x2 hybrids: it never leaves the domain |eps| <= 1 - alpha where the
//     square roots of x-+ are real.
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

#include <cmath>
#include <cstddef>
#include <limits>

namespace fretting {
namespace gsl {

/// Tolerances of the route: the quadratures, and the root finders (Brent's bracket test).
struct route_options {
    tolerances quad{0, 1e-13, 2000};  ///< J of eqn (12), relative
    double root_epsabs = 1e-17;
    double root_epsrel = 2e-15;
    int max_iter = 300;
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
};

namespace detail {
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
/// L(-cos theta) without cancellation at the ends (where the stick zone may touch an edge):
/// 1 - eps - alpha cos(th) = (1 - eps - alpha) + 2 alpha sin^2(th/2),
/// 1 + eps + alpha cos(th) = (1 + eps - alpha) + 2 alpha cos^2(th/2).
inline double log_ratio_theta(double alpha, double eps, double th) {
    const double sn = std::sin(0.5 * th), cs = std::cos(0.5 * th);
    const double gm = std::fmax((1 - eps) - alpha, 0.0), gp = std::fmax((1 + eps) - alpha, 0.0);
    // On the validity boundary (gap 0) L is -inf or +inf at an end, an integrable log
    // singularity; Clenshaw-Curtis (QAWC) samples the ends, so the argument is kept >= the
    // smallest normal double there (its node weight makes that contribution negligible).
    constexpr double tiny = std::numeric_limits<double>::min();
    return std::log(std::fmax(gm + 2 * alpha * sn * sn, tiny) /
                    std::fmax(gp + 2 * alpha * cs * cs, tiny));
}
/// L(-cos theta) - L(0), with relative accuracy for small alpha (log1p) and at the ends.
inline double log_ratio_theta_centred(double alpha, double eps, double th) {
    const double c = std::cos(th);
    const double um = -alpha * c / (1 - eps), up = alpha * c / (1 + eps);
    const double sn = std::sin(0.5 * th), cs = std::cos(0.5 * th);
    const double lm =
        std::abs(um) < 0.5
            ? std::log1p(um)
            : std::log((std::fmax((1 - eps) - alpha, 0.0) + 2 * alpha * sn * sn) / (1 - eps));
    const double lp =
        std::abs(up) < 0.5
            ? std::log1p(up)
            : std::log((std::fmax((1 + eps) - alpha, 0.0) + 2 * alpha * cs * cs) / (1 + eps));
    return lm - lp;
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
}  // namespace detail

/// J = int_{-1}^{1} s L(s) / sqrt(1 - s^2) ds = int_0^pi s L(s) d theta (s = -cos theta) by QAG,
/// so that
/// 1 - q0/(f p0) = alpha J / (2 pi) (eqn 12 with the integrations swapped).
inline integration_result stick_reduction_integral(double alpha, double eps,
                                                   tolerances tol = {0, 1e-13, 2000}) {
    // s = -cos(theta): the Chebyshev weight becomes d theta. Not QAWS: its Clenshaw-Curtis
    // rule samples the ends, where L is -inf on the validity boundary. Not QAGS: near the
    // validity boundary or complete stick L has a near-log singularity of width sqrt(gap) at an
    // end (gap = 1 - |eps| - alpha), and QAGS's Wynn extrapolation converges there to the
    // integral of the gap = 0 limit (measured: an error of 2 pi sqrt(2 gap), 6e-6 at
    // gap = 5e-13, with an estimate of 5e-13). QAG's plain adaptive bisection resolves it;
    // the ends are split off so that the bisection starts near them.
    const double pi = fretting::pi<double>();
    auto f = [=](double th) {
        // int s d theta = 0: the constant L(0) is left out (J ~ alpha without cancellation)
        return -std::cos(th) * detail::log_ratio_theta_centred(alpha, eps, th);
    };
    const double gap = std::fmin((1 - std::abs(eps)) - alpha, 1.0);
    const double w = std::fmin(0.25 * pi, 8 * std::sqrt(std::fmax(gap, 0.0)) + 1e-3);
    integration_result r{0, 0, 0};
    for (const auto& piece :
         {std::make_pair(0.0, w), std::make_pair(w, pi - w), std::make_pair(pi - w, pi)}) {
        integration_result p =
            detail::accept_roundoff([&] { return qag(f, piece.first, piece.second, tol, 6); });
        r.value += p.value;
        r.abserr += p.abserr;
        r.evaluations += p.evaluations;
    }
    return r;
}

/// Eqn (12) by quadrature: q0/(f p0) = 1 - alpha J / (2 pi). value and abserr are those of
/// q0/(f p0).
inline integration_result tangential_force_quadrature(double alpha, double eps,
                                                      tolerances tol = {0, 1e-13, 2000}) {
    const double k = alpha / (2 * fretting::pi<double>());
    integration_result j = stick_reduction_integral(alpha, eps, tol);
    return {1 - k * j.value, k * j.abserr, j.evaluations};
}

/// I(alpha, eps, t) of the paper (the PV integral of eqn 8, log term) times sqrt(1 - t^2),
/// plus the beta/f term pi lambda PV int ds/(sqrt(1-s^2)(s-t)) (zero analytically), by QAWC
/// in theta. Returns sqrt(1 - t^2) [I + pi lambda PV...]; 0 at |t| = 1.
inline integration_result stick_pv_integral(double alpha, double eps, double lambda, double t,
                                            tolerances tol = {1e-15, 1e-13, 2000}) {
    fretting::detail::require(std::isfinite(t) && std::abs(t) <= 1,
                              "fretting::gsl::stick_pv_integral", "t", t, "-1 <= t <= 1");
    if (std::abs(t) == 1) return {0.0, 0.0, 0};
    // PV(alpha, eps, lambda; t) = PV(alpha, -eps, -lambda; -t) (s -> -s): evaluate with t <= 0
    // so that theta0 = acos(-t) is small near t = 1 and computed with relative accuracy (near
    // pi it would carry an absolute error of eps_d pi, fatal at t = 1 - 1e-12).
    if (t > 0) return stick_pv_integral(alpha, -eps, -lambda, -t, tol);
    const double pi = fretting::pi<double>();
    const double th0 = std::acos(-t);
    // sin(th0) / (cos th0 - cos th) = (cot((th - th0)/2) - cot((th + th0)/2)) / 2: the factor
    // sqrt(1 - t^2) = sin(th0) cancels, and the second cotangent has its pole outside
    // [0, pi], at -th0 or 2 pi - th0: a QAWC with c outside the interval resolves it as t -> +-1.
    auto g = [=](double th) { return detail::log_ratio_theta(alpha, eps, th) + pi * lambda; };
    auto xcot = [](double d) { return d == 0 ? 1.0 : d * std::cos(d) / std::sin(d); };  // d cot d
    const double c2 = th0 < 0.5 * pi ? -th0 : 2 * pi - th0;
    integration_result p1 = detail::accept_roundoff([&] {
        return qawc([=](double th) { return 2 * g(th) * xcot(0.5 * (th - th0)); }, 0.0, pi, th0,
                    tol);
    });
    integration_result p2 = detail::accept_roundoff([&] {
        return qawc(
            [=](double th) {
                const double d = 0.5 * (th + th0);
                const double dc = 0.5 * (th - c2);  // cot(d) = cot(dc), period pi
                return 2 * g(th) * (dc == 0 ? 1.0 : dc * std::cos(d) / std::sin(d));
            },
            0.0, pi, c2, tol);
    });
    return {0.5 * (p1.value - p2.value), 0.5 * (p1.abserr + p2.abserr),
            p1.evaluations + p2.evaluations};
}

/// q/(f p0) of the positive problem at the stick-zone coordinate t from eqn (8):
/// q = 1 - q'/(f p0) = 1 - sqrt(1 - t^2) PV.. / pi^2.
inline integration_result shear_route(double alpha, double eps, double lambda, double t,
                                      tolerances tol = {1e-15, 1e-13, 2000}) {
    const double pi = fretting::pi<double>();
    integration_result r = stick_pv_integral(alpha, eps, lambda, t, tol);
    return {1 - r.value / (pi * pi), r.abserr / (pi * pi), r.evaluations};
}

/// Eqn (12) literally: 1 - alpha/(2 pi^2) int_{-1}^{1} sqrt(1-t^2) I(alpha, eps, t) dt, the
/// outer integral by QAG (t = -cos(theta)), the inner I by QAWC. abserr: outer estimate plus
/// the largest inner estimate times the interval length.
inline integration_result tangential_force_nested(double alpha, double eps,
                                                  tolerances outer = {1e-13, 1e-12, 500},
                                                  tolerances inner = {1e-15, 1e-13, 2000}) {
    const double pi = fretting::pi<double>();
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

/// eps from eqn (10a) at a given alpha by Brent (signed gamma = pi lambda, positive problem).
inline root_result eps_from_consistency(double alpha, double lambda,
                                        const route_options& opt = {}) {
    const double gamma = fretting::pi<double>() * lambda;
    // at alpha = 0 (full slip) ln(x+/x-) is infinite at |eps| = 1: stay inside
    const double e = alpha > 0 ? 1 - alpha : std::nextafter(1.0, 0.0);
    if (e == 0) return {0.0, 0.0, 0.0, 0, 0};
    // at alpha_max (the stick zone touches an edge) the root is an end, up to rounding
    if (detail::residual_10a(alpha, -e, gamma) >= 0) return {-e, -e, -e, 0, 1};
    if (detail::residual_10a(alpha, e, gamma) <= 0) return {e, e, e, 0, 2};
    return brent([=](double eps) { return detail::residual_10a(alpha, eps, gamma); }, -e, e,
                 opt.root_epsabs, opt.root_epsrel, opt.max_iter);
}

/// The largest alpha for which eqn (10a) has a solution with |eps| <= 1 - alpha: there the
/// stick zone touches a contact edge (1 for lambda = 0).
inline double alpha_max_route(double lambda, const route_options& opt = {}) {
    const double g = std::abs(fretting::pi<double>() * lambda);
    if (g == 0) return 1.0;
    // eps = 1 - alpha: x- = alpha, x+ = 2 - alpha + 2 sqrt(1 - alpha); ln(x+/alpha) = |gamma|
    auto h = [=](double a) { return std::log((2 - a + 2 * std::sqrt(1 - a)) / a) - g; };
    return brent(h, 1e-300, 1.0, opt.root_epsabs, opt.root_epsrel, opt.max_iter).root;
}

/// (alpha, eps) from tau (signed) and lambda = beta/f + bulk_term by the paper's route:
/// Brent on alpha for eqn (12) by QAG, eps(alpha) from eqn (10a) by Brent. Refuses the
/// inputs solve_stick_zone refuses.
inline route_stick_zone solve_stick_zone_route(double tau, double beta_over_f, double bulk_term = 0,
                                               const route_options& opt = {}) {
    constexpr const char* fn = "fretting::gsl::solve_stick_zone_route";
    fretting::detail::require_finite(fn, "tau", tau);
    const double lambda = fretting::detail::check_lambda(fn, beta_over_f, bulk_term);
    const double t = std::abs(tau), sign = tau < 0 ? -1.0 : 1.0;
    fretting::detail::require(t <= 1, fn, "tau", tau, "-1 <= tau <= 1",
                              "the pad slides: |Q| cannot exceed fP");
    const double limit = fretting::validity_limit(lambda);
    fretting::detail::require(t >= limit && (t > 0 || limit == 0), fn, "tau", tau,
                              "|tau| >= validity_limit(beta_over_f, bulk_term), tau != 0 "
                              "unless beta/f + bulk_term = 0",
                              "the stick zone would reach a contact edge: outside this model");
    std::size_t evals = 0;
    integration_result last{0, 0, 0};
    auto eps_of = [&](double a) { return eps_from_consistency(a, lambda, opt).root; };
    // G(alpha) = alpha J / (2 pi) - (1 - |tau|): increasing from -(1 - |tau|) at alpha = 0
    auto G = [&](double a) {
        const double e = eps_of(a);
        integration_result j = stick_reduction_integral(a, e, opt.quad);
        evals += j.evaluations;
        last = j;
        return a * j.value / (2 * fretting::pi<double>()) - (1 - t);
    };
    const double amax = alpha_max_route(lambda, opt);
    double alpha, lo, hi;
    int iterations = 0;
    if (t == 1) {
        alpha = lo = hi = 0;
    } else if (t == 0) {
        alpha = lo = hi = 1;
    } else {
        // Near the validity boundary G(alpha_max) = |tau| - validity_limit is tiny and the
        // square-root edge of eqn (10a) makes it sensitive to the rounding of alpha_max: when
        // it comes out <= 0 the root is alpha_max itself.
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
    const double eps = eps_of(alpha);
    // error propagation: G's quadrature error over its slope; eps through d eps/d alpha.
    double alpha_err = hi - lo, eps_err = 1e-16;
    if (alpha > 0) {
        // one-sided (backward) differences when alpha is within h of alpha_max
        const double h = 1e-6 * alpha;
        const double a2 = alpha + h <= amax ? alpha + h : alpha;
        const double a1 = alpha - h;
        const double slope = (G(a2) - G(a1)) / (a2 - a1);
        integration_result j = stick_reduction_integral(alpha, eps, opt.quad);
        evals += j.evaluations;
        last = j;
        const double g_err = alpha * j.abserr / (2 * fretting::pi<double>());
        alpha_err += g_err / std::abs(slope);
        const double deda = (eps_of(a2) - eps_of(a1)) / (a2 - a1);
        eps_err += std::abs(deda) * alpha_err;
    }
    return {alpha, sign * eps, alpha_err, eps_err, last, iterations, evals};
}

}  // namespace gsl
}  // namespace fretting

#endif
