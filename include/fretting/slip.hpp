// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
//
// Slip (relative tangential displacement g) of the worn flat contact, eqns (15)-(20), in
// closed form everywhere: full slip (eqns 16-19) and partial slip (eqn 15 integrated exactly).
// Derivation and numerics: docs/slip.md.
//
// Units: g in A f p0 a, dg/dx in A f p0; xi = (x - e)/a pad-centred, contact [-1, 1].
// Signs: g has the direction of Q in both slip zones (g > 0 for Q > 0), 0 in the stick zone.
//
// Positive problem (Q > 0; a negative Q is the mirror image xi -> -xi with g negated). With
// u = x/a measured from the stick-zone centre (u = xi + eps), th = tanh(gamma/2),
// gamma = pi lambda, t = |tau|:
//   x- = (1 + t)(1 - th),  x+ = (1 + t)(1 + th),  s-+ = sqrt((1 -+ eps)^2 - alpha^2) = t -+ th,
//   w = u + sgn(u) sqrt(u^2 - alpha^2),  w' = alpha^2 / w  (w = alpha zeta, zeta the inverse
//   Joukowski map of u/alpha),
//   A1 = ln((x- + w)/(x- + w')),  A2 = ln((x+ - w)/(x+ - w')),  L = ln|w/alpha| = acosh|u/alpha|,
//   pi dg/dx   = A1 - A2                                                  (eqn 15 in closed form)
//   pi g       = (1 + xi) A1 + (1 - xi) A2 - 2 (1 - t) L                  (g = 0 at u = +-alpha)
//   pi g(-1)   = (1 + t) ln((1 + t)/(1 + th)) + (1 - t) ln((1 - t)/(1 - th))   (leading edge)
//   pi g(+1)   = (1 + t) ln((1 + t)/(1 - th)) + (1 - t) ln((1 - t)/(1 + th))   (trailing edge)
//   pi g0(xi)  = (1 + xi) ln((1 + xi)/(1 - eps0)) + (1 - xi) ln((1 - xi)/(1 + eps0))  (eqn 17)
// Near a stick-zone end the terms of pi g cancel (g ~ (u - alpha)^(3/2)); there the exact
// half-angle form of docs/slip.md ("Near the stick zone") is used instead.
#ifndef FRETTING_SLIP_HPP
#define FRETTING_SLIP_HPP

#include <fretting/constants.hpp>
#include <fretting/detail/atanh_minus_x.hpp>
#include <fretting/detail/edge_entropy.hpp>
#include <fretting/detail/functions.hpp>
#include <fretting/detail/type_traits.hpp>
#include <fretting/error.hpp>
#include <fretting/stick_zone.hpp>

#include <cmath>
#include <limits>

namespace fretting {

/// Slip at the two contact edges, g/(A f p0 a): leading edge xi = -1, trailing edge xi = +1.
template <class Real = double>
struct edge_slips {
    Real leading;   ///< g at the leading edge xi = -1 (limit from inside the contact)
    Real trailing;  ///< g at the trailing edge xi = +1 (limit from inside the contact)
};

namespace detail {

/// Quantities of the positive problem shared by the slip evaluators.
template <class Real>
struct slip_frame {
    Real t, one_minus_t, one_plus_t;     // |tau|
    Real th, one_minus_th, one_plus_th;  // tanh(gamma/2)
    Real alpha, eps;                     // alpha, eps_pos
    Real xm, xp, sm, sp;                 // x-, x+, s- = t - th, s+ = t + th
    // the gaps between the stick zone and the edges of the exact zone, 1 - eps - alpha (towards
    // the leading edge) and 1 + eps - alpha (towards the trailing one): s-+^2 / (1 -+ eps + alpha)
    Real gm, gp;
};

template <class Real>
slip_frame<Real> make_slip_frame(const stick_zone<Real>& s) {
    using access = stick_zone_access;
    using std::abs;
    const Real one(1);
    slip_frame<Real> fr{};
    fr.t = abs(s.tau());
    fr.one_minus_t = access::one_minus_tau(s);
    fr.one_plus_t = one + fr.t;
    // tanh(gamma/2), 1 -+ tanh(gamma/2): computed once by solve_stick_zone
    fr.th = access::eps0(s);
    fr.one_minus_th = access::one_minus_eps0(s);
    fr.one_plus_th = access::one_plus_eps0(s);
    fr.alpha = s.alpha();
    fr.eps = access::eps_pos(s);
    // x-+ = (1 + t)(1 -+ th) and s-+ = t -+ th exactly (docs/slip.md): well conditioned also
    // when the stick zone is next to an edge, where sqrt((1 -+ eps)^2 - alpha^2) from the
    // rounded alpha, eps would lose ~1/s-+ (docs/slip.md, "Conditioning").
    fr.xm = fr.one_plus_t * fr.one_minus_th;
    fr.xp = fr.one_plus_t * fr.one_plus_th;
    // s-+ = t -+ th from the complements near +-1: th is rounded (abs. error ~DBL_EPSILON/2),
    // while 1 -+ th keep their relative accuracy when th is next to +-1 (the edge slips of a
    // large |lambda| depend on s-+ relatively). On the validity boundary t = |th| (the stick
    // zone touching an edge) the exact zero of t -+ th is kept: the zone of the partial-slip
    // forms, located by the rounded alpha and eps, is empty there too.
    const Real sm_direct = fr.t - fr.th, sp_direct = fr.t + fr.th;
    fr.sm = sm_direct == Real(0) ? sm_direct
                                 : difference_near_one(fr.t, fr.one_plus_t, fr.one_minus_t, fr.th,
                                                       fr.one_plus_th, fr.one_minus_th);
    fr.sp = sp_direct == Real(0) ? sp_direct
                                 : difference_near_one(fr.t, fr.one_plus_t, fr.one_minus_t, -fr.th,
                                                       fr.one_minus_th, fr.one_plus_th);
    // 1 -+ eps = 1 -+ t th from the complements where the product is near 1 (the rounded eps
    // would leave ~DBL_EPSILON of 1 -+ eps); the gaps cQ - alpha = sQ^2/(cQ + alpha) keep their
    // relative accuracy when the stick zone is next to an edge (sQ -> 0), where 1 -+ eps - alpha
    // from the rounded eps and alpha would be their rounding (docs/slip.md, "Conditioning").
    const Real c_minus =
        fr.th > Real(0) ? fr.one_minus_t + fr.t * fr.one_minus_th : one - fr.t * fr.th;
    const Real c_plus =
        fr.th < Real(0) ? fr.one_minus_t + fr.t * fr.one_plus_th : one + fr.t * fr.th;
    fr.gm = fr.sm * fr.sm / (c_minus + fr.alpha);
    fr.gp = fr.sp * fr.sp / (c_plus + fr.alpha);
    return fr;
}

/// Slip pi g and gradient pi dg/dv in one slip zone of the positive problem, written for the
/// right zone (u > alpha, towards the trailing edge) with v = |u|. The left zone is the same
/// with (x-, 1 - eps, s-) and (x+, 1 + eps, s+) swapped and the gradient negated:
///   xP, xQ  : x at the far / the near contact edge of the zone (right zone: x-, x+),
///   cQ      : 1 + eps for the right zone (the near edge is at v = cQ; not passed: cQ + alpha
///             is formed as gQ + 2 alpha),
///   sP, sQ  : s- and s+ for the right zone,
///   m, n    : 1 - xi and 1 + xi for the right zone (distance to the near / far edge),
///   gQ      : the gap cQ - alpha between the stick zone and the near edge (gp for the right zone).
template <class Real>
struct zone_value {
    Real slip_pi;      // pi g/(A f p0 a) >= 0
    Real gradient_pi;  // pi dg/dv/(A f p0), v = |u| (>= 0)
};

/// With Gradient = false only slip_pi is computed (gradient_pi is left 0).
template <bool Gradient, class Real>
zone_value<Real> zone_slip(const slip_frame<Real>& fr, const Real& v, const Real& m, const Real& n,
                           const Real& xP, const Real& xQ, const Real& sP, const Real& sQ,
                           const Real& gQ) {
    using std::atanh;
    using std::log;
    using std::log1p;
    using std::min;
    using std::sqrt;
    const Real zero(0), one(1), two(2), four(4), half = one / two;
    const Real alpha = fr.alpha;
    if (!(sQ > zero) || !(v > alpha)) return {zero, zero};  // empty zone or its stick end
    // The distance from the stick-zone end is taken as vm = gQ - m, from the exact gap and the
    // exact distance m to the near edge: v - alpha from the rounded eps and alpha carries their
    // rounding (~DBL_EPSILON), which next to a tiny gap is the whole error of the slip (~vm^(3/2))
    // and of the gradient (~sqrt(vm)): relative ~DBL_EPSILON/vm (docs/slip.md, "Conditioning").
    // A point of the rounded slip zone that lies in the exact stick zone has vm <= 0: slip and
    // gradient 0. The batch kernels (detail/batch_kernels.inc) evaluate the same expressions.
    const Real vm = gQ - m;
    if (!(vm > zero)) return {zero, zero};
    const Real vv = alpha + vm;                   // v
    const Real cQ_plus_alpha = gQ + two * alpha;  // cQ + alpha
    const Real T = sqrt(vm / (vv + alpha));       // tanh(theta/2), cosh(theta) = v/alpha
    if (T <= half) {
        // Half-angle form (docs/slip.md, "Near the stick zone"): x = alpha e^p etc.,
        // tP = tanh(p/2) = (xP - alpha)/(xP + alpha), tQ likewise; the first-order terms of the
        // plain form cancel exactly and are removed analytically.
        const Real tP = two * xP * sP / ((xP + alpha) * (xP + alpha));
        const Real tQ = two * xQ * sQ / ((xQ + alpha) * (xQ + alpha));
        // 1/tQ - tP = 2 alpha (x- + x+) / ((xP + alpha)(xQ - alpha)), xQ - alpha = 2 xQ sQ/(xQ +
        // alpha)
        const Real k = alpha * (xP + xQ) * (xQ + alpha) / ((xP + alpha) * xQ * sQ);
        // 4 t R(T) - 2 n R(tP T) - 2 m R(T/tQ) regrouped with 2n + 2m = 4 as differences
        // R(a) - R(b), each formed from the exact a - b (1 - tP = 2 alpha/(xP + alpha)), so that
        // near full slip (tP, tQ -> 1) the O(1) terms do not cancel.
        const Real one_minus_tP = two * alpha / (xP + alpha);
        const Real one_minus_tQ = two * alpha / (xQ + alpha);
        // gap = tQ - T from the exact distance m = cQ - v to the near edge:
        // tQ^2 - T^2 = 2 alpha m / ((cQ + alpha)(v + alpha)). Formed as the difference of the
        // rounded tQ and T it would be pure rounding next to the edge (m ~ DBL_EPSILON), where
        // the terms below depend on it like ln(gap) (the log singularity at the edge).
        const Real gap = two * alpha * m / (cQ_plus_alpha * (vv + alpha) * (tQ + T));
        Real g = two * T * vm * k + two * n * atanh_difference(T, tP * T, T * one_minus_tP) -
                 four * fr.one_minus_t * atanh_minus_x(T);
        if (m > zero && gap > zero) {
            g += two * m * atanh_difference_edge(T, tQ, gap, one_minus_tQ);
        }
        if constexpr (!Gradient) return {g, zero};
        // pi dg/dv = 2 atanh(z), z = (T/tQ - tP T)/(1 - tP T^2/tQ) = T k / denom in [0, 1):
        // near the edge z -> 1, and 1 - z = (1 - T/tQ)(1 + tP T)/(1 - tP T^2/tQ) with
        // 1 - T/tQ = gap/tQ: 2 atanh(z) = ln((tQ + T)/gap) - 2 atanh(tP T).
        if (!(m > zero) || !(gap > zero)) return {g, std::numeric_limits<Real>::infinity()};
        const Real denom = one - T * T * tP / tQ;
        const Real z = T * k / denom;
        const Real grad =
            (denom > zero && z < half) ? two * atanh(z) : log((tQ + T) / gap) - two * atanh(tP * T);
        return {g, grad};
    }
    const Real S = sqrt(vm * (vv + alpha));
    const Real w = vv + S;
    const Real wp = alpha * alpha / w;
    const Real A1 = log1p(two * S / (xP + wp));
    const Real arg2 = -two * S / (xQ - wp);
    Real A2;
    if (arg2 >= -half) {
        A2 = log1p(arg2);
    } else {
        // xQ - w = m (1 + (cQ + v)/(sQ + S)): no cancellation near the contact edge.
        const Real near = m * (one + (cQ_plus_alpha + vm) / (sQ + S));
        A2 = near > zero ? log(near / (xQ - wp)) : -std::numeric_limits<Real>::infinity();
    }
    const Real L = log1p((vm + S) / alpha);  // acosh(v/alpha)
    Real g = n * A1 - two * fr.one_minus_t * L;
    if (m > zero) g += m * A2;
    if constexpr (!Gradient) return {g, zero};
    return {g, A1 - A2};
}

/// pi g and pi dg/dxi of the positive problem at pad-centred xi (|xi| <= 1); with
/// Gradient = false pi g only (gradient_pi = 0).
template <bool Gradient = true, class Real>
zone_value<Real> positive_slip(const slip_frame<Real>& fr, const Real& xi) {
    using std::log1p;
    const Real zero(0), one(1);
    const Real m_right = one - xi, n_right = one + xi;
    if (fr.alpha == zero) {
        // Full slip, eqns (16), (17): stick point u = 0, xi = -eps0 (eps = th at t = 1). The
        // stored 1 -+ th, not 1 -+ eps from the rounded eps: next to |eps0| = 1 the latter lose
        // ~DBL_EPSILON/(1 - |eps0|) in the edge slip (ln(2/(1 - eps0)) etc.).
        const Real c = -fr.th;
        // The stick point as represented, xi = -th: g = 0 there, as in the stick zone of the
        // partial-slip forms (the complements below would give a residue of ~1e-32).
        if (xi == c) return {zero, zero};
        const Real one_plus_c = fr.one_minus_th, one_minus_c = fr.one_plus_th;
        const Real g = edge_entropy(xi, n_right, m_right, c, one_plus_c, one_minus_c);
        if constexpr (!Gradient) return {g, zero};
        const Real d = difference_near_one(xi, n_right, m_right, c, one_plus_c, one_minus_c);
        const Real half = one / Real(2), x1 = d / one_plus_c, x2 = -d / one_minus_c;
        using std::abs;
        using std::log;
        // log1p near the stick point; the exact 1 -+ xi near the contact edges
        const Real l1 = abs(x1) < half ? log1p(x1) : log(n_right / one_plus_c);
        const Real l2 = abs(x2) < half ? log1p(x2) : log(m_right / one_minus_c);
        const Real grad = l1 - l2;
        return {g, grad};
    }
    const Real u = xi + fr.eps;
    // At the contact edges themselves the edge-slip closed form (edge_slip()) replaces the
    // zone form: the latter forms u -+ alpha from the rounded eps, alpha, which next to an edge
    // of a narrow slip zone (|eps0| -> 1) loses ~DBL_EPSILON/(zone width) relatively.
    if (u > fr.alpha) {
        zone_value<Real> r =
            zone_slip<Gradient>(fr, u, m_right, n_right, fr.xm, fr.xp, fr.sm, fr.sp, fr.gp);
        if (m_right == zero && fr.sp > zero) {
            r.slip_pi = edge_entropy_of_difference(fr.sp, fr.one_plus_t, fr.one_minus_t,
                                                   fr.one_minus_th, fr.one_plus_th);
        }
        return r;
    }
    if (u < -fr.alpha) {
        zone_value<Real> r =
            zone_slip<Gradient>(fr, -u, n_right, m_right, fr.xp, fr.xm, fr.sp, fr.sm, fr.gm);
        if (n_right == zero && fr.sm > zero) {
            r.slip_pi = edge_entropy_of_difference(fr.sm, fr.one_plus_t, fr.one_minus_t,
                                                   fr.one_plus_th, fr.one_minus_th);
        }
        if constexpr (Gradient) r.gradient_pi = -r.gradient_pi;
        return r;
    }
    return {zero, zero};  // stick zone
}

template <class Real>
void check_eps0(const char* function, const Real& eps0) {
    using std::abs;
    require(is_finite(eps0) && abs(eps0) < Real(1), function, "eps0", eps0, "-1 < eps0 < 1",
            "the full-slip stick point must lie inside the contact");
}

/// pi times the edge slips g(-1), g(+1) of the positive problem (units A f p0 a).
template <class Real>
edge_slips<Real> positive_edge_slips_pi(const slip_frame<Real>& fr) {
    return {edge_entropy_of_difference(fr.sm, fr.one_plus_t, fr.one_minus_t, fr.one_plus_th,
                                       fr.one_minus_th),
            edge_entropy_of_difference(fr.sp, fr.one_plus_t, fr.one_minus_t, fr.one_minus_th,
                                       fr.one_plus_th)};
}

/// ln(2 cosh(gamma/2)) = ln 2 + ln cosh(pi lambda / 2): pi/4 times the full-slip amplitude (19).
template <class Real>
Real log_two_cosh(const Real& lambda) {
    using std::log;
    return log(Real(2)) + log_cosh(numbers::pi<Real>() * lambda / Real(2));
}

/// Eqn (20) from the frame and ln(2 cosh(gamma/2)) of the same zone.
template <class Real>
Real slip_ratio_of(const slip_frame<Real>& fr, const Real& log_2cosh) {
    using std::min;
    if (fr.one_minus_t == Real(0)) return Real(1);
    const edge_slips<Real> e = positive_edge_slips_pi(fr);
    const Real den = Real(4) * log_2cosh;
    return min((e.leading + e.trailing) / den, Real(1));  // < 1 for |tau| < 1; min() absorbs
                                                          // rounding
}

/// Edge slips (units A f p0 a, signed like Q) from the frame of a zone of sign `sign`.
template <class Real>
edge_slips<Real> edge_slips_of(const slip_frame<Real>& fr, const Real& sign) {
    const Real pi = numbers::pi<Real>();
    const edge_slips<Real> e = positive_edge_slips_pi(fr);
    const Real lead = e.leading / pi, trail = e.trailing / pi;
    if (sign < Real(0)) return {-trail, -lead};  // mirror image
    return {lead, trail};
}

}  // namespace detail

/// Slip gradient (dg/dx)/(A f p0) at pad-centred xi: eqn (15) in closed form (eqn (16) at full
/// slip); 0 in the stick zone, infinite (log singularity) at the contact edges xi = +-1.
/// Signed like the slip: for Q > 0 negative in the leading zone, positive in the trailing one.
template <class Real>
Real slip_gradient(const stick_zone<Real>& s, detail::identity_t<Real> xi) {
    detail::check_pad_position("fretting::slip_gradient", xi);
    const auto fr = detail::make_slip_frame(s);
    const detail::zone_value<Real> r =
        detail::positive_slip(fr, detail::stick_zone_access::sign(s) * xi);
    // g(xi) = sign g+(sign xi): dg/dxi = g+'(sign xi).
    return r.gradient_pi / numbers::pi<Real>();
}

/// Slip g/(A f p0 a) at pad-centred xi (|xi| <= 1): zero in the stick zone, with the direction
/// of Q in both slip zones. Eqn (15) integrated in closed form from the stick-zone ends; at full
/// slip eqn (17).
template <class Real>
Real slip(const stick_zone<Real>& s, detail::identity_t<Real> xi) {
    detail::check_pad_position("fretting::slip", xi);
    const auto fr = detail::make_slip_frame(s);
    const Real sign = detail::stick_zone_access::sign(s);
    const detail::zone_value<Real> r = detail::positive_slip<false>(fr, sign * xi);
    return sign * r.slip_pi / numbers::pi<Real>();
}

/// Edge slips g(-1), g(+1) in units of A f p0 a (signed like Q). They depend on |tau| and
/// gamma = pi lambda only:
///   pi g+(-1) = (1 + t) ln((1 + t)/(1 + th)) + (1 - t) ln((1 - t)/(1 - th)),
///   pi g+(+1) = (1 + t) ln((1 + t)/(1 - th)) + (1 - t) ln((1 - t)/(1 + th)), th = tanh(gamma/2).
/// At full slip eqns (18a), (18b).
template <class Real>
edge_slips<Real> edge_slip(const stick_zone<Real>& s) {
    return detail::edge_slips_of(detail::make_slip_frame(s), detail::stick_zone_access::sign(s));
}

/// Eqn (19): tip-to-tip full-slip amplitude delta/(A f p0 a) = (2/pi) ln(4/(1 - eps0^2)),
/// eps0 = tanh(gamma/2): = (4/pi)(ln 2 + ln cosh(gamma/2)).
template <class Real>
Real full_slip_amplitude(Real beta_over_f, detail::identity_t<Real> bulk_term = Real(0)) {
    FRETTING_REQUIRE_REAL(Real);
    const Real lambda =
        detail::check_lambda("fretting::full_slip_amplitude", beta_over_f, bulk_term);
    return Real(4) / numbers::pi<Real>() * detail::log_two_cosh(lambda);
}

/// Eqn (20): Delta = (g(-1) + g(+1))/delta with delta of eqn (19) at the same beta/f (and bulk
/// term); >= 0 (for Q < 0 both are taken with the sign of Q). 1 at full slip, 0 at complete stick.
///   Delta = [2 ln cosh(gamma/2) + (1 + t) ln(1 + t) + (1 - t) ln(1 - t)] / [2 ln(2 cosh(gamma/2))]
template <class Real>
Real slip_ratio(const stick_zone<Real>& s) {
    return detail::slip_ratio_of(detail::make_slip_frame(s), detail::log_two_cosh(s.lambda()));
}

/// Eqn (17) in pad-centred form: g0/(A f p0 a) at full slip with the stick point at
/// xi = -eps0:  pi g0 = (1 + xi) ln((1 + xi)/(1 - eps0)) + (1 - xi) ln((1 - xi)/(1 + eps0)).
template <class Real>
Real full_slip_slip(Real eps0, detail::identity_t<Real> xi) {
    FRETTING_REQUIRE_REAL(Real);
    constexpr const char* fn = "fretting::full_slip_slip";
    detail::check_eps0(fn, eps0);
    detail::check_pad_position(fn, xi);
    const Real one(1);
    return detail::edge_entropy(xi, one + xi, one - xi, -eps0, one - eps0, one + eps0) /
           numbers::pi<Real>();
}

/// Eqns (18a), (18b): leading g0(-1) = (2/pi) ln(2/(1 + eps0)), trailing g0(+1) =
/// (2/pi) ln(2/(1 - eps0)), in units of A f p0 a.
template <class Real>
edge_slips<Real> full_slip_edge_slip(Real eps0) {
    FRETTING_REQUIRE_REAL(Real);
    detail::check_eps0("fretting::full_slip_edge_slip", eps0);
    using std::log;
    using std::log1p;
    const Real zero(0), one(1), two(2);
    const Real pi = numbers::pi<Real>();
    // ln(2/(1 + e)) = -log1p(-(1 - e)/2) for e >= 0 (1 - e exact for e >= 1/2; ln 2 - log1p(e)
    // would cancel as e -> 1), ln 2 - log1p(e) for e < 0 (a sum of positive terms).
    const auto ln_two_over_one_plus = [&](const Real& e) {
        return e >= zero ? -log1p(-(one - e) / two) : log(two) - log1p(e);
    };
    return {two / pi * ln_two_over_one_plus(eps0), two / pi * ln_two_over_one_plus(-eps0)};
}

}  // namespace fretting

#endif
