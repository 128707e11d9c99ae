// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
//
// The stick zone of the worn flat contact: size alpha = b/a and eccentricity eps = e/a from the
// tangential force coefficient tau = Q/(fP) and the dissimilarity beta/f, in closed form
// (eqns 10a + 12 solved exactly; docs/theory.md, "Stick zone").
//
//   alpha = sqrt(1 - tau^2) / cosh(gamma/2),   eps = tau tanh(gamma/2),
//   gamma = pi (beta/f + eps2/(f p0 A))   [modified eqn (10a)].
//
// Coordinates. The paper measures x from the stick-zone centre (contact [-a+e, a+e], leading
// edge x = -a+e). This library's public functions take the pad-centred xi = (x - e)/a, contact
// [-1, 1], stick zone [-alpha - eps, alpha - eps], leading edge xi = -1.
#ifndef FRETTING_STICK_ZONE_HPP
#define FRETTING_STICK_ZONE_HPP

#include <fretting/constants.hpp>
#include <fretting/error.hpp>

#include <cmath>
#include <limits>

namespace fretting {

/// Slip regime of a contact.
enum class regime {
    partial_slip,  ///< |tau| < 1: a stick zone of size 2b > 0 (or complete stick at tau = 0, beta =
                   ///< 0)
    full_slip      ///< |tau| = 1: the verge of sliding; the stick zone shrinks to the point x = 0
};

/// The solved stick zone of one contact, in normalised form. Produced by solve_stick_zone();
/// the derived members are what the shear and slip closed forms need, computed once.
template <class Real = double>
struct stick_zone {
    Real tau;     ///< tangential force coefficient q0/(f p0) = Q/(f P), signed, |tau| <= 1
    Real lambda;  ///< effective dissimilarity beta/f + eps2/(f p0 A) (eqn 10a's right side / pi)
    Real alpha;   ///< stick-zone half-size b/a, in [0, 1]
    Real eps;     ///< eccentricity e/a (signed), |eps| <= 1 - alpha

    // ---- derived: the positive problem |tau| (a negative Q is the mirror image xi -> -xi of
    //      the problem with |Q| and the same beta, with shear and slip negated) ----
    Real sign;     ///< +1 for tau >= 0, -1 for tau < 0
    Real eps_pos;  ///< eccentricity of the positive problem, |tau| tanh(gamma/2)
    Real r1;  ///< alpha / x-, x- = 1 - eps_pos + sqrt((1 - eps_pos)^2 - alpha^2); 0 at full slip
    Real r2;  ///< alpha / x+, x+ = 1 + eps_pos + sqrt((1 + eps_pos)^2 - alpha^2); 0 at full slip
    Real one_minus_tau;  ///< 1 - |tau|, exact for the input

    // ---- added for the cancellation-free shear of eqn (9) (docs/stick_zone.md, "Shear") ----
    Real eps0;  ///< tanh(gamma/2), gamma = pi lambda: the full-slip eccentricity (10b) of the
                ///< positive problem, signed like lambda; |eps0| = validity_limit()
    Real mu;    ///< margin (|tau| - |eps0|)(|tau| + |eps0|) / (|tau| + |sinh(gamma/2)| sqrt(1 -
                ///< tau^2)) >= 0: zero on the validity boundary (the stick zone touches an edge)
                ///< and at tau = 0; 1 - eps0^2 at full slip. In the stick zone of the positive
                ///< problem q/(f p0) = (2/pi) atan2(mu + |eps0| d_near, sqrt(d_lower d_upper)).

    // ---- added for the slip closed forms (slip.hpp), computed once instead of per call ----
    Real one_minus_eps0;  ///< 1 - eps0 = 2/(1 + exp(gamma)), without cancellation; > 0
    Real one_plus_eps0;   ///< 1 + eps0 = 2/(1 + exp(-gamma)), without cancellation; > 0

    /// The regime: full slip at |tau| = 1, partial slip otherwise.
    fretting::regime kind() const {
        return one_minus_tau == Real(0) ? regime::full_slip : regime::partial_slip;
    }
    /// Pad-centred lower end of the stick zone, xi = -alpha - eps.
    Real lower() const { return -alpha - eps; }
    /// Pad-centred upper end of the stick zone, xi = alpha - eps.
    Real upper() const { return alpha - eps; }
};

namespace detail {
template <class Real>
Real check_lambda(const char* function, const Real& beta_over_f, const Real& bulk_term) {
    require_finite(function, "beta_over_f", beta_over_f);
    require_finite(function, "bulk_term", bulk_term);
    const Real lambda = beta_over_f + bulk_term;
    using std::abs;
    using std::tanh;
    const Real pi = fretting::pi<Real>();
    // With tanh(pi |lambda| / 2) == 1 in this precision the full-slip stick point lies on a
    // contact edge, where the edge slip is unbounded: outside what the type can represent.
    require(abs(tanh(pi * lambda / Real(2))) < Real(1), function, "beta_over_f + bulk_term", lambda,
            "tanh(pi |beta/f + eps2/(f p0 A)| / 2) < 1 in this precision",
            "the full-slip stick point would lie on a contact edge");
    return lambda;
}
}  // namespace detail

/// Smallest |tau| for which the paper's solution exists at this dissimilarity:
/// tanh(pi |beta/f + bulk_term| / 2). At equality the stick zone touches a contact edge.
template <class Real>
Real validity_limit(Real beta_over_f, Real bulk_term = Real(0)) {
    const Real lambda = detail::check_lambda("fretting::validity_limit", beta_over_f, bulk_term);
    using std::abs;
    using std::tanh;
    const Real pi = fretting::pi<Real>();
    return tanh(pi * abs(lambda) / Real(2));
}

/// Eqn (10b): eccentricity eps0 = e/a of the stick point at full slip (alpha = 0, Q = fP > 0):
/// (exp(gamma) - 1)/(exp(gamma) + 1) = tanh(gamma/2).
template <class Real>
Real full_slip_eccentricity(Real beta_over_f, Real bulk_term = Real(0)) {
    const Real lambda =
        detail::check_lambda("fretting::full_slip_eccentricity", beta_over_f, bulk_term);
    using std::tanh;
    const Real pi = fretting::pi<Real>();
    return tanh(pi * lambda / Real(2));
}

/// Stick zone from tau = Q/(fP) (signed) and beta/f, with the optional bulk-strain term
/// eps2/(f p0 A) of the modified eqn (10a). Exact solution of eqns (10a) + (12).
///
/// tau = 0 with lambda = 0 gives alpha = 1, eps = 0: no load, q = 0 in the whole contact.
/// A negative tau is the mirror image xi -> -xi of the problem with |tau| and the same lambda,
/// with q and g negated (docs/design.md); eps = tau tanh(gamma/2) is odd in tau.
///
/// Throws input_error for NaN or infinite input, |tau| > 1 (the pad slides), tau = 0 with
/// lambda != 0, and
/// |tau| < validity_limit(beta_over_f, bulk_term) (the stick zone would reach a contact edge).
template <class Real>
stick_zone<Real> solve_stick_zone(Real tau, Real beta_over_f, Real bulk_term = Real(0)) {
    constexpr const char* fn = "fretting::solve_stick_zone";
    detail::require_finite(fn, "tau", tau);
    const Real lambda = detail::check_lambda(fn, beta_over_f, bulk_term);
    using std::abs;
    using std::cosh;
    using std::exp;
    using std::sqrt;
    using std::tanh;
    const Real one(1), two(2);
    const Real pi = fretting::pi<Real>();
    const Real t = abs(tau);
    detail::require(t <= one, fn, "tau", tau, "-1 <= tau <= 1",
                    "the pad slides: |Q| cannot exceed fP");
    const Real half_gamma = pi * lambda / two;
    const Real limit = abs(tanh(half_gamma));
    detail::require(t > Real(0) || limit == Real(0), fn, "tau", tau,
                    "tau != 0 when beta/f + eps2/(f p0 A) != 0",
                    "without a tangential force a dissimilar pair has no stick zone inside the "
                    "contact: the complete-stick shear (5) is unbounded at the edges");
    detail::require(t >= limit, fn, "tau", tau,
                    "|tau| >= tanh(pi |beta/f + eps2/(f p0 A)| / 2) = validity_limit()",
                    "the stick zone would reach a contact edge: outside this model");
    stick_zone<Real> s{};
    s.tau = tau;
    s.lambda = lambda;
    s.sign = tau < Real(0) ? -one : one;
    s.one_minus_tau = one - t;
    s.alpha = sqrt(s.one_minus_tau * (one + t)) / cosh(half_gamma);  // eqns (10a) + (12)
    s.eps_pos = t * tanh(half_gamma);
    s.eps = s.sign * s.eps_pos;
    // x-/alpha = exp(sigma - gamma/2), x+/alpha = exp(sigma + gamma/2), tanh(sigma) = |tau|:
    // alpha/x-+ = sqrt((1 - |tau|)/(1 + |tau|)) exp(+-gamma/2).
    const Real root = sqrt(s.one_minus_tau / (one + t));
    s.r1 = root * exp(half_gamma);
    s.r2 = root * exp(-half_gamma);
    // mu = alpha (sinh sigma - |sinh(gamma/2)|) / cosh(gamma/2) without cancellation:
    // (|tau| - L)(|tau| + L) / (|tau| + |sinh(gamma/2)| sqrt(1 - tau^2)), L = |tanh(gamma/2)|.
    // |tau| - L is exact near the boundary (Sterbenz); what is left is the conditioning of L
    // itself in lambda (docs/stick_zone.md, "Accuracy").
    using std::sinh;
    s.eps0 = tanh(half_gamma);
    const Real denom = t + abs(sinh(half_gamma)) * sqrt(s.one_minus_tau * (one + t));
    s.mu = denom > Real(0) ? (t - limit) * (t + limit) / denom : Real(0);  // tau = 0: no load
    const Real gamma = pi * lambda;
    s.one_minus_eps0 = two / (one + exp(gamma));  // 1 - tanh(gamma/2), no cancellation
    s.one_plus_eps0 = two / (one + exp(-gamma));
    return s;
}

namespace detail {
/// Checks 0 <= alpha <= 1 and |eps| <= 1 - alpha, the latter with a slack of a few rounding
/// errors so that a stick zone solved exactly on the validity boundary is accepted.
template <class Real>
void check_alpha_eps(const char* function, const Real& alpha, const Real& eps) {
    require(is_finite(alpha) && alpha >= Real(0) && alpha <= Real(1), function, "alpha", alpha,
            "0 <= alpha <= 1", "alpha = b/a is the stick-zone half-size over the half-width");
    using std::abs;
    const Real slack = Real(8) * std::numeric_limits<Real>::epsilon();
    // A few ulps of slack for zones solved on the validity boundary, but never |eps| > 1 (the
    // stick point would lie outside the contact: 1 - |eps| < 0 makes x- or x+ negative).
    require(is_finite(eps) && abs(eps) <= (Real(1) - alpha) + slack && abs(eps) <= Real(1),
            function, "eps", eps, "|eps| <= 1 - alpha",
            "the stick zone must lie inside the contact");
}
/// max(0, (c - alpha)(c + alpha)): the squared root argument of x-, x+ (clamped at rounding).
template <class Real>
Real edge_product(const Real& c, const Real& alpha) {
    const Real v = (c - alpha) * (c + alpha);
    return v > Real(0) ? v : Real(0);
}
/// Error-free transformation (Knuth's TwoSum, any rounding to nearest): a + b = sum + err
/// exactly, sum = fl(a + b).
template <class Real>
void two_sum(const Real& a, const Real& b, Real& sum, Real& err) {
    sum = a + b;
    const Real bb = sum - a;
    err = (a - (sum - bb)) + (b - bb);
}
/// max(0, (1 + e)^2 - alpha^2) = (1 + e - alpha)(1 + e + alpha) for the given floating-point e
/// (= -eps or +eps) and alpha, each factor formed without the rounding of 1 + e: 1 + e =
/// c + c_err exactly (TwoSum), c -+ alpha = d + d_err exactly, and the three parts are summed
/// with the small ones first. The gap 1 + e - alpha thus has a relative error of about one
/// rounding even where it is far below DBL_EPSILON (a stick zone next to a contact edge);
/// (1 + e) - alpha formed in floating point would carry an absolute error of DBL_EPSILON/2.
template <class Real>
Real edge_product_exact(const Real& e, const Real& alpha) {
    Real c, c_err, d, d_err, w, w_err;
    two_sum(Real(1), e, c, c_err);
    two_sum(c, -alpha, d, d_err);
    two_sum(c, alpha, w, w_err);
    const Real gap = d + (d_err + c_err);
    const Real sum = w + (w_err + c_err);
    const Real v = gap * sum;
    return v > Real(0) ? v : Real(0);
}
}  // namespace detail

/// Residual of eqn (10a) for any (alpha, eps) of a contact loaded by Q >= 0:
/// ln(x+/x-) - pi (beta/f + bulk_term). Zero for the solved stick zone of the positive problem.
/// Needs alpha in [0, 1] and |eps| <= 1 - alpha. For Q < 0 use the overload with q_sign.
template <class Real>
Real consistency_residual(Real alpha, Real eps, Real beta_over_f, Real bulk_term = Real(0)) {
    constexpr const char* fn = "fretting::consistency_residual";
    detail::check_alpha_eps(fn, alpha, eps);
    detail::require_finite(fn, "beta_over_f", beta_over_f);
    detail::require_finite(fn, "bulk_term", bulk_term);
    using std::log;
    using std::sqrt;
    const Real one(1);
    const Real pi = fretting::pi<Real>();
    // gamma = pi lambda must be representable: otherwise the residual overflows (and with
    // x-+ = 0, i.e. |eps| = 1, it would be inf - inf = NaN).
    const Real lambda = beta_over_f + bulk_term;
    const Real gamma = pi * lambda;
    detail::require(detail::is_finite(gamma), fn, "beta_over_f + bulk_term", lambda,
                    "|pi (beta/f + eps2/(f p0 A))| < infinity in this precision",
                    "the right side gamma of eqn (10a) must be representable");
    const Real xm = (one - eps) + sqrt(detail::edge_product_exact(-eps, alpha));
    const Real xp = (one + eps) + sqrt(detail::edge_product_exact(eps, alpha));
    return log(xp / xm) - gamma;
}

/// Residual of eqn (10a) for a tangential force of either sign: q_sign = +1 (Q >= 0) or -1
/// (Q < 0), eps signed as in the pad frame. For Q < 0 the shear is -f p0 in the slip zones, so
/// the beta term of eqn (1b) enters eqn (7) with the opposite sign relative to q:
/// ln(x+/x-) = -pi (beta/f + bulk_term). The value equals minus the residual of the mirrored
/// (positive) problem at -eps, so |residual| is the same in both frames.
template <class Real>
Real consistency_residual(Real alpha, Real eps, Real beta_over_f, Real bulk_term, Real q_sign) {
    detail::require(q_sign == Real(1) || q_sign == Real(-1), "fretting::consistency_residual",
                    "q_sign", q_sign, "q_sign = +1 or -1", "the direction of Q");
    return q_sign > Real(0) ? consistency_residual(alpha, eps, beta_over_f, bulk_term)
                            : -consistency_residual(alpha, -eps, beta_over_f, bulk_term);
}

/// Residual of eqn (10a) for a solved stick zone, in its own sign of Q (see above); zero to
/// round-off.
template <class Real>
Real consistency_residual(const stick_zone<Real>& s) {
    return consistency_residual(s.alpha, s.eps, s.lambda, Real(0), s.sign);
}

}  // namespace fretting

#endif
