// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
//
// Section 4: stresses in the specimen (an elastic half-plane) under the worn flat contact:
// uniform pressure p0 on the contact, the shear q(x) of full slip (eqn 4) or partial slip
// (eqn 6: q = f p0 - q', q' from eqn 9) and an optional uniform bulk stress sigma_xx. Closed
// form; derivation in docs/section4.md.
//
// Which body receives what (docs/theory.md, "Signs and bodies"). The library's q (shear(),
// slip's eqn 15, every shear it returns) is the traction exerted ON THE PAD by the specimen,
// positive along +x. The specimen receives the opposite shear -q and the pressure +p (pushing
// into it). Every function of this header returns the stresses of the SPECIMEN under these
// tractions. For Q > 0 the specimen is dragged along -x: its tensile edge is the trailing edge
// xi = +1 (tensile_edge()).
//
// Frame. Lengths in units of a. xi = (x - e)/a pad-centred (contact [-1, 1], leading edge
// xi = -1), y = depth into the specimen / a, y >= 0. Tension positive. Boundary conditions at
// y = 0 (outward normal -y, traction components -sigma_xy, -sigma_yy):
//   sigma_yy = -p,  sigma_xy = +q  inside the contact,  0 outside.
//
// Method. For a traction T(s) along +x on the specimen (T = -q here) and the pressure p, with
// w = (xi - s) + i y (upper half of the w plane is the body), the Flamant kernels integrate to
// (P(w) = int p(s)/(w - s) ds, G(w) = int T(s)/(w - s) ds, P2 = -P', G2 = -G'):
//   pi sigma_xx = -2 Re G - y Im G2 + Im P - y Re P2
//   pi sigma_yy =           y Im G2 + Im P + y Re P2
//   pi sigma_xy =    Im G - y Re G2        + y Im P2
// A uniform load on [-1, 1] has P = log(w + 1) - log(w - 1), P2 = 2/(w^2 - 1). The stick-zone
// reduction q' of eqn (9) (positive problem, stick zone centred at xi = -eps, half-size alpha)
// has the Cauchy integral, with W = (xi + eps + i y)/alpha and zeta = W + sqrt(W - 1) sqrt(W + 1)
// (|zeta| > 1, the inverse Joukowski map),
//   int q'(s)/(w - s) ds / (f p0) = 2 [ log(1 + r1/zeta) - log(1 - r2/zeta) ],
// r1 = alpha/x-, r2 = alpha/x+; its boundary value -Im/pi on the stick zone is eqn (9) and its
// value on the real axis outside is the Hilbert transform of docs (slip, eqn 15).
//
// Surface direct stress (y = 0): sigma_xx = -p(xi) + (2/pi) PV int q(s)/(xi - s) ds + bulk.
// At the contact edges: the pressure gives a finite jump (sigma_xx = -p0 inside, 0 outside);
// the shear, which equals f p0 sign(Q) at both edges in full and partial slip, gives a
// logarithmic singularity sigma_xx ~ -(2 q_edge/pi) ln|xi - 1| at the trailing edge (tension
// -> +infinity for Q > 0) and +(2 q_edge/pi) ln|xi + 1| at the leading edge (compression), on
// both sides of each edge.
#ifndef FRETTING_SPECIMEN_STRESS_HPP
#define FRETTING_SPECIMEN_STRESS_HPP

#include <fretting/constants.hpp>
#include <fretting/detail/complex.hpp>
#include <fretting/detail/type_traits.hpp>
#include <fretting/edge.hpp>
#include <fretting/error.hpp>
#include <fretting/stick_zone.hpp>

#include <cmath>
#include <limits>
#include <type_traits>

namespace fretting {

/// In-plane stress components in the frame (x along the surface, y = depth). Tension positive.
template <class Real = double>
struct stress_state {
    Real xx;  ///< sigma_xx, along the surface
    Real yy;  ///< sigma_yy, normal to the surface
    Real xy;  ///< sigma_xy, in-plane shear
};

/// The specimen's uniform bulk stress sigma_xx in units of p0 (tension positive): the
/// push-pull load of the normalised Section-4 functions. A tag type: a plain number in its
/// place does not compile, so that an argument cannot be mistaken for a position.
///   fretting::specimen_stress(s, f, fretting::bulk_stress_over_p0<>{0.5}, xi, y)
template <class Real = double>
struct bulk_stress_over_p0 {
    Real value;  ///< sigma_xx / p0
};
template <class Real>
bulk_stress_over_p0(Real) -> bulk_stress_over_p0<Real>;

namespace detail {

/// What the stress closed forms need of a solved stick zone (the positive problem |Q|).
template <class Real>
struct stress_zone {
    Real tau;                         ///< Q/(fP), signed
    Real sign;                        ///< +1 for tau >= 0, -1 for tau < 0
    Real alpha;                       ///< b/a
    Real eps_pos;                     ///< eccentricity of the positive problem
    Real r1, r2;                      ///< alpha/x-, alpha/x+
    Real one_minus_r1, one_minus_r2;  ///< 1 - r1, 1 - r2 without cancellation
    Real gap_lower, gap_upper;  ///< 1 - eps_pos - alpha, 1 + eps_pos - alpha without cancellation
};
/// The one place where this header reads the stick zone. Near complete stick (r1, r2 -> 1,
/// alpha -> 1) and on the validity limit the rounded r and alpha lose the distances that matter
/// next to the edges; they are formed from t = |tau| and E = expm1(|gamma|) (stick_zone.hpp):
/// with r1^2, r2^2 = ((1 - t)/(1 + t)) exp(+-gamma), (1 + t)(1 - r^2) is
///   2t + (1 - t) E/(E + 1)   for the r of the far edge (the zone shifted away from it),
///   (E + 2)(t - L)           for the near one, L = E/(E + 2) (t - L exact near the limit),
/// and the gaps follow from x-+ = (1 + t)(1 -+ eps0) and the Joukowski relation
/// x + alpha^2/x = 2 (1 -+ eps_pos): 1 -+ eps_pos - alpha = x (1 - r)^2 / 2.
template <class Real>
stress_zone<Real> stress_zone_of(const stick_zone<Real>& s) {
    using access = detail::stick_zone_access;
    using std::abs;
    const Real one(1), two(2);
    stress_zone<Real> z{s.tau(),       access::sign(s),
                        s.alpha(),     access::eps_pos(s),
                        access::r1(s), access::r2(s),
                        one,           one,
                        one,           one};
    if (!(z.alpha > Real(0))) return z;  // full slip: no reduction
    const Real t = abs(z.tau);
    const gamma_exponential<Real> g = exponential_of(s.lambda());
    const bool positive = !(s.lambda() < Real(0));  // the zone shifted towards xi = -1
    const Real near = g.E_plus_2 * (t - g.L), far = two * t + (one - t) * (g.E / (g.E + one));
    const Real c1 = (positive ? near : far) / (one + t), c2 = (positive ? far : near) / (one + t);
    z.one_minus_r1 = c1 / (one + z.r1);
    z.one_minus_r2 = c2 / (one + z.r2);
    const Real x_minus = (one + t) * access::one_minus_eps0(s);
    const Real x_plus = (one + t) * access::one_plus_eps0(s);
    z.gap_lower = x_minus * z.one_minus_r1 * z.one_minus_r1 / two;
    z.gap_upper = x_plus * z.one_minus_r2 * z.one_minus_r2 / two;
    return z;
}

/// Assembles pi sigma from G, y G2 (the traction along +x on the specimen) and P, y P2 (pressure);
/// returns sigma. The products y G2, y P2 are passed formed (they stay bounded where G2, P2
/// overflow: at a denormal depth under a load discontinuity, y P2 -> a finite limit while P2 ~
/// 1/y).
template <class Real>
stress_state<Real> flamant_combine(const cplx<Real>& G, const cplx<Real>& yG2, const cplx<Real>& P,
                                   const cplx<Real>& yP2) {
    const Real ip = Real(1) / numbers::pi<Real>();
    stress_state<Real> s{};
    s.xx = ip * (-Real(2) * G.re - yG2.im + P.im - yP2.re);
    s.yy = ip * (yG2.im + P.im + yP2.re);
    s.xy = ip * (G.im - yG2.re + yP2.im);
    return s;
}

/// Cauchy integral L of a unit uniform load on [-1, 1] and y times its negative derivative,
/// at w = xi + i y:
///   L = log(w + 1) - log(w - 1)            (near the contact, |xi|, y <= 8)
///     = log1p(2/(w - 1))                   (far from it: no cancellation, L ~ 2/w)
///   y L2 = 2 y/(w^2 - 1) = [y/(w -+ 1)] [2/(w +- 1)]
/// with the factors ordered so that both are bounded (|y/(w -+ 1)| <= 1, |2/(w +- 1)| <= 2 on
/// the side of xi): nothing overflows at any finite (xi, y), also at a denormal depth under an
/// edge, where L ~ ln 2 - ln y + i pi/2 (the logarithmic singularity, finite for every
/// representable y > 0) and y L2 -> -i.
template <class Real>
void uniform_strip(const cplx<Real>& w, cplx<Real>& L, cplx<Real>& yL2) {
    using std::abs;
    const cplx<Real> one{Real(1), Real(0)};
    const cplx<Real> wm = w - one, wp = w + one;
    const Real near(8);
    if (abs(w.re) <= near && abs(w.im) <= near)
        L = clog(wp) - clog(wm);
    else
        L = clog1p(rdiv(Real(2), wm));
    if (w.im == Real(0)) {
        yL2 = cplx<Real>{Real(0), Real(0)};  // the surface: y L2 = 0 (|xi| != 1 there)
    } else if (w.re >= Real(0)) {
        yL2 = rdiv(w.im, wm) * rdiv(Real(2), wp);
    } else {
        yL2 = rdiv(Real(2), wm) * rdiv(w.im, wp);
    }
}

template <class Real>
void check_point(const char* fn, const Real& xi, const Real& y) {
    using std::abs;
    detail::require(detail::is_finite(xi), fn, "xi", xi, "a finite number",
                    "xi = (x - e)/a is the pad-centred coordinate");
    detail::require(detail::is_finite(y) && y >= Real(0), fn, "y", y, "0 <= y < infinity",
                    "y is the depth below the specimen surface, in units of a");
    detail::require(y > Real(0) || abs(xi) != Real(1), fn, "xi", xi,
                    "|xi| != 1 on the surface y = 0",
                    "the stresses are singular at the contact edges");
}

/// xs + alpha and xs - alpha (xs = xp + eps_pos): the signed distances of the point xp of the
/// positive problem from the lower and upper ends of the stick zone. Next to a contact edge they
/// are formed from the exact xp +- 1 (Sterbenz) and the zone's gaps (stress_zone_of), where the
/// rounded alpha and eps_pos would leave them an absolute error of eps (their whole size near
/// complete stick); elsewhere directly.
template <class Real>
void zone_end_distances(const stress_zone<Real>& z, const Real& xp, Real& d_minus, Real& d_plus) {
    using std::abs;
    const Real one(1), half = Real(1) / Real(2);
    const Real xs = xp + z.eps_pos;
    d_minus = abs(xp + one) <= half ? (xp + one) - z.gap_lower : xs + z.alpha;
    d_plus = abs(xp - one) <= half ? (xp - one) + z.gap_upper : xs - z.alpha;
}

/// sigma/(f p0) from a traction -q' on the specimen alone (the stick-zone reduction of the
/// positive problem, as a traction along +x; point (xp, y)).
/// Formed in the scaled variable w' = alpha W = (xp + eps) + i y so that no quotient by a small
/// alpha overflows: Z = alpha zeta = w' + sqrt(w' - alpha) sqrt(w' + alpha), 1/zeta = alpha/Z
/// (|1/zeta| < 1 in the body), and y C2 = (2 y / R) [r1/zeta/(1 + r1/zeta) + r2/zeta/(1 -
/// r2/zeta)] with R = alpha sqrt(W - 1) sqrt(W + 1), |y/R| <= 1. For |w'| near the overflow
/// threshold everything is scaled by sc = 1/4 first (Z ~ 2 w'), which the ratios do not see.
template <class Real>
stress_state<Real> stick_reduction_stress(const stress_zone<Real>& z, const Real& xp,
                                          const Real& y) {
    using std::abs;
    const Real xs = xp + z.eps_pos;
    const Real big = (std::numeric_limits<Real>::max)() / Real(16);
    const Real sc = (abs(xs) > big || y > big) ? Real(1) / Real(4) : Real(1);
    Real d_minus(0), d_plus(0);
    zone_end_distances(z, xp, d_minus, d_plus);
    const cplx<Real> ws{sc * xs, sc * y};
    const cplx<Real> sm = csqrt(cplx<Real>{sc * d_minus, sc * y});
    const cplx<Real> sp = csqrt(cplx<Real>{sc * d_plus, sc * y});
    const cplx<Real> R = sp * sm;                                      // sc alpha sqrt(W^2 - 1)
    const cplx<Real> Z = ws + R;                                       // sc alpha zeta
    const cplx<Real> iz = rdiv(z.alpha, Z) * cplx<Real>{sc, Real(0)};  // 1/zeta
    const cplx<Real> u1 = cplx<Real>{z.r1, Real(0)} * iz, u2 = cplx<Real>{z.r2, Real(0)} * iz;
    // 1 + u1 and 1 - u2 without cancellation where r -> 1 and zeta -> -+1 (next to the zone's
    // ends near complete stick or on the validity limit): with 2 Z = (sm + sp)^2,
    // 1 + 1/zeta = 2 sm/(sm + sp) and 1 - 1/zeta = 2 sp/(sm + sp) (no cancellation in the sum:
    // both roots lie in the closed first quadrant); for |u| < 1/2 directly (and the logs by
    // log1p: the far field, where they are small)
    const cplx<Real> two{Real(2), Real(0)}, one{Real(1), Real(0)};
    const Real half_u = Real(1) / Real(2);
    const bool small1 = cabs(u1) < half_u, small2 = cabs(u2) < half_u;
    const cplx<Real> ssum = sm + sp;
    const cplx<Real> p1 = small1 ? one + u1
                                 : cplx<Real>{z.one_minus_r1, Real(0)} +
                                       cplx<Real>{z.r1, Real(0)} * (two * (sm / ssum));
    const cplx<Real> m2 = small2 ? one - u2
                                 : cplx<Real>{z.one_minus_r2, Real(0)} +
                                       cplx<Real>{z.r2, Real(0)} * (two * (sp / ssum));
    // C(w) = int q'(s)/(w - s) ds / (f p0); y C2 = -y C'(w)
    const cplx<Real> C = two * ((small1 ? clog1p(u1) : clog(p1)) -
                                (small2 ? clog1p(cplx<Real>{-u2.re, -u2.im}) : clog(m2)));
    cplx<Real> yC2{Real(0), Real(0)};
    if (y > Real(0)) yC2 = rdiv(y, R) * cplx<Real>{Real(2) * sc, Real(0)} * (u1 / p1 + u2 / m2);
    const cplx<Real> zero{Real(0), Real(0)};
    const stress_state<Real> st = flamant_combine(C, yC2, zero, zero);
    return {-st.xx, -st.yy, -st.xy};  // the traction (on the specimen) is -q'
}

}  // namespace detail

/// sigma/p0 in the specimen due to the uniform pressure p0 on the contact |xi| <= 1 alone.
/// y >= 0 is the depth / a; at y = 0 the points xi = +-1 are refused (singular).
/// Closed form: pi sigma_xx = Im L - y Re L2, pi sigma_yy = Im L + y Re L2, pi sigma_xy = y Im L2,
/// L = log((w + 1)/(w - 1)), L2 = 2/(w^2 - 1), w = xi + i y.
template <class Real>
stress_state<Real> specimen_stress_pressure(Real xi, detail::identity_t<Real> y) {
    static_assert(!std::is_integral<Real>::value,
                  "fretting::specimen_stress_pressure: pass a floating-point xi (e.g. 0.0)");
    detail::check_point("fretting::specimen_stress_pressure", xi, y);
    const detail::cplx<Real> w{xi, y}, zero{Real(0), Real(0)};
    detail::cplx<Real> L{}, yL2{};
    detail::uniform_strip(w, L, yL2);
    return detail::flamant_combine(zero, zero, L, yL2);
}

/// sigma/q in the specimen for the uniform shear q on the contact |xi| <= 1 alone (full slip,
/// eqn 4, q = +-f p0), q the traction on the PAD: the specimen receives -q. Multiply by q.
/// pi sigma_xx = 2 Re L + y Im L2, pi sigma_yy = -y Im L2, pi sigma_xy = -Im L + y Re L2;
/// on the surface sigma_xy = +1 inside the contact.
template <class Real>
stress_state<Real> specimen_stress_uniform_shear(Real xi, detail::identity_t<Real> y) {
    static_assert(!std::is_integral<Real>::value,
                  "fretting::specimen_stress_uniform_shear: pass a floating-point xi (e.g. 0.0)");
    detail::check_point("fretting::specimen_stress_uniform_shear", xi, y);
    const detail::cplx<Real> w{xi, y}, zero{Real(0), Real(0)};
    detail::cplx<Real> L{}, yL2{};
    detail::uniform_strip(w, L, yL2);
    const stress_state<Real> t = detail::flamant_combine(L, yL2, zero, zero);  // traction +1
    return {-t.xx, -t.yy, -t.xy};  // the specimen's traction is -q
}

namespace detail {
/// sigma/(f p0) of the specimen under -q (positive problem mirrored for Q < 0).
template <class Real>
stress_state<Real> shear_stress(const stress_zone<Real>& z, const Real& xi, const Real& y) {
    // no load (tau = 0, complete stick without a tangential force): q = 0, no stress (the
    // uniform part and the reduction would cancel to rounding noise)
    if (z.tau == Real(0)) return {Real(0), Real(0), Real(0)};
    const Real xp = z.sign * xi;  // positive problem
    const cplx<Real> w{xp, y}, zero{Real(0), Real(0)};
    cplx<Real> L{}, yL2{};
    uniform_strip(w, L, yL2);
    stress_state<Real> st = flamant_combine(L, yL2, zero, zero);  // traction f p0 along +x
    if (z.alpha > Real(0)) {
        const stress_state<Real> r = stick_reduction_stress(z, xp, y);  // traction -q'
        st.xx += r.xx;
        st.yy += r.yy;
        st.xy += r.xy;
    }
    // st is the field of the traction q_pos (the positive problem's shear) on the specimen.
    // The specimen receives -q: for Q > 0 that is -q_pos(xi), the field -st. For Q < 0,
    // q(xi) = -q_pos(-xi), so the specimen receives q_pos(-xi) along +x, which is minus the
    // mirror image of q_pos (a tangential traction reverses under x -> -x): sigma_xx and
    // sigma_yy are -st at -xi, sigma_xy is +st at -xi. Both: {-xx, -yy, -sign xy} at xp.
    return {-st.xx, -st.yy, -z.sign * st.xy};
}
}  // namespace detail

/// sigma/(f p0) in the specimen due to the contact shear of the solved stick zone: q = f p0
/// q-hat on the pad (full slip: uniform f p0 sign(Q); partial slip: f p0 sign(Q) minus the
/// reduction q' of eqn (9) in the stick zone), so the specimen receives -q. A negative Q is
/// the mirror image xi -> -xi of the positive problem (sigma_xy changes sign under the mirror,
/// sigma_xx and sigma_yy do not).
template <class Real>
stress_state<Real> specimen_stress_shear(const stick_zone<Real>& s, detail::identity_t<Real> xi,
                                         detail::identity_t<Real> y) {
    detail::check_point("fretting::specimen_stress_shear", xi, y);
    return detail::shear_stress(detail::stress_zone_of(s), xi, y);
}

namespace detail {
/// specimen_stress, with the refusals named for `fn`.
template <class Real>
stress_state<Real> specimen_stress_total(const char* fn, const stick_zone<Real>& s, const Real& f,
                                         const Real& bulk_stress, const Real& xi, const Real& y) {
    require(is_finite(f) && f > Real(0), fn, "f", f, "0 < f < infinity",
            "f is the coefficient of friction");
    require_finite(fn, "bulk_stress", bulk_stress);
    check_point(fn, xi, y);
    const cplx<Real> w{xi, y}, zero{Real(0), Real(0)};
    cplx<Real> L{}, yL2{};
    uniform_strip(w, L, yL2);
    const stress_state<Real> p = flamant_combine(zero, zero, L, yL2);
    const stress_state<Real> q = shear_stress(stress_zone_of(s), xi, y);
    const stress_state<Real> fq{f * q.xx, f * q.yy, f * q.xy};
    const stress_state<Real> out{p.xx + fq.xx + bulk_stress, p.yy + fq.yy, p.xy + fq.xy};
    // Every part is finite for accepted input (|ln y| <= 745 at the edges); only the products
    // with a huge f and the sum with a huge bulk_stress can overflow.
    if (!(is_finite(fq.xx) && is_finite(fq.yy) && is_finite(fq.xy) && is_finite(out.yy) &&
          is_finite(out.xy)))
        throw_input_error(fn, "f", f, "|f sigma_shear/(f p0)| < infinity in this precision",
                          "the combination of f with the shear stress at (xi, y) overflows");
    if (!is_finite(out.xx))
        throw_input_error(fn, "bulk_stress", bulk_stress,
                          "|sigma_xx/p0| < infinity in this precision",
                          "the combination of bulk_stress with the contact stress overflows "
                          "sigma_xx");
    return out;
}

/// tensile_edge, with the refusal named for `fn`.
template <class Real>
contact_edge tensile_edge_of(const char* fn, const stick_zone<Real>& s) {
    const Real tau = stress_zone_of(s).tau;
    require(tau != Real(0), fn, "tau", tau, "tau != 0",
            "without a tangential force neither edge of the specimen is the tensile one");
    return tau > Real(0) ? contact_edge::trailing : contact_edge::leading;
}
}  // namespace detail

/// sigma/p0 in the specimen: uniform pressure p0, the specimen's shear -q (q = f p0 q-hat the
/// shear on the pad of the stick zone `s`, friction coefficient f > 0). xi pad-centred, y >= 0
/// the depth (units of a). Finite at every accepted point (under an edge at a denormal depth the
/// log singularity is still finite); refused (input_error naming f) only when f times the shear
/// stress overflows.
template <class Real>
stress_state<Real> specimen_stress(const stick_zone<Real>& s, detail::identity_t<Real> f,
                                   detail::identity_t<Real> xi, detail::identity_t<Real> y) {
    return detail::specimen_stress_total("fretting::specimen_stress", s, f, Real(0), xi, y);
}

/// As above plus a uniform bulk stress sigma_xx = bulk_stress.value p0 of the specimen (tension
/// positive; the push-pull load: pass the matching bulk_term eps2/(f p0 A) to solve_stick_zone,
/// eqn 10a modified). The far field decays to bulk_stress in sigma_xx. Refused (input_error
/// naming bulk_stress) when the sum with bulk_stress overflows.
template <class Real>
stress_state<Real> specimen_stress(const stick_zone<Real>& s, detail::identity_t<Real> f,
                                   bulk_stress_over_p0<detail::identity_t<Real>> bulk_stress,
                                   detail::identity_t<Real> xi, detail::identity_t<Real> y) {
    return detail::specimen_stress_total("fretting::specimen_stress", s, f, bulk_stress.value, xi,
                                         y);
}

/// Surface direct stress sigma_xx(xi, 0)/p0 of the specimen (|xi| != 1):
/// -p(xi)/p0 + (2 f/pi) PV int q-hat(s)/(xi - s) ds. Logarithmically singular at the contact
/// edges: tension at the tensile edge, compression at the other (see the header comment).
template <class Real>
Real surface_stress_xx(const stick_zone<Real>& s, detail::identity_t<Real> f,
                       detail::identity_t<Real> xi) {
    constexpr const char* fn = "fretting::surface_stress_xx";
    return detail::specimen_stress_total(fn, s, f, Real(0), xi, Real(0)).xx;
}

/// As above plus the bulk stress: ... + bulk_stress.
template <class Real>
Real surface_stress_xx(const stick_zone<Real>& s, detail::identity_t<Real> f,
                       bulk_stress_over_p0<detail::identity_t<Real>> bulk_stress,
                       detail::identity_t<Real> xi) {
    constexpr const char* fn = "fretting::surface_stress_xx";
    return detail::specimen_stress_total(fn, s, f, bulk_stress.value, xi, Real(0)).xx;
}

/// The specimen's tensile edge: where its surface stress sigma_xx from the shear -q is
/// tensile (logarithmically singular, +infinity), the edge the specimen is pulled away from.
/// contact_edge::trailing (xi = +1) for Q > 0, contact_edge::leading (xi = -1) for Q < 0.
/// Throws input_error naming tau at tau = 0 (no tangential force: no tensile edge).
template <class Real>
contact_edge tensile_edge(const stick_zone<Real>& s) {
    return detail::tensile_edge_of("fretting::tensile_edge", s);
}

}  // namespace fretting

#endif
