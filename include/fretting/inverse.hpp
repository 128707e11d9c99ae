// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
//
// Inverse problems on the closed forms, standard library only (a safeguarded bracketing root
// finder, detail/bracket.hpp):
//   - the friction coefficient f from the loads P, Q (per unit length), the materials (A, beta),
//     the half-width a and a measured tip-to-tip edge-slip amplitude g(-a) + g(+a) (m);
//   - f from a measured stick-zone width 2b (m);
//   - the tangential force Q that gives a wanted stick-zone width (explicit, no root needed);
//   - the attainable ranges of the measurements.
// The same functions with GSL's Brent solver (fretting::gsl, gsl/inverse.hpp) are the
// independent check (tests/gsl/test_inverse.cpp).
//
// With k = |Q|/P, p0 = P/(2a), beta_e = beta + eps2/(p0 A) (bulk strain eps2 of the specimen):
// tau = k/f, gamma = pi beta_e / f, and (slip.hpp, docs/slip.md)
//   amplitude(f) = A p0 a (2/pi) f [2 ln cosh(gamma/2) + (1 + tau) ln(1 + tau)
//                                   + (1 - tau) ln(1 - tau)],
//   alpha(f)     = sqrt(1 - tau^2) / cosh(gamma/2).
// Uniqueness (docs/slip.md, "Inverse problems"): with y = 1/f, amplitude = A p0 a (2/pi) h(y)/y,
// h(y) = 2 ln cosh(pi beta_e y/2) + psi(k y), psi(x) = (1+x) ln(1+x) + (1-x) ln(1-x); h is
// strictly convex with h(0) = h'(0) = 0, so h(y)/y is strictly increasing: the amplitude strictly
// decreases with f. alpha strictly increases with f (both factors do). Hence each measurement
// inside the attainable range has exactly one f. The range of f is [k, f_max]: f = k is full
// slip; f_max = infinity when k >= pi |beta_e| / 2, otherwise the largest f that classify_load
// accepts, the root of f tanh(pi |beta_e|/(2f)) = k (the stick zone reaches a contact edge).
#ifndef FRETTING_INVERSE_HPP
#define FRETTING_INVERSE_HPP

#include <fretting/detail/bracket.hpp>
#include <fretting/detail/scaled_product.hpp>
#include <fretting/detail/type_traits.hpp>
#include <fretting/error.hpp>
#include <fretting/materials.hpp>
#include <fretting/slip.hpp>
#include <fretting/stick_zone.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace fretting {

/// The known data of an inverse problem, in the order of contact::from_constants without the
/// friction coefficient (the unknown of the friction problems).
template <class Real = double>
struct contact_loads {
    Real A;                ///< compliance, 1/Pa (eqn 2a), 0 < A < infinity
    Real beta;             ///< Dundurs' beta (eqn 2b), -1 < beta < 1
    Real P;                ///< normal force per unit length, N/m, P > 0
    Real Q;                ///< tangential force per unit length, N/m, signed, Q != 0 (not read
                           ///< by tangential_force_for_stick_width: there Q is the unknown)
    Real a;                ///< half-width, m, a > 0
    Real bulk_strain = 0;  ///< eps2 of the specimen parallel to the surface
};

/// What a measurement can be for given loads and materials: friction coefficients
/// f_min = |Q|/P (full slip) to f_max (infinite when the model holds for every f >= f_min), and
/// the attainable values [lower, upper] of the measured quantity (lower is not attained when
/// f_max is infinite).
template <class Real = double>
struct attainable_range {
    Real f_min;  ///< |Q|/P: full slip
    Real f_max;  ///< the largest f the model accepts (infinity when unbounded)
    Real lower;  ///< smallest attainable value of the measurement (not attained for f_max = inf)
    Real upper;  ///< largest attainable value of the measurement
};

namespace detail {

template <class Real>
struct inverse_setup {
    contact_loads<Real> in;
    Real k;       // |Q|/P
    Real beta_e;  // beta + eps2/(p0 A) = beta + 2 a eps2/(P A)
    Real f_max;   // +inf when unbounded
};

/// The load of the contact at friction coefficient f, formed as contact forms it.
template <class Real>
load_check<Real> load_at(const contact_loads<Real>& l, const Real& f, Real& tau, Real& bulk_term,
                         gamma_exponential<Real>& g) {
    using std::abs;
    tau = force_ratio(abs(l.Q), f, l.P);
    bulk_term = l.bulk_strain == Real(0)
                    ? Real(0)
                    : scaled_product({l.bulk_strain, l.a, Real(2)}, {f, l.P, l.A});
    return classify(tau, l.beta / f, bulk_term, g);
}

template <class Real>
bool valid_at(const contact_loads<Real>& l, const Real& f) {
    Real tau, bulk;
    gamma_exponential<Real> g;
    return load_at(l, f, tau, bulk, g).ok();
}

/// tanh(c y) as the stick zone forms it (E/(E + 2), E = expm1(2 c y)).
template <class Real>
Real gamma_exponential_tanh(const Real& c, const Real& y) {
    using std::expm1;
    const Real E = expm1(Real(2) * c * y);
    return E / (E + Real(2));
}

/// Divides y by 1000 until pred(y) holds, as far as 1/y stays finite (the search for one end of
/// a bracket in y = 1/f over the whole range of the type); returns whether pred(y) holds. hi
/// becomes the last y at which pred failed (the other end of a bracket no wider than a factor
/// 1000, which the root finder resolves in its iterations; it keeps its value if pred(y) holds
/// at once).
template <class Real, class Pred>
bool shrink_until(Real& y, Real& hi, Pred&& pred) {
    while (!pred(y)) {
        const Real next = y / Real(1000);
        if (!(next > Real(0)) || !is_finite(Real(1) / next)) return false;
        hi = y;
        y = next;
    }
    return true;
}

/// Validates the loads (need_Q: the friction problems need Q != 0) and finds f_max with the
/// given bracketing solver solve(h, lo, hi) -> the root of h in [lo, hi] (y = 1/f).
template <class Real, class Solve>
inverse_setup<Real> make_inverse_setup(const char* fn, const contact_loads<Real>& l, bool need_Q,
                                       Solve&& solve) {
    using std::abs;
    require(is_finite(l.A) && l.A > Real(0), fn, "A", l.A, "0 < A < infinity (1/Pa)",
            "compliance, eqn (2a)");
    check_beta(fn, l.beta);
    require(is_finite(l.P) && l.P > Real(0), fn, "P", l.P, "0 < P < infinity (N/m)",
            "normal force per unit length");
    if (need_Q)
        require(is_finite(l.Q) && l.Q != Real(0), fn, "Q", l.Q, "Q != 0, finite (N/m)",
                "the inverse problems need a tangential force");
    require(is_finite(l.a) && l.a > Real(0), fn, "a", l.a, "0 < a < infinity (m)",
            "contact half-width");
    {
        // the pressure as the contact forms it (a contact outside the precision has no f)
        const Real p0 = l.P / (Real(2) * l.a);
        require(is_finite(p0) && p0 > Real(0), fn, "a", l.a,
                "0 < P/(2a) < infinity in this precision", "the pressure p0 = P/(2a)");
    }
    require_finite(fn, "bulk_strain", l.bulk_strain);
    inverse_setup<Real> s{l, abs(l.Q) / l.P, Real(0), std::numeric_limits<Real>::infinity()};
    const Real term = l.bulk_strain == Real(0)
                          ? Real(0)
                          : scaled_product({l.bulk_strain, l.a, Real(2)}, {l.P, l.A});
    s.beta_e = l.beta + term;
    require(is_finite(s.beta_e), fn, "bulk_strain", l.bulk_strain,
            "|beta + 2 a eps2/(P A)| < infinity in this precision",
            "the effective dissimilarity of the modified eqn (10a)");
    if (!need_Q) return s;
    require(is_finite(s.k), fn, "Q", l.Q, "|Q|/P < infinity in this precision");
    // the searches run in y = 1/f from y = P/|Q|: a subnormal |Q|/P (without its full precision,
    // and with 1/f at the overflow threshold) is outside what they resolve
    require(s.k >= std::numeric_limits<Real>::min(), fn, "Q", l.Q,
            "|Q|/P >= the smallest normal number in this precision",
            "the full-slip friction coefficient |Q|/P must be a normal number");
    // f_min = |Q|/P, rounded up to the first f at which the contact's |Q| <= f P holds
    for (int i = 0; i < 8 && force_ratio(abs(l.Q), s.k, l.P) > Real(1); ++i) {
        using std::nextafter;
        s.k = nextafter(s.k, std::numeric_limits<Real>::infinity());
    }
    {
        // full slip at f_min must be a load of the model in this precision
        Real tau, bulk;
        gamma_exponential<Real> g;
        const load_check<Real> c = load_at(l, s.k, tau, bulk, g);
        if (c.status == load_status::lambda_too_large || c.status == load_status::lambda_not_finite)
            throw input_error(fn, "Q", format_value(l.Q),
                              "|Q|/P large enough that tanh(pi |beta + 2 a eps2/(P A)| P/(2 |Q|)) "
                              "< 1 in this precision (beta + 2 a eps2/(P A) = " +
                                  format_value(s.beta_e) + ")",
                              "at f = |Q|/P (full slip) the stick point would lie on a contact "
                              "edge: the attainable range of f is below the resolution of the "
                              "type");
    }
    const Real c = numbers::pi<Real>() * abs(s.beta_e) / Real(2);
    if (!(s.k < c)) return s;  // valid for every f >= k
    // f tanh(c/f) = k, in y = 1/f: tanh(c y)/y - k is decreasing, c - k > 0 as y -> 0 and
    // k (tanh(c/k) - 1) <= 0 at y = 1/k (full slip).
    const auto h = [&](const Real& y) { return gamma_exponential_tanh(c, y) / y - s.k; };
    Real y_hi = Real(1) / s.k;
    Real y_lo = y_hi / Real(1000);
    // h > 0 at every y where the stick zone at f = 1/y reaches an edge; none in this precision:
    // every representable f is valid
    if (!shrink_until(y_lo, y_hi, [&](const Real& y) { return h(y) > Real(0); })) return s;
    Real f_max = Real(1) / solve(h, y_lo, y_hi);  // the side with tau >= the validity limit
    // the exact rule of the contact: the largest f (ulp by ulp) that classify_load accepts, from
    // the root (within the solver's tolerance of it) down while refused, then up while the next
    // one is accepted
    using std::nextafter;
    const Real up = std::numeric_limits<Real>::infinity();
    for (int i = 0; i < 4096 && !valid_at(l, f_max); ++i) f_max = nextafter(f_max, Real(0));
    for (int i = 0; i < 4096 && valid_at(l, nextafter(f_max, up)); ++i)
        f_max = nextafter(f_max, up);
    // tau = |Q|/(f P) moves in steps where Q and P are subnormal: from one f to the next it can
    // pass from above 1 (the pad slides) to below the validity limit, so that no f is a load of
    // the model
    if (!(f_max >= s.k && valid_at(l, f_max)))
        throw input_error(fn, "Q", format_value(l.Q),
                          "a friction coefficient f with f P validity_limit <= |Q| <= f P in this "
                          "precision (P = " +
                              format_value(l.P) + ")",
                          "the rounding of tau = |Q|/(f P) leaves no f inside the model: the "
                          "attainable range is empty");
    s.f_max = f_max;
    return s;
}

/// The stick zone at friction coefficient f in [k, f_max]. A load the rules refuse only by the
/// rounding of the validity limit (inside the attainable range) is taken on the limit; one
/// refused by the rounding of tanh(pi |lambda|/2) to 1 at the nearest beta/f accepted.
template <class Real>
stick_zone<Real> zone_at(const inverse_setup<Real>& s, const Real& f) {
    using std::abs;
    using std::nextafter;
    Real tau, bulk;
    gamma_exponential<Real> g;
    load_check<Real> c = load_at(s.in, f, tau, bulk, g);
    // tanh(pi |lambda|/2) = E/(E + 2) may round to 1 at an f of the range (or an ulp outside
    // it, where the solver looks) although it does not at the range's ends: the rounding is not
    // monotone in f. The zone is then the one of the nearest beta/f towards 0 that rounds below.
    Real b = s.in.beta / f;
    for (int i = 0; i < 64 && c.status == load_status::lambda_too_large; ++i) {
        b = nextafter(b, Real(0));
        c = classify(tau, b, bulk, g);
    }
    if (c.ok()) return stick_zone_access::solve(tau, c.lambda, g);
    if (c.status == load_status::pad_slides) return solve_stick_zone(Real(1), b, bulk);
    return solve_stick_zone(c.validity_limit, b, bulk);
}

/// Tip-to-tip edge-slip amplitude (m) at f: (A f P/2) g(-1) + (A f P/2) g(+1), formed as
/// contact::edge_slip() forms the two edge slips where the unit A f P/2 is representable.
template <class Real>
Real amplitude_at(const inverse_setup<Real>& s, const Real& f) {
    const stick_zone<Real> z = zone_at(s, f);
    const edge_slips<Real> e = edge_slip(z);  // tau >= 0: the positive problem
    // each term as one scaled product (the same bits as unit * g where nothing overflows): at a
    // large f of an unbounded range the unit A f P/2 alone may overflow while its product with
    // the edge slip (~ 1/f^2) does not
    const Real half = Real(1) / Real(2);
    return scaled_product({s.in.A, f, s.in.P, half, e.leading}) +
           scaled_product({s.in.A, f, s.in.P, half, e.trailing});
}

template <class Real>
Real alpha_at(const inverse_setup<Real>& s, const Real& f) {
    return zone_at(s, f).alpha();
}

template <class Real>
std::string range_text(const char* what, const Real& lo, bool lo_open, const Real& hi,
                       const char* unit) {
    return format_value(lo) + (lo_open ? " < " : " <= ") + what + " <= " + format_value(hi) + " " +
           unit;
}

/// The largest attainable amplitude (m), at full slip f = f_min: refused (input_error naming
/// `fn` and the combination A, Q) when it is not representable, so that no amplitude function
/// returns an infinity or a full-slip amplitude of 0.
template <class Real>
Real full_slip_amplitude_at_f_min(const char* fn, const inverse_setup<Real>& s) {
    const Real upper = amplitude_at(s, s.k);
    if (!(is_finite(upper) && upper > Real(0)))
        throw input_error(fn, "A, Q", format_value(s.in.A) + ", " + format_value(s.in.Q),
                          "0 < (A |Q|/2) (g(-1) + g(+1)) at f = |Q|/P < infinity in this "
                          "precision",
                          upper > Real(0)
                              ? "the combination overflows the full-slip edge-slip amplitude (m)"
                              : "the combination underflows the full-slip edge-slip amplitude "
                                "(m) to 0");
    return upper;
}

/// f = 1/y from the solver's y in [1/f_max, 1/k], kept in [k, f_max]: 1/(1/f) may round an ulp
/// outside.
template <class Real>
Real friction_in_range(const inverse_setup<Real>& s, const Real& f) {
    return f < s.k ? s.k : (f > s.f_max ? s.f_max : f);
}

/// friction_from_slip_amplitude with a given solver (the core's and the GSL one share this).
template <class Real, class Solve>
Real friction_from_amplitude(const char* fn, const inverse_setup<Real>& s, const Real& amplitude,
                             Solve&& solve) {
    require_finite(fn, "amplitude", amplitude);
    using std::isinf;
    const bool unbounded = isinf(s.f_max);
    const Real upper = full_slip_amplitude_at_f_min(fn, s);
    const Real lower = unbounded ? Real(0) : amplitude_at(s, s.f_max);
    const bool ok = amplitude <= upper && (unbounded ? amplitude > lower : amplitude >= lower);
    if (!ok) {
        const std::string range = range_text("amplitude", lower, unbounded, upper, "m");
        const char* meaning =
            amplitude > upper
                ? "larger than the full-slip amplitude at f = |Q|/P: the contact slides (gross "
                  "slip), f <= |Q|/P cannot be found from the slip"
                : "smaller than any friction coefficient gives within the model: the stick zone "
                  "would reach a contact edge";
        throw_input_error(fn, "amplitude", amplitude, range.c_str(), meaning);
    }
    if (amplitude == upper) return s.k;
    if (!unbounded && amplitude == lower) return s.f_max;
    // Increasing in y = 1/f on [1/f_max, 1/k].
    const auto F = [&](const Real& y) { return amplitude_at(s, Real(1) / y) - amplitude; };
    Real lo = unbounded ? Real(1) / (Real(1000) * s.k) : Real(1) / s.f_max;
    const Real y_k = Real(1) / s.k;
    Real hi = y_k;  // (the search of an unbounded range moves it: the last y it passed)
    if (unbounded && !shrink_until(lo, hi, [&](const Real& y) { return F(y) < Real(0); }))
        throw_input_error(fn, "amplitude", amplitude,
                          "amplitude >= its value at the largest f in this precision",
                          "the friction coefficient that gives so small an amplitude is not "
                          "representable");
    // the ends as the solver sees them (1/(1/f) may be an ulp off f): an amplitude within the
    // rounding of an end's has that end as its root
    if (!(F(hi) > Real(0))) return hi == y_k ? s.k : friction_in_range(s, Real(1) / hi);
    if (!(F(lo) < Real(0))) return unbounded ? friction_in_range(s, Real(1) / lo) : s.f_max;
    return friction_in_range(s, Real(1) / solve(F, lo, hi));
}

/// friction_from_stick_width with a given solver.
template <class Real, class Solve>
Real friction_from_width(const char* fn, const inverse_setup<Real>& s, const Real& width,
                         Solve&& solve) {
    require_finite(fn, "width", width);
    using std::isinf;
    const bool unbounded = isinf(s.f_max);
    const Real amax = unbounded ? Real(1) : alpha_at(s, s.f_max);
    // the widest zone as stick_width_range gives it (2a alpha(f_max) is accepted although
    // width/(2a) may round above alpha(f_max))
    const Real two_a = Real(2) * s.in.a;
    const Real widest = two_a * amax;
    const bool ok = width >= Real(0) && (unbounded ? width < widest : width <= widest);
    if (!ok) {
        const std::string range = format_value(Real(0)) + " <= width " +
                                  (unbounded ? "< " : "<= ") + format_value(widest) + " m";
        const char* meaning =
            width < Real(0) ? "a width is not negative"
                            : (unbounded ? "the stick zone cannot fill the contact (complete stick "
                                           "needs f -> infinity)"
                                         : "no friction coefficient gives so wide a stick zone "
                                           "within the model: it would reach a contact edge");
        throw_input_error(fn, "width", width, range.c_str(), meaning);
    }
    if (!unbounded && width == widest) return s.f_max;
    Real alpha = width / two_a;
    if (alpha > amax) alpha = amax;
    // f_min = |Q|/P is rounded up to the first f of the contact, where alpha is 0 or of the
    // order of sqrt(eps): every width up to that zone has its root within the rounding of f_min
    if (alpha <= alpha_at(s, s.k)) return s.k;
    if (!unbounded && alpha == amax) return s.f_max;
    // alpha decreases in y = 1/f.
    const auto F = [&](const Real& y) { return alpha_at(s, Real(1) / y) - alpha; };
    Real lo = unbounded ? Real(1) / (Real(1000) * s.k) : Real(1) / s.f_max;
    const Real y_k = Real(1) / s.k;
    Real hi = y_k;  // (the search of an unbounded range moves it: the last y it passed)
    if (unbounded && !shrink_until(lo, hi, [&](const Real& y) { return F(y) > Real(0); }))
        throw_input_error(fn, "width", width,
                          "width <= its value at the largest f in this precision",
                          "the friction coefficient that gives so wide a stick zone is not "
                          "representable");
    // the ends as the solver sees them: 1/(1/f) may be an ulp off f, where alpha is steep (next
    // to f_min, and next to a finite f_max where the zone reaches an edge); a width within the
    // rounding of an end's zone has that end as its root (an end of the search of an unbounded
    // range may be the root itself)
    if (!(F(hi) < Real(0))) return hi == y_k ? s.k : friction_in_range(s, Real(1) / hi);
    if (!(F(lo) > Real(0))) return unbounded ? friction_in_range(s, Real(1) / lo) : s.f_max;
    return friction_in_range(s, Real(1) / solve(F, lo, hi));
}

/// The core's solver: Brent on [lo, hi] to a few ulps of y, the midpoint of the final bracket
/// (the callers give it a sign change: they return the ends themselves otherwise).
struct bracket_solver {
    template <class F, class Real>
    Real operator()(F&& f, const Real& lo, const Real& hi) const {
        const bracket_result<Real> r = bracket_root<Real>(
            f, lo, hi, Real(0), Real(4) * std::numeric_limits<Real>::epsilon(), 400);
        // (not converged: no sign change, a NaN or max_iter; the best end, never the midpoint
        // of a bracket that holds no root)
        return r.converged ? (r.lower + r.upper) / Real(2) : r.root;
    }
};

}  // namespace detail

/// Tip-to-tip edge-slip amplitude g(-a) + g(+a) (m) at friction coefficient f (closed form),
/// for |Q|/P <= f <= f_max.
template <class Real>
Real edge_slip_amplitude(const contact_loads<Real>& loads, detail::identity_t<Real> f) {
    constexpr const char* fn = "fretting::edge_slip_amplitude";
    const auto s = detail::make_inverse_setup(fn, loads, true, detail::bracket_solver{});
    detail::require(detail::is_finite(f) && f >= s.k && f <= s.f_max, fn, "f", f,
                    "|Q|/P <= f <= f_max (the model's validity limit)");
    (void)detail::full_slip_amplitude_at_f_min(fn, s);  // the largest amplitude is finite
    return detail::amplitude_at(s, f);
}

/// Range of f and of the attainable edge-slip amplitudes (m).
template <class Real>
attainable_range<Real> slip_amplitude_range(const contact_loads<Real>& loads) {
    constexpr const char* fn = "fretting::slip_amplitude_range";
    const auto s = detail::make_inverse_setup(fn, loads, true, detail::bracket_solver{});
    using std::isinf;
    const Real upper = detail::full_slip_amplitude_at_f_min(fn, s);
    const Real lower = isinf(s.f_max) ? Real(0) : detail::amplitude_at(s, s.f_max);
    return {s.k, s.f_max, lower, upper};
}

/// Friction coefficient f from a measured tip-to-tip edge-slip amplitude (m): the unique root of
/// amplitude(f) = measured in [|Q|/P, f_max]. Throws input_error outside the attainable range
/// (the message gives it): above it the contact is in gross slip (f <= |Q|/P, undetermined);
/// below it (f_max finite) no f keeps the stick zone inside the contact.
template <class Real>
Real friction_from_slip_amplitude(const contact_loads<Real>& loads,
                                  detail::identity_t<Real> amplitude) {
    constexpr const char* fn = "fretting::friction_from_slip_amplitude";
    const auto s = detail::make_inverse_setup(fn, loads, true, detail::bracket_solver{});
    return detail::friction_from_amplitude(fn, s, amplitude, detail::bracket_solver{});
}

/// Range of f and of the attainable stick-zone widths 2b (m).
template <class Real>
attainable_range<Real> stick_width_range(const contact_loads<Real>& loads) {
    const auto s = detail::make_inverse_setup("fretting::stick_width_range", loads, true,
                                              detail::bracket_solver{});
    using std::isinf;
    const Real two_a = Real(2) * loads.a;
    const Real upper = isinf(s.f_max) ? two_a : two_a * detail::alpha_at(s, s.f_max);
    return {s.k, s.f_max, Real(0), upper};
}

/// Friction coefficient f from a measured stick-zone width 2b (m): the unique root of
/// 2 a alpha(f) = width in [|Q|/P, f_max] (width 0 gives f = |Q|/P, full slip, as does every
/// width up to the zone at f = |Q|/P rounded up to the precision, a few sqrt(eps) a). Throws
/// input_error outside the attainable range (given in the message).
template <class Real>
Real friction_from_stick_width(const contact_loads<Real>& loads, detail::identity_t<Real> width) {
    constexpr const char* fn = "fretting::friction_from_stick_width";
    const auto s = detail::make_inverse_setup(fn, loads, true, detail::bracket_solver{});
    return detail::friction_from_width(fn, s, width, detail::bracket_solver{});
}

namespace detail {
template <class Real>
Real tangential_force_for_width(const char* fn, const contact_loads<Real>& loads, const Real& f,
                                const Real& width) {
    const auto s = make_inverse_setup(fn, loads, false, bracket_solver{});
    require(is_finite(f) && f > Real(0), fn, "f", f, "0 < f < infinity", "friction coefficient");
    require_finite(fn, "width", width);
    using std::cosh;
    using std::sqrt;
    const Real c = cosh(numbers::pi<Real>() * s.beta_e / (Real(2) * f));
    const Real amax = Real(1) / (c * c);
    Real alpha = width / (Real(2) * loads.a);
    // a few ulps of slack at the widest zone (2a/c^2 as the caller may round it)
    const Real slack = Real(1) + Real(4) * std::numeric_limits<Real>::epsilon();
    if (!(alpha >= Real(0) && alpha <= amax * slack)) {
        const std::string range = "0 <= width <= " + format_value(Real(2) * loads.a * amax) + " m";
        throw_input_error(fn, "width", width, range.c_str(),
                          alpha < Real(0)
                              ? "a width is not negative"
                              : "no tangential force gives so wide a stick zone: it would reach a "
                                "contact edge (2a/cosh^2(pi beta/(2f)))");
    }
    if (alpha > amax) alpha = amax;
    const Real ac = alpha * c;
    const Real fP = f * loads.P;
    require(is_finite(fP), fn, "f", f, "f P finite in this precision",
            "the combination f P (the tangential force at full slip) overflows");
    Real Q = fP * sqrt((Real(1) - ac) * (Real(1) + ac));
    // The contact's rule at the widest zone: Q on the validity limit, rounded up to the first
    // value the contact accepts. Where the formula lands below the limit by more than a few ulps
    // (alpha c rounds to 1 although the limit f P tanh(pi |beta_e|/(2f)) is positive) it starts
    // from f P times the limit.
    contact_loads<Real> at = loads;
    at.Q = Q;
    {
        Real tau, bulk;
        gamma_exponential<Real> g;
        const load_check<Real> c0 = load_at(at, f, tau, bulk, g);
        if ((c0.status == load_status::stick_zone_reaches_edge ||
             c0.status == load_status::unloaded_dissimilar) &&
            Q < fP * c0.validity_limit) {
            Q = fP * c0.validity_limit;
            at.Q = Q;
        }
    }
    using std::nextafter;
    for (int i = 0; i < 64 && Q < fP && !valid_at(at, f); ++i) {
        Q = nextafter(Q, fP);
        at.Q = Q;
    }
    // the full-slip end (width 0): f P rounded may exceed the contact's exact |Q| <= f P (a
    // subnormal f P carries its granularity): down to the first Q the contact accepts
    for (int i = 0; i < 64 && Q > Real(0); ++i) {
        Real tau, bulk;
        gamma_exponential<Real> g;
        if (load_at(at, f, tau, bulk, g).status != load_status::pad_slides) break;
        Q = nextafter(Q, Real(0));
        at.Q = Q;
    }
    return Q;
}
}  // namespace detail

/// Tangential force Q >= 0 (N/m) that gives a stick zone of width 2b (m) at friction coefficient
/// f: explicit, alpha = sqrt(1 - tau^2)/cosh(gamma/2) inverted, tau = sqrt(1 - (alpha c)^2),
/// c = cosh(pi beta_e/(2 f)); unique. Attainable widths: 0 <= 2b <= 2a / c^2 (the stick zone
/// reaches a contact edge at 2a/c^2 = 2a (1 - |eps|)); the Q returned there is the smallest the
/// contact accepts. loads.Q is not read. For Q < 0 the stick zone is the mirror image: the same
/// |Q|.
template <class Real>
Real tangential_force_for_stick_width(const contact_loads<Real>& loads, detail::identity_t<Real> f,
                                      detail::identity_t<Real> width) {
    return detail::tangential_force_for_width("fretting::tangential_force_for_stick_width", loads,
                                              f, width);
}

}  // namespace fretting

#endif
