// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
// (This header is MIT; a program that links fretting::gsl links GSL, which is GPL-3.)
//
// Inverse problems on the closed forms (Brent root finding, GSL):
//   - the friction coefficient f from the loads P, Q (per unit length), the materials (A, beta),
//     the half-width a and a measured tip-to-tip edge-slip amplitude g(-a+e) + g(a+e) (m);
//   - f from a measured stick-zone width 2b (m);
//   - the tangential force Q that gives a wanted stick-zone width (explicit, no root needed).
//
// With k = |Q|/P, p0 = P/(2a), beta_e = beta + eps2/(p0 A) (bulk strain eps2 of the specimen):
// tau = k/f, gamma = pi beta_e / f, and (slip.hpp, docs/slip.md)
//   amplitude(f) = A p0 a (2/pi) f [2 ln cosh(gamma/2) + (1 + tau) ln(1 + tau) + (1 - tau) ln(1 -
//   tau)], alpha(f)     = sqrt(1 - tau^2) / cosh(gamma/2).
// Uniqueness (docs/slip.md, "Inverse problems"): with y = 1/f, amplitude = A p0 a (2/pi) h(y)/y,
// h(y) = 2 ln cosh(pi beta_e y/2) + psi(k y), psi(x) = (1+x) ln(1+x) + (1-x) ln(1-x); h is strictly
// convex with h(0) = h'(0) = 0, so h(y)/y is strictly increasing: the amplitude strictly
// decreases with f. alpha strictly increases with f (both factors do). Hence each measurement
// inside the attainable range has exactly one f. The range of f is [k, f_max]: f = k is full
// slip; f_max = infinity when k >= pi |beta_e| / 2, otherwise the root of f tanh(pi |beta_e|/(2f))
// = k (the stick zone reaches a contact edge, the model's validity limit).
#ifndef FRETTING_GSL_INVERSE_HPP
#define FRETTING_GSL_INVERSE_HPP

#include <fretting/error.hpp>
#include <fretting/gsl/adapter.hpp>
#include <fretting/slip.hpp>
#include <fretting/stick_zone.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace fretting {
namespace gsl {

/// What a measurement can be for given loads and materials: friction coefficients
/// f_min = |Q|/P (full slip) to f_max (infinite when the model holds for every f >= f_min), and
/// the attainable values [lower, upper] of the measured quantity (lower is not attained when
/// f_max is infinite).
struct attainable_range {
    double f_min;
    double f_max;
    double lower;
    double upper;
};

namespace detail {

struct inverse_setup {
    double k;       // |Q|/P
    double p0;      // P/(2a)
    double beta_e;  // beta + eps2/(p0 A)
    double A, a, beta, bulk_strain;
    double f_max;  // +inf when unbounded
};

inline inverse_setup make_inverse_setup(const char* fn, double P, double Q, double A, double beta,
                                        double a, double bulk_strain) {
    using fretting::detail::require;
    require(std::isfinite(P) && P > 0, fn, "P", P, "0 < P < inf (N/m)",
            "normal force per unit length");
    require(std::isfinite(Q) && Q != 0, fn, "Q", Q, "Q != 0, finite (N/m)",
            "the inverse problems need a tangential force");
    require(std::isfinite(A) && A > 0, fn, "A", A, "0 < A < inf (1/Pa)", "compliance, eqn (2a)");
    require(std::isfinite(beta) && std::fabs(beta) <= 0.5, fn, "beta", beta, "-0.5 <= beta <= 0.5",
            "Dundurs' constant, eqn (2b)");
    require(std::isfinite(a) && a > 0, fn, "a", a, "0 < a < inf (m)", "contact half-width");
    require(std::isfinite(bulk_strain), fn, "bulk_strain", bulk_strain, "(a finite number)");
    inverse_setup s{};
    s.k = std::fabs(Q) / P;
    s.p0 = P / (2 * a);
    s.A = A;
    s.a = a;
    s.beta = beta;
    s.bulk_strain = bulk_strain;
    s.beta_e = beta + bulk_strain / (s.p0 * A);
    const double c = fretting::pi<double>() * std::fabs(s.beta_e) / 2;
    if (s.k >= c) {
        s.f_max = std::numeric_limits<double>::infinity();
    } else {
        // f tanh(c/f) = k, in y = 1/f: tanh(c y)/y - k, positive at y -> 0, negative at y = 1/k.
        const auto h = [&](double y) { return std::tanh(c * y) / y - s.k; };
        double lo = 1e-3 / s.k;
        while (h(lo) <= 0) lo *= 1e-3;
        const root_result r = brent(h, lo, 1 / s.k, 0, 1e-15);
        s.f_max = 1 / r.upper;  // the side with tau >= the validity limit
        while (s.k / s.f_max < std::tanh(c / s.f_max)) s.f_max = std::nextafter(s.f_max, 0.0);
    }
    return s;
}

/// The stick zone at friction coefficient f (inside [k, f_max]).
inline stick_zone<double> zone_at(const inverse_setup& s, double f) {
    const double lam = s.beta / f, bulk = s.bulk_strain / (f * s.p0 * s.A);
    double tau = std::fmin(s.k / f, 1.0);
    const double limit = validity_limit(lam, bulk);
    if (tau < limit) tau = limit;  // rounding at f_max only
    return solve_stick_zone(tau, lam, bulk);
}

inline double amplitude_at(const inverse_setup& s, double f) {
    const edge_slips<double> e = edge_slip(zone_at(s, f));
    return s.A * f * s.p0 * s.a * (e.leading + e.trailing);
}

inline double alpha_at(const inverse_setup& s, double f) {
    return zone_at(s, f).alpha;
}

inline std::string range_text(const char* what, double lo, bool lo_open, double hi,
                              const char* unit) {
    using fretting::detail::format_value;
    return format_value(lo) + (lo_open ? " < " : " <= ") + what + " <= " + format_value(hi) + " " +
           unit;
}

}  // namespace detail

/// Tip-to-tip edge-slip amplitude g(-a+e) + g(a+e) (m) at friction coefficient f (closed form).
inline double edge_slip_amplitude(double P, double Q, double A, double beta, double a, double f,
                                  double bulk_strain = 0) {
    constexpr const char* fn = "fretting::gsl::edge_slip_amplitude";
    const detail::inverse_setup s = detail::make_inverse_setup(fn, P, Q, A, beta, a, bulk_strain);
    fretting::detail::require(std::isfinite(f) && f >= s.k && f <= s.f_max, fn, "f", f,
                              "|Q|/P <= f <= f_max (model's validity limit)");
    return detail::amplitude_at(s, f);
}

/// Range of f and of the attainable edge-slip amplitudes (m).
inline attainable_range slip_amplitude_range(double P, double Q, double A, double beta, double a,
                                             double bulk_strain = 0) {
    const detail::inverse_setup s = detail::make_inverse_setup(
        "fretting::gsl::slip_amplitude_range", P, Q, A, beta, a, bulk_strain);
    const double lower = std::isinf(s.f_max) ? 0.0 : detail::amplitude_at(s, s.f_max);
    return {s.k, s.f_max, lower, detail::amplitude_at(s, s.k)};
}

/// Friction coefficient f from a measured tip-to-tip edge-slip amplitude (m): the unique root of
/// amplitude(f) = measured in [|Q|/P, f_max]. Throws input_error outside the attainable range
/// (the message gives it): above it the contact is in gross slip (f <= |Q|/P, undetermined);
/// below it (f_max finite) no f keeps the stick zone inside the contact.
inline double friction_from_slip_amplitude(double P, double Q, double A, double beta, double a,
                                           double amplitude, double bulk_strain = 0) {
    constexpr const char* fn = "fretting::gsl::friction_from_slip_amplitude";
    const detail::inverse_setup s = detail::make_inverse_setup(fn, P, Q, A, beta, a, bulk_strain);
    fretting::detail::require_finite(fn, "amplitude", amplitude);
    const bool unbounded = std::isinf(s.f_max);
    const double upper = detail::amplitude_at(s, s.k);
    const double lower = unbounded ? 0.0 : detail::amplitude_at(s, s.f_max);
    const bool ok = amplitude <= upper && (unbounded ? amplitude > lower : amplitude >= lower);
    if (!ok) {
        const std::string range = detail::range_text("amplitude", lower, unbounded, upper, "m");
        const char* meaning =
            amplitude > upper
                ? "larger than the full-slip amplitude at f = |Q|/P: the contact slides (gross "
                  "slip), f <= |Q|/P cannot be found from the slip"
                : "smaller than any friction coefficient gives within the model: the stick zone "
                  "would reach a contact edge";
        fretting::detail::throw_input_error(fn, "amplitude", amplitude, range.c_str(), meaning);
    }
    if (amplitude == upper) return s.k;
    if (!unbounded && amplitude == lower) return s.f_max;
    // Increasing in y = 1/f on [1/f_max, 1/k].
    const auto F = [&](double y) { return detail::amplitude_at(s, 1 / y) - amplitude; };
    double lo = unbounded ? 1e-3 / s.k : 1 / s.f_max;
    if (unbounded) {
        while (F(lo) >= 0) lo *= 1e-3;
    }
    const root_result r = brent(F, lo, 1 / s.k, 0, 1e-15, 400);
    return 1 / (0.5 * (r.lower + r.upper));
}

/// Range of f and of the attainable stick-zone widths 2b (m).
inline attainable_range stick_width_range(double P, double Q, double A, double beta, double a,
                                          double bulk_strain = 0) {
    const detail::inverse_setup s = detail::make_inverse_setup("fretting::gsl::stick_width_range",
                                                               P, Q, A, beta, a, bulk_strain);
    const double upper = std::isinf(s.f_max) ? 2 * a : 2 * a * detail::alpha_at(s, s.f_max);
    return {s.k, s.f_max, 0.0, upper};
}

/// Friction coefficient f from a measured stick-zone width 2b (m): the unique root of
/// 2 a alpha(f) = width in [|Q|/P, f_max] (width 0 gives f = |Q|/P, full slip). Throws
/// input_error outside the attainable range (given in the message).
inline double friction_from_stick_width(double P, double Q, double A, double beta, double a,
                                        double width, double bulk_strain = 0) {
    constexpr const char* fn = "fretting::gsl::friction_from_stick_width";
    const detail::inverse_setup s = detail::make_inverse_setup(fn, P, Q, A, beta, a, bulk_strain);
    fretting::detail::require_finite(fn, "width", width);
    const bool unbounded = std::isinf(s.f_max);
    const double amax = unbounded ? 1.0 : detail::alpha_at(s, s.f_max);
    const double alpha = width / (2 * a);
    const bool ok = alpha >= 0 && (unbounded ? alpha < amax : alpha <= amax);
    if (!ok) {
        const std::string range = fretting::detail::format_value(0.0) + " <= width " +
                                  (unbounded ? "< " : "<= ") +
                                  fretting::detail::format_value(2 * a * amax) + " m";
        const char* meaning =
            alpha < 0 ? "a width is not negative"
                      : (unbounded ? "the stick zone cannot fill the contact (complete stick "
                                     "needs f -> infinity)"
                                   : "no friction coefficient gives so wide a stick zone within "
                                     "the model: it would reach a contact edge");
        fretting::detail::throw_input_error(fn, "width", width, range.c_str(), meaning);
    }
    if (alpha == 0) return s.k;
    if (!unbounded && alpha == amax) return s.f_max;
    // alpha decreases in y = 1/f.
    const auto F = [&](double y) { return detail::alpha_at(s, 1 / y) - alpha; };
    double lo = unbounded ? 1e-3 / s.k : 1 / s.f_max;
    if (unbounded) {
        while (F(lo) <= 0) lo *= 1e-3;
    }
    const root_result r = brent(F, lo, 1 / s.k, 0, 1e-15, 400);
    return 1 / (0.5 * (r.lower + r.upper));
}

/// Tangential force Q > 0 (N/m) that gives a stick zone of width 2b (m) at friction coefficient
/// f: explicit, alpha = sqrt(1 - tau^2)/cosh(gamma/2) inverted, tau = sqrt(1 - (alpha c)^2),
/// c = cosh(pi beta_e/(2 f)); unique. Attainable widths: 0 <= 2b <= 2a / c^2 (the stick zone
/// reaches a contact edge at 2a/c^2 = 2a (1 - |eps|)). For Q < 0 the stick zone is the mirror
/// image: the same |Q|.
inline double tangential_force_for_stick_width(double P, double f, double A, double beta, double a,
                                               double width, double bulk_strain = 0) {
    constexpr const char* fn = "fretting::gsl::tangential_force_for_stick_width";
    using fretting::detail::require;
    // Q is not known yet: validate with Q = P (any nonzero value).
    const detail::inverse_setup s = detail::make_inverse_setup(fn, P, P, A, beta, a, bulk_strain);
    require(std::isfinite(f) && f > 0, fn, "f", f, "0 < f < inf", "friction coefficient");
    fretting::detail::require_finite(fn, "width", width);
    const double c = std::cosh(fretting::pi<double>() * s.beta_e / (2 * f));
    const double amax = 1 / (c * c);
    const double alpha = width / (2 * a);
    if (!(alpha >= 0 && alpha <= amax)) {
        const std::string range =
            "0 <= width <= " + fretting::detail::format_value(2 * a * amax) + " m";
        fretting::detail::throw_input_error(
            fn, "width", width, range.c_str(),
            alpha < 0 ? "a width is not negative"
                      : "no tangential force gives so wide a stick zone: it would reach a contact "
                        "edge (2a/cosh^2(pi beta/(2f)))");
    }
    const double ac = alpha * c;
    return f * P * std::sqrt((1 - ac) * (1 + ac));
}

}  // namespace gsl
}  // namespace fretting

#endif
