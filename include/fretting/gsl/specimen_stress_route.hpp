// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
// (This header is MIT; a program that links fretting::gsl links GSL, which is GPL-3.)
//
// Section 4, the independent route for the specimen stresses: direct GSL quadrature (QAGS) of
// the Flamant point-force kernels of the half-plane over the tractions the specimen receives,
// with the shear q(x) of eqn (9) evaluated from its printed arctangent form (signs restored),
// x- and x+ formed here from alpha and eps, not from the library's closed forms or caches.
// Cross-checks fretting/specimen_stress.hpp (complex potentials).
//
// Frame and signs as in specimen_stress.hpp: pad-centred xi, depth y > 0 (units of a), tension
// positive. q is the library's shear, the traction ON THE PAD; the specimen receives the
// pressure p (into it) and the shear -q (docs/theory.md, "Signs and bodies"). Unit forces per
// unit length ON THE SPECIMEN at the surface point s, field point (xi, y), X = xi - s,
// r^2 = X^2 + y^2 (Johnson, Contact Mechanics, eqns 2.15 and 2.19):
//   normal P (into the body):  sigma_xx = -(2/pi) X^2 y / r^4, sigma_yy = -(2/pi) y^3 / r^4,
//                              sigma_xy = -(2/pi) X y^2 / r^4
//   tangential Q (along +x):   sigma_xx = -(2/pi) X^3 / r^4,   sigma_yy = -(2/pi) X y^2 / r^4,
//                              sigma_xy = -(2/pi) X^2 y / r^4
// and the specimen's tangential load per unit length is -q(s) ds.
#ifndef FRETTING_GSL_SPECIMEN_STRESS_ROUTE_HPP
#define FRETTING_GSL_SPECIMEN_STRESS_ROUTE_HPP

#include <fretting/error.hpp>
#include <fretting/gsl/adapter.hpp>
#include <fretting/gsl/stick_zone_route.hpp>
#include <fretting/specimen_stress.hpp>
#include <fretting/stick_zone.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace fretting {
namespace gsl {

/// Stresses by quadrature, with the summed GSL error estimates of each component.
struct stress_quadrature_result {
    fretting::stress_state<double> value;   ///< the stresses
    fretting::stress_state<double> abserr;  ///< their summed GSL error estimates
    std::size_t evaluations;                ///< integrand evaluations
};

namespace detail {

/// The stick zone as eqn (9) of the route sees it: the sign of Q, alpha and the gaps between the
/// contact edges and the zone in the pad frame, g_lo = 1 + lower (xi = -1 to the zone), g_hi =
/// 1 - upper (the zone to xi = +1), and the positive problem's gm = 1 - eps_pos - alpha, gp = 1 +
/// eps_pos - alpha (the same two, swapped for Q < 0). lo, hi: the zone's ends -1 + g_lo,
/// 1 - g_hi as doubles (the cut points of the quadrature).
struct eqn9_zone {
    double sign, alpha, g_lo, g_hi, gm, gp, lo, hi;
};
/// From alpha and eps of the zone, the gaps formed as (1 -+ eps_pos) - alpha (an absolute error
/// of about eps_d: next to an edge the shear is sensitive to it like gap^-1/2; see the variant
/// with the gaps).
inline eqn9_zone eqn9_zone_of(const fretting::stick_zone<double>& s) {
    const double sign = s.tau() < 0.0 ? -1.0 : 1.0;
    const double alpha = s.alpha(), eps_pos = sign * s.eps();
    const double gm = std::fmax((1.0 - eps_pos) - alpha, 0.0);
    const double gp = std::fmax((1.0 + eps_pos) - alpha, 0.0);
    const double g_lo = sign > 0 ? gm : gp, g_hi = sign > 0 ? gp : gm;
    return {sign, alpha, g_lo, g_hi, gm, gp, -1.0 + g_lo, 1.0 - g_hi};
}
/// From alpha and the pad-frame gaps g_lo = 1 + lower, g_hi = 1 - upper (>= 0).
inline eqn9_zone eqn9_zone_of_gaps(double sign, double alpha, double g_lo, double g_hi) {
    const double gm = sign > 0 ? g_lo : g_hi, gp = sign > 0 ? g_hi : g_lo;
    return {sign, alpha, g_lo, g_hi, gm, gp, -1.0 + g_lo, 1.0 - g_hi};
}

/// Eqn (9) as printed (arctangent form, signs restored), q/(f p0) on the pad at the pad-centred
/// point s = e + dir h, given by an anchor e (a cut point of the quadrature), a direction and
/// the distance h >= 0 from it: the distances of s from the zone's ends, s - lo and hi - s, are
/// formed from e - lo and hi - e (exactly 0 or -g when e is a zone end or a contact edge) and
/// h, so that they keep their relative accuracy next to an end or an edge. Slip zones eqn (4).
/// In the stick-zone coordinate t of the positive problem (the mirror image xi -> -xi for
/// Q < 0) with x-+ = alpha + g + sqrt(g (g + 2 alpha)) from the gap g = gm, gp:
///   q = 1 - (2/pi) [atan(alpha sqrt(1 - t^2) / (x- + alpha t)) +
///                   atan(alpha sqrt(1 - t^2) / (x+ - alpha t))],
/// alpha sqrt(1 - t^2) = sqrt((s - lo)(hi - s)), x- + alpha t = (x- - alpha) + alpha (1 + t).
inline double eqn9_shear_at(const eqn9_zone& z, double e, double dir, double h) {
    const double pi = 3.141592653589793238462643383279502884;
    if (!(z.alpha > 0.0)) return z.sign;
    const double e_lo = e == z.lo ? 0.0 : e == -1.0 ? -z.g_lo : e - z.lo;  // e - lo
    const double hi_e = e == z.hi ? 0.0 : e == 1.0 ? -z.g_hi : z.hi - e;   // hi - e
    const double d_lo = e_lo + dir * h, d_hi = hi_e - dir * h;
    if (!(d_lo > 0.0 && d_hi > 0.0)) return z.sign;  // slip zones: eqn (4)
    // alpha (1 + t), alpha (1 - t) of the positive problem
    const double a_plus = z.sign > 0 ? d_lo : d_hi, a_minus = z.sign > 0 ? d_hi : d_lo;
    const double xm_a = z.gm + std::sqrt(z.gm * (z.gm + 2.0 * z.alpha));  // x- - alpha
    const double xp_a = z.gp + std::sqrt(z.gp * (z.gp + 2.0 * z.alpha));  // x+ - alpha
    const double r = std::sqrt(d_lo) * std::sqrt(d_hi);
    const double q =
        1.0 - (2.0 / pi) * (std::atan(r / (xm_a + a_plus)) + std::atan(r / (xp_a + a_minus)));
    return z.sign * q;
}
/// Eqn (9) at the pad-centred xi (signed), from tau, alpha and eps only.
inline double eqn9_shear(const fretting::stick_zone<double>& s, double xi) {
    return eqn9_shear_at(eqn9_zone_of(s), xi, 1.0, 0.0);
}

/// The six Flamant kernels (normal P: xx, yy, xy; tangential Q: xx, yy, xy) at X, y times the
/// distance m: -(2/pi) (m/r) times a product of the direction cosines X/r, y/r. In this form no
/// intermediate overflows or underflows for any finite X and y > 0 (X^2 + y^2 would).
inline std::array<double, 6> flamant_kernels_scaled(double X, double y, double m) {
    const double pi = 3.141592653589793238462643383279502884;
    const double r = std::hypot(X, y), c = X / r, sn = y / r, k = -2.0 / pi * (m / r);
    return {k * c * c * sn, k * sn * sn * sn, k * c * sn * sn,  // normal P: xx, yy, xy
            k * c * c * c,  k * c * sn * sn,  k * c * c * sn};  // tangential Q: xx, yy, xy
}
inline std::array<double, 6> flamant_kernels(double X, double y) {
    return flamant_kernels_scaled(X, y, 1.0);
}

inline stress_quadrature_result stress_quadrature(const char* fn, const eqn9_zone& z, double f,
                                                  double bulk_stress, double xi, double y,
                                                  tolerances tol) {
    fretting::detail::require(std::isfinite(y) && y > 0.0, fn, "y", y, "0 < y < infinity",
                              "depth below the surface in units of a (quadrature needs y > 0)");
    fretting::detail::require(std::isfinite(xi), fn, "xi", xi, "a finite number");
    fretting::detail::require(std::isfinite(f) && f > 0.0, fn, "f", f, "0 < f < infinity");
    fretting::detail::require_finite(fn, "bulk_stress", bulk_stress);
    const double pi = 3.141592653589793238462643383279502884;
    // the pieces: [-1, 1] cut at the stick-zone ends and at xi
    std::array<double, 5> cuts{};
    std::size_t n = 0;
    cuts[n++] = -1.0;
    for (double c : {z.lo, z.hi, xi})  // the stick zone's ends (pad frame) and xi
        if (c > -1.0 && c < 1.0) cuts[n++] = c;
    cuts[n++] = 1.0;
    for (std::size_t i = 1; i < n; ++i)  // sort (insertion sort, few entries)
        for (std::size_t j = i; j > 0 && cuts[j] < cuts[j - 1]; --j)
            std::swap(cuts[j], cuts[j - 1]);
    // Each piece is split at its midpoint and each half integrated in the distance h from its
    // outer end e, an anchor (s = e + dir h, X = xi - s = (xi - e) - dir h), so that h keeps its
    // relative resolution next to every cut point at any depth (s itself would not below the
    // rounding of xi or of a zone end). Each half is cut further (a) where the distance from
    // X = 0 is 4y 10^k when it runs away from xi: the kernels peak over a width ~y around
    // s = xi and decay like 1/(xi - s)^2 beyond, so every sub-piece sees at most one decade of
    // the decay; (b) at h = g 10^k, k >= -2, from a stick-zone end or a contact edge into the
    // contact, g the gap on that side: the shear of eqn (9) drops from f p0 at the zone's end
    // over a distance ~g (a cusp that near complete stick or near the validity limit is far
    // narrower than the piece). Every sub-piece [h1, h2] is integrated on w in [0, 1], h = h1 +
    // (h2 - h1) w, in units of its distance m from (xi, y): the integrand (m/r) (cosines) and
    // the factor (h2 - h1)/m are O(1) whatever the size of y, xi (no values near the underflow
    // threshold, where GSL's tests fail).
    struct sub_piece {
        double e, dir, h1, h2;
        double c;  // the distance of X = 0 behind the anchor (d0 where the half runs away from xi)
    };
    std::vector<sub_piece> pieces;
    std::vector<double> hs;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double c0 = cuts[i], c1 = cuts[i + 1];
        if (!(c1 > c0)) continue;
        const double hw = 0.5 * (c1 - c0);
        for (int half = 0; half < 2; ++half) {
            const double e = half == 0 ? c0 : c1, dir = half == 0 ? 1.0 : -1.0;
            hs.clear();
            double c = 0.0;
            if ((xi - e) * dir <= 0.0) {  // (a) running away from xi
                const double d0 = std::abs(xi - e);
                c = d0;
                for (double D = 4.0 * y; D - d0 < hw; D *= 10.0)
                    if (D > d0) hs.push_back(D - d0);
            }
            // (b) from a zone end or an edge into the contact
            const double g = (e == z.lo || e == -1.0) && dir > 0  ? z.g_lo
                             : (e == z.hi || e == 1.0) && dir < 0 ? z.g_hi
                                                                  : 0.0;
            // (at most 330 decades between the smallest subnormal and 2; D > 0 always)
            if (g > 0.0)
                for (double D = std::fmax(0.01 * g, std::numeric_limits<double>::denorm_min());
                     D < hw; D *= 10.0)
                    hs.push_back(D);
            std::sort(hs.begin(), hs.end());
            double h_prev = 0.0;
            for (double h : hs)
                if (h > h_prev && h < hw) {
                    pieces.push_back({e, dir, h_prev, h, c});
                    h_prev = h;
                }
            pieces.push_back({e, dir, h_prev, hw, c});
        }
    }
    // Absolute floor of the tolerance, relative to the natural scale of the integral: on every
    // piece 1e-3 tol.epsrel times the integral of the kernels' envelope (2/pi)/r there (every
    // kernel is bounded by it), for a traction of magnitude max(1, f) p0; all pieces together
    // 1e-3 tol.epsrel times (2/pi) max(1, f) int_{-1}^{1} ds/r, the size of the largest stress
    // such a traction produces at the point. A stress far smaller than that (sigma_yy and
    // sigma_xy ~ y next to the surface outside the contact, 1e-174 at y = 1e-174) is resolved
    // to that scale, not relatively; so is the rounding of eqn (9) (~eps_d in q, which next to
    // complete stick is the size of q itself).
    const double fmax1 = std::fmax(1.0, f), f_ratio = fmax1 / f;  // (max(1, f)/f: no overflow)
    stress_quadrature_result out{{bulk_stress, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0};
    double* val[3] = {&out.value.xx, &out.value.yy, &out.value.xy};
    double* err[3] = {&out.abserr.xx, &out.abserr.yy, &out.abserr.xy};
    // the shear parts per unit f, times f once at the end (for an f near the overflow threshold
    // the stresses are +-inf then, never inf - inf)
    double shear_value[3] = {0.0, 0.0, 0.0}, shear_err[3] = {0.0, 0.0, 0.0};
    const double big = 1e300;  // an epsabs that accepts anything, finite
    for (const sub_piece& p : pieces) {
        // the sub-piece's distances from X = 0: m the nearest, X at both ends
        const double X1 = (xi - p.e) - p.dir * p.h1, X2 = (xi - p.e) - p.dir * p.h2;
        const double near = X1 * X2 <= 0.0 ? 0.0 : std::fmin(std::abs(X1), std::abs(X2));
        const double m = std::hypot(near, y);
        const int k = std::ilogb(m);  // units of 2^k (exact scaling)
        const double Xe = std::ldexp(xi - p.e, -k), yk = std::ldexp(y, -k), mk = std::ldexp(m, -k);
        if (!(p.h2 > p.h1)) continue;
        // h(u), u in [0, 1]: geometric in the distance h + c from X = 0 (c = 0: from the
        // anchor) where the sub-piece keeps away from it (h1 >= c > 0 or c = 0 < h1), so that
        // the kernels' 1/r and the shear's end behaviour become smooth in u (QAGS's 21-point
        // rule then converges without bisection); linear from the anchor otherwise. jac =
        // (dh/du)/m: int K dh = int_0^1 (m K) jac du.
        const bool geometric = p.c == 0.0 ? p.h1 > 0.0 : p.h1 >= p.c;
        // h(u) both unscaled (for eqn (9), whose structure lies at the zone's ends and edges) and
        // in units of 2^k (for X: next to the surface h is as small as y, maybe subnormal, where
        // unscaled arithmetic would quantise it; far from the point h1 may underflow in units
        // of 2^k, where it is negligible against X)
        struct map {
            double h1, h2, c, lnR;
            double operator()(double u, bool geo) const {
                return geo ? (h1 + c) * std::exp(lnR * u) - c : h1 + (h2 - h1) * u;
            }
        };
        const double lnR = geometric ? std::log((p.h2 + p.c) / (p.h1 + p.c)) : 0.0;
        const map plain{p.h1, p.h2, p.c, lnR};
        const map scaled{std::ldexp(p.h1, -k), std::ldexp(p.h2, -k), std::ldexp(p.c, -k), lnR};
        const auto jac = [&](double u) {  // (dh/du)/m
            return geometric ? (scaled(u, true) + scaled.c) / mk * lnR
                             : (scaled.h2 - scaled.h1) / mk;
        };
        const auto X_of = [&](double u) { return Xe - p.dir * scaled(u, geometric); };
        // the envelope (2/pi)/r integrated over the sub-piece >= (2/pi) (h2 - h1)/r_max
        const double far = std::fmax(std::abs(X1), std::abs(X2));
        const double env = 2.0 / pi * ((p.h2 - p.h1) / std::hypot(far, y));
        const double floor_s = 1e-3 * tol.epsrel * env;  // in stress units
        tolerances tp = tol, tq = tol;                   // pressure; shear without the factor f
        tp.epsabs = std::fmin(std::fmax(tol.epsabs, floor_s * fmax1), big);
        tq.epsabs = std::fmin(std::fmax(tol.epsabs / f, floor_s * f_ratio), big);
        // a bound of int_0^1 jac du = (h2 - h1)/m
        const double jac_int = (p.h2 - p.h1) / m;
        const double sn_max = yk / mk;  // the largest y/r on the sub-piece
        // the powers of y/r in the kernels (P: xx, yy, xy; Q: xx, yy, xy)
        constexpr int sn_powers[6] = {1, 3, 2, 0, 2, 1};
        // the specimen receives the pressure p0 = 1 and the shear -f q-hat; the two parts are
        // integrated apart (their sum can cancel on a piece, which QAGS's relative test would
        // chase into roundoff), the shear without the factor f
        for (std::size_t comp = 0; comp < 3; ++comp) {
            auto pressure = [&](double u) {
                return flamant_kernels_scaled(X_of(u), yk, mk)[comp] * jac(u);
            };
            auto shear = [&](double u) {
                return -eqn9_shear_at(z, p.e, p.dir, plain(u, geometric)) *
                       flamant_kernels_scaled(X_of(u), yk, mk)[comp + 3] * jac(u);
            };
            // A part whose integrand is bounded below its tolerance on the whole sub-piece is
            // not integrated (value 0, its bound as the error): (2/pi) (m/r) <= 2/pi times the
            // direction cosines, y/r <= y/m = sn_max (the far decades next to the surface, where
            // sigma_yy, sigma_xy ~ y^k decay far below the floor), |q| <= 1.
            const auto skip = [&](int powers_of_sn, double epsabs) {
                const double b = 2.0 / pi * std::pow(sn_max, powers_of_sn) * jac_int;
                return b < epsabs ? std::optional<integration_result>({0.0, b, 0})
                                  : std::optional<integration_result>();
            };
            const std::optional<integration_result> sp = skip(sn_powers[comp], tp.epsabs);
            const std::optional<integration_result> sq = skip(sn_powers[comp + 3], tq.epsabs);
            const integration_result rp = sp ? *sp : qags(pressure, 0.0, 1.0, tp);
            const integration_result rq = sq ? *sq : qags(shear, 0.0, 1.0, tq);
            *val[comp] += rp.value;
            *err[comp] += rp.abserr;
            shear_value[comp] += rq.value;
            shear_err[comp] += rq.abserr;
            out.evaluations += rp.evaluations + rq.evaluations;
        }
    }
    for (std::size_t comp = 0; comp < 3; ++comp) {
        *val[comp] += f * shear_value[comp];
        *err[comp] += f * shear_err[comp];
    }
    return out;
}

}  // namespace detail

/// sigma/p0 in the specimen at (xi, y), y > 0, by QAGS over the contact [-1, 1], split at the
/// stick-zone ends and at xi, xi -+ 4y 10^k: pressure p0, shear -f p0 q-hat (q-hat of eqn 9 / eqn
/// 4, the pad's traction). Every piece is integrated in the distance from its end nearer to xi
/// and in units of its distance from (xi, y), so that any depth y > 0 and position xi are
/// resolved. Tolerance: tol.epsrel relative per piece, with an absolute floor relative to the
/// natural scale of the integral: 1e-3 tol.epsrel times (2/pi) max(1, f) int_{-1}^{1} ds/r, r
/// the distance from (xi, y), the envelope of all kernels (the size of the largest stress a
/// traction of that magnitude produces at the point). A stress far below that scale (e.g.
/// sigma_yy ~ y^3 next to the surface outside the contact) is resolved to it absolutely.
inline stress_quadrature_result specimen_stress_quadrature(const fretting::stick_zone<double>& s,
                                                           double f, double xi, double y,
                                                           tolerances tol = {}) {
    return detail::stress_quadrature("fretting::gsl::specimen_stress_quadrature",
                                     detail::eqn9_zone_of(s), f, 0.0, xi, y, tol);
}

/// As above plus the uniform bulk stress sigma_xx = bulk_stress.value p0 (a tag, as in
/// fretting::specimen_stress).
inline stress_quadrature_result specimen_stress_quadrature(
    const fretting::stick_zone<double>& s, double f,
    fretting::bulk_stress_over_p0<double> bulk_stress, double xi, double y, tolerances tol = {}) {
    return detail::stress_quadrature("fretting::gsl::specimen_stress_quadrature",
                                     detail::eqn9_zone_of(s), f, bulk_stress.value, xi, y, tol);
}

/// As above with the stick zone's gaps to the contact edges given, gap_lower = 1 + s.lower()
/// (from xi = -1 to the zone) and gap_upper = 1 - s.upper() (from the zone to xi = +1), >= 0, in
/// the pad frame (as tangential_force_quadrature_gaps takes them; a precondition: gap_lower +
/// gap_upper = 2 (1 - alpha)). Next to an edge, where the shear of eqn (9) depends on the gap
/// like gap^-1/2, the gaps formed from the rounded alpha and eps carry an absolute error of about
/// eps_d; given with their relative accuracy (e.g. from gsl::route_stick_zone::gap), the route
/// keeps its accuracy up to the validity limit. s gives the sign of Q and alpha.
inline stress_quadrature_result specimen_stress_quadrature_gaps(
    const fretting::stick_zone<double>& s, double gap_lower, double gap_upper, double f,
    fretting::bulk_stress_over_p0<double> bulk_stress, double xi, double y, tolerances tol = {}) {
    constexpr const char* fn = "fretting::gsl::specimen_stress_quadrature_gaps";
    detail::check_gap(fn, "gap_lower", gap_lower);
    detail::check_gap(fn, "gap_upper", gap_upper);
    const double sign = s.tau() < 0.0 ? -1.0 : 1.0;
    return detail::stress_quadrature(
        fn,
        detail::eqn9_zone_of_gaps(sign, s.alpha(), std::fmax(gap_lower, 0.0),
                                  std::fmax(gap_upper, 0.0)),
        f, bulk_stress.value, xi, y, tol);
}

}  // namespace gsl
}  // namespace fretting

#endif
