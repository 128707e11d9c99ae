// libFuzzer harness of the closed-form core (docs/robustness.md, "Fuzzing"): every public entry
// point in float, double and long double. The first byte picks the entry point (low five bits,
// modulo the number of entries) and the precision (bits 5-7 modulo 3: double, float, long
// double); the real arguments are read as in fuzz_common.hpp.
//
// For every call: an accepted input must give finite results satisfying the invariants below; a
// refused input must throw fretting::input_error naming the function called and one of its
// documented parameters, and only where the documented rule says so (the harness decides
// validity itself and checks both ways; a valid input may be refused only with a message saying
// that the result is not representable in the precision). Any other exception, a NaN for
// accepted input or a broken invariant calls __builtin_trap(); ASan and UBSan findings abort too.
#include "fuzz_common.hpp"

#include <fretting/fretting.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace fr = fretting;
using fuzz::accepted;
using fuzz::accepts;
using fuzz::current;
using fuzz::finite;
using fuzz::reader;
using fuzz::step;
using fuzz::ulps;
using fuzz::wider_t;
// the cached members of a stick zone (tests only: not part of the public interface)
using zone_access = fr::detail::stick_zone_access;

namespace {

template <class T>
T eps_of() {
    return std::numeric_limits<T>::epsilon();
}
template <class T>
T tiny_of() {
    return std::numeric_limits<T>::denorm_min();
}
template <class T>
T pi_of() {
    return fr::numbers::pi<T>();
}
template <class T>
T sgn(const T& v) {
    return v < T(0) ? T(-1) : T(1);
}

// ---------------------------------------------------------------------------------- references

using fuzz::m_abs;
using fuzz::m_atan2;
using fuzz::m_cosh;
using fuzz::m_exp;
using fuzz::m_log;
using fuzz::m_pi;
using fuzz::m_sinh;
using fuzz::m_sqrt;
using fuzz::m_tanh;

/// tanh(pi |lambda| / 2) in the wider type R.
template <class R>
R limit_reference(const R& lambda) {
    return m_tanh(m_pi<R>() * m_abs(lambda) / R(2));
}

/// The stick zone of the positive problem in R: alpha = sqrt(1 - t^2)/cosh(gamma/2),
/// eps_pos = t tanh(gamma/2) (signed like lambda).
template <class R>
struct zone_reference {
    R alpha, eps_pos, sh, ch, sinh_sigma;
};
template <class R>
zone_reference<R> zone_ref(const R& t, const R& lambda) {
    const R h = m_pi<R>() * lambda / R(2);
    const R root = m_sqrt((R(1) - t) * (R(1) + t));
    return {root / m_cosh(h), t * m_tanh(h), m_sinh(h), m_cosh(h), root > R(0) ? t / root : R(0)};
}

/// Eqn (9) as printed (the arctangent form of the header comment of shear.hpp), in R, of the
/// positive problem at the paper-frame stick-zone coordinate tt in [-1, 1].
template <class R>
R shear_reference(const zone_reference<R>& z, const R& tt) {
    return R(2) / m_pi<R>() *
           m_atan2(z.sinh_sigma + z.sh * tt, z.ch * m_sqrt((R(1) - tt) * (R(1) + tt)));
}

/// F(t) = (1 + t) ln(1 + t) + (1 - t) ln(1 - t) - t^2 and H(y) = 4 ln cosh y - 2 y tanh y in R,
/// by their series where they cancel (written independently of cycle.hpp).
template <class R>
R energy_f_reference(const R& t) {
    if (t <= R(0.9)) {
        const R x2 = t * t;
        R power = x2 * x2, sum(0);
        for (int k = 2; k < 2000; ++k) {
            const R term = power / (R(k) * (R(2 * k) - R(1)));
            sum += term;
            if (term < sum * R(1e-36)) break;
            power *= x2;
        }
        return sum;
    }
    R r = (R(1) + t) * m_log(R(1) + t) - t * t;
    if (t < R(1)) r += (R(1) - t) * m_log(R(1) - t);
    return r;
}
template <class R>
R energy_h_reference(const R& y) {
    const R v = m_abs(y), u = m_tanh(v);
    if (u <= R(0.9)) {
        const R x2 = u * u;
        R power = x2 * x2, sum(0);
        for (int k = 2; k < 2000; ++k) {
            const R term = R(2) * R(k - 1) * power / (R(k) * (R(2 * k) - R(1)));
            sum += term;
            if (term < sum * R(1e-36)) break;
            power *= x2;
        }
        return sum;
    }
    const R log_cosh = v + m_log(R(1) + m_exp(-R(2) * v)) - m_log(R(2));
    return R(4) * log_cosh - R(2) * v * u;
}

template <class T, class R>
T to(const R& v) {
    return static_cast<T>(v);
}

// ------------------------------------------------------------------------------ the load rule

/// The parameter an input_error of a refused load names, from classify_load's status.
template <class T>
const char* load_parameter(const fr::load_check<T>& c, const T& bof) {
    switch (c.status) {
        case fr::load_status::tau_not_finite:
        case fr::load_status::pad_slides:
        case fr::load_status::unloaded_dissimilar:
        case fr::load_status::stick_zone_reaches_edge:
            return "tau";
        case fr::load_status::lambda_not_finite:
            return finite(bof) ? "bulk_term" : "beta_over_f";
        case fr::load_status::lambda_too_large:
            return "beta_over_f + bulk_term";
        case fr::load_status::ok:
            break;
    }
    return "";
}

/// classify_load against the documented rule, stated independently: the statuses in their
/// order, the limit equal to validity_limit() (the value solve_stick_zone compares with), that
/// limit within 2 ulp of tanh(pi |lambda| / 2) evaluated in the wider type, "too large" only
/// where that tanh rounds to 1. Returns the classification.
template <class T>
fr::load_check<T> check_load_rule(const T& tau, const T& bof, const T& bulk) {
    using R = wider_t<T>;
    const fr::load_check<T> c = fr::classify_load(tau, bof, bulk);
    const T lambda = bof + bulk;
    FUZZ_CHECK((c.lambda == lambda) || (std::isnan(c.lambda) && std::isnan(lambda)));
    T L = 0, e0 = 0, d = 0;
    const char* fn_limit = "fretting::validity_limit";
    const bool lambda_ok = accepted([&] { L = fr::validity_limit(bof, bulk); }, fn_limit,
                                    {"beta_over_f", "bulk_term", "beta_over_f + bulk_term"});
    FUZZ_CHECK(accepted([&] { e0 = fr::full_slip_eccentricity(bof, bulk); },
                        "fretting::full_slip_eccentricity",
                        {"beta_over_f", "bulk_term", "beta_over_f + bulk_term"}) == lambda_ok);
    FUZZ_CHECK(accepted([&] { d = fr::full_slip_amplitude(bof, bulk); },
                        "fretting::full_slip_amplitude",
                        {"beta_over_f", "bulk_term", "beta_over_f + bulk_term"}) == lambda_ok);
    if (!finite(tau)) {
        FUZZ_CHECK(c.status == fr::load_status::tau_not_finite);
        return c;
    }
    if (!(finite(bof) && finite(bulk))) {
        FUZZ_CHECK(!lambda_ok && c.status == fr::load_status::lambda_not_finite);
        return c;
    }
    if (!lambda_ok) {
        FUZZ_CHECK(c.status == fr::load_status::lambda_too_large);
        // only where tanh(pi |lambda|/2) is 1 to within the rounding of the type
        if (finite(lambda)) {
            const R ref = limit_reference(R(lambda));
            FUZZ_CHECK(ref >= R(1) - R(2) * R(eps_of<T>()));
        }
        return c;
    }
    FUZZ_CHECK(finite(L) && L >= T(0) && L < T(1));
    FUZZ_CHECK(c.validity_limit == L);  // one limit in every entry point
    FUZZ_CHECK(std::abs(e0) == L && (e0 < T(0)) == (lambda < T(0)));
    FUZZ_CHECK(finite(d) && d > T(0));
    {
        // the documented bound of eps0 (= +-L at full slip: 3 ulp, docs/stick_zone.md); measured
        // up to 2.43 eps relative in long double at lambda = 0.00998 (h = pi lambda/2 rounded,
        // then E/(E + 2))
        const R ref = limit_reference(R(lambda));
        FUZZ_CHECK(m_abs(R(L) - ref) <= R(3) * R(eps_of<T>()) * ref + R(tiny_of<T>()));
    }
    const T t = std::abs(tau);
    fr::load_status expected = fr::load_status::ok;
    if (!(t <= T(1)))
        expected = fr::load_status::pad_slides;
    else if (t == T(0) && L > T(0))
        expected = fr::load_status::unloaded_dissimilar;
    else if (t < L)
        expected = fr::load_status::stick_zone_reaches_edge;  // equality accepted
    FUZZ_CHECK(c.status == expected);
    if (c.ok())
        FUZZ_CHECK(c.kind() == (t == T(1) ? fr::regime::full_slip : fr::regime::partial_slip));
    return c;
}

// ------------------------------------------------------------------------------- stick zone

/// Condition number of the recomputed eqns (10a), (12) (tests/core/test_properties.cpp).
template <class T>
T recompute_condition(const T& tau, const T& lambda) {
    const T t = std::abs(tau), th = std::abs(std::tanh(pi_of<T>() * lambda / T(2)));
    const T sm = t - th, sp = t + th;
    if (!(sm > T(0))) return std::numeric_limits<T>::infinity();
    return T(1) / sm + T(1) / sp;
}

/// shear, slip and slip_gradient at one position of a solved zone, with their invariants; the
/// relative accuracy of q against eqn (9) evaluated in the wider type inside the stick zone.
template <class T>
void check_point(const fr::stick_zone<T>& s, const T& xi, const T& tol) {
    using R = wider_t<T>;
    const T sg = zone_access::sign(s);
    const bool inside = finite(xi) && std::abs(xi) <= T(1);
    T q = 0, g = 0, dg = 0;
    FUZZ_CHECK(accepted([&] { q = fr::shear(s, xi); }, "fretting::shear", {"xi"}) == inside);
    FUZZ_CHECK(accepted([&] { g = fr::slip(s, xi); }, "fretting::slip", {"xi"}) == inside);
    FUZZ_CHECK(accepted([&] { dg = fr::slip_gradient(s, xi); }, "fretting::slip_gradient",
                        {"xi"}) == inside);
    if (!inside) return;
    FUZZ_CHECK(finite(q) && sg * q >= T(0) && sg * q <= T(1));
    FUZZ_CHECK(finite(g) && sg * g >= -tol);
    FUZZ_CHECK(!std::isnan(dg));
    FUZZ_CHECK(finite(dg) || std::abs(xi) == T(1));  // the log singularity at the edges only
    if (g != T(0)) FUZZ_CHECK(q == sg);              // slipping: q = f p0 sign(Q)
    if (xi < s.lower() || xi > s.upper()) FUZZ_CHECK(q == sg);  // the slip zones, eqn (4)
    if (s.alpha() > T(0) && s.lower() < xi && xi < s.upper()) FUZZ_CHECK(g == T(0));
    // q against eqn (9) in R (independent of the library's cancellation-free form), where the
    // paper-frame coordinate tt = (xi_pos + eps_pos)/alpha lies in [-0.9, 0.9]: there q is well
    // conditioned (|sinh(gamma/2) tt| <= 0.9 sinh(sigma)), also near complete stick and near the
    // validity limit. The bound carries the rounding of the position relative to the zone size.
    if (!(s.alpha() > T(0))) return;
    const R t = R(std::abs(s.tau()));
    const zone_reference<R> z = zone_ref(t, R(s.lambda()));
    const R xp = R(sg) * R(xi);
    const R tt = (xp + z.eps_pos) / z.alpha;
    if (!(m_abs(tt) <= R(0.9))) return;
    const R q_ref = R(sg) * shear_reference(z, tt);
    const R cond = R(1) + (m_abs(xp) + m_abs(z.eps_pos)) / z.alpha;
    const R err = m_abs(R(q) - q_ref);
    const R bound = R(32) * R(eps_of<T>()) * cond * m_abs(q_ref) + R(4) * R(tiny_of<T>());
    if (!(err <= bound)) {
        std::fprintf(stderr, "q = %.21Lg, eqn (9) in the wider type %.21Lg, bound %.3Lg\n",
                     static_cast<long double>(q), static_cast<long double>(q_ref),
                     static_cast<long double>(bound));
        fuzz::fail("relative accuracy of q in the stick zone", __LINE__);
    }
}

/// Invariants of a solved stick zone and of everything evaluated on it.
template <class T>
void check_zone(const fr::stick_zone<T>& s, const T& tau, const T& lambda, reader& in) {
    using R = wider_t<T>;
    const T eps = eps_of<T>();
    FUZZ_CHECK(s.tau() == tau && s.lambda() == lambda);
    FUZZ_CHECK(finite(s.alpha()) && s.alpha() >= T(0) && s.alpha() <= T(1));
    FUZZ_CHECK(finite(s.eps()) && std::abs(s.eps()) <= T(1) - s.alpha());  // exactly
    // the ends lie in the contact, also on the validity limit
    FUZZ_CHECK(s.lower() >= T(-1) && s.upper() <= T(1) && s.lower() <= s.upper());
    FUZZ_CHECK(s.kind() ==
               (std::abs(tau) == T(1) ? fr::regime::full_slip : fr::regime::partial_slip));
    const T sg = sgn(tau);
    FUZZ_CHECK(zone_access::sign(s) == sg);
    // alpha and eps within the documented ulp bounds of the closed forms evaluated in R
    {
        const R t = R(std::abs(tau)), lam = R(lambda);
        const zone_reference<R> z = zone_ref(t, lam);
        const R h = m_pi<R>() * m_abs(lam) / R(2);
        const R ulp_a = R(eps) * m_abs(z.alpha) + R(tiny_of<T>());
        FUZZ_CHECK(m_abs(R(s.alpha()) - z.alpha) <= R(2) * (R(1) + h * m_tanh(h)) * ulp_a);
        const R e_ref = R(sg) * z.eps_pos;
        FUZZ_CHECK(m_abs(R(s.eps()) - e_ref) <= R(3) * (R(eps) * m_abs(e_ref) + R(tiny_of<T>())));
    }
    const T cond = recompute_condition(tau, s.lambda());
    const T res = fr::consistency_residual(s);
    FUZZ_CHECK(!std::isnan(res));
    FUZZ_CHECK(std::abs(res) <=
               T(450) * eps * std::max(T(1), std::abs(s.lambda())) + T(8) * eps * cond);
    const T tfc = fr::tangential_force_coefficient(s.alpha(), s.eps());
    FUZZ_CHECK(std::abs(tfc - std::abs(tau)) <= T(450) * eps + T(8) * eps * cond);
    // the same zone from the same load, also through stick_zone_cast
    {
        const fr::stick_zone<T> c = fr::stick_zone_cast<T>(s);
        FUZZ_CHECK(c.alpha() == s.alpha() && c.eps() == s.eps() && c.tau() == s.tau());
    }
    const auto e = fr::edge_slip(s);
    FUZZ_CHECK(finite(e.leading) && finite(e.trailing));
    const T scale = std::abs(e.leading) + std::abs(e.trailing);
    const T tol = T(8) * eps * std::max(T(1), scale);
    FUZZ_CHECK(sg * e.leading >= -tol && sg * e.trailing >= -tol);
    const T ratio = fr::slip_ratio(s);
    FUZZ_CHECK(finite(ratio) && ratio >= T(0) && ratio <= T(1));
    if (std::abs(tau) == T(1)) FUZZ_CHECK(ratio == T(1));
    const T delta = fr::full_slip_amplitude(s.lambda());
    FUZZ_CHECK(finite(delta) && delta > T(0));
    // the slip at the edges is the edge slip (on the validity limit the zone's end is the edge,
    // g = 0 there, while the edge-slip form gives a rounding residue)
    {
        const T gl = fr::slip(s, T(-1)), gt = fr::slip(s, T(1));
        FUZZ_CHECK(std::abs(gl - e.leading) <= tol && std::abs(gt - e.trailing) <= tol);
    }
    // the functions accept the zone's own ends and give finite values there
    const T inf = std::numeric_limits<T>::infinity();
    const T ends[] = {s.lower(),
                      s.upper(),
                      std::nextafter(s.lower(), -inf),
                      std::nextafter(s.upper(), inf),
                      T(-1),
                      T(1),
                      -s.eps()};
    for (const T x : ends) {
        if (x == s.lower() || x == s.upper()) {
            T q = 0;
            FUZZ_CHECK(accepted([&] { q = fr::shear(s, x); }, "fretting::shear"));
            FUZZ_CHECK(accepted([&] { (void)fr::slip(s, x); }, "fretting::slip"));
            FUZZ_CHECK(accepted([&] { (void)fr::slip_gradient(s, x); }, "fretting::slip_gradient"));
            FUZZ_CHECK(accepted([&] { (void)fr::shear(s, &x, &q, 1); }, "fretting::shear"));
            FUZZ_CHECK(accepted([&] { (void)fr::slip(s, &x, &q, 1); }, "fretting::slip"));
        }
        check_point(s, x, tol);
    }
    for (int k = 0; k < 2; ++k) {
        check_point(s, in.real<T>(T(-1), T(1)), tol);
        // eqn (9) in its own coordinate t = x/b
        const T t = in.real<T>(T(-1), T(1));
        const bool ok = finite(t) && std::abs(t) <= T(1);
        T qs = 0;
        FUZZ_CHECK(accepted([&] { qs = fr::stick_zone_shear(s, t); }, "fretting::stick_zone_shear",
                            {"t"}) == ok);
        if (ok) FUZZ_CHECK(finite(qs) && qs >= T(0) && qs <= T(1));
    }
    // 1 at the ends t = +-1, except without load and, on the validity limit, at the end that
    // touches the contact edge (q -> 0 there)
    const bool on_limit = std::abs(tau) == fr::validity_limit(s.lambda());
    for (const T t : {T(-1), T(1)}) {
        const T qs = fr::stick_zone_shear(s, t);
        FUZZ_CHECK(qs == T(0) ? tau == T(0) || on_limit : std::abs(qs - T(1)) <= T(2) * eps);
    }
}

template <class T>
void fuzz_stick_zone(reader& in) {
    current.entry = "solve_stick_zone";
    const int mode = in.choice(4);
    T tau, bof, bulk = T(0);
    if (mode == 3) {
        // near complete stick: any tau, lambda such that the load is valid
        tau = in.real<T>(T(-1), T(1));
        const T v = in.real<T>(T(0), T(1));
        const T lam =
            (in.flag() ? T(-1) : T(1)) * T(2) / pi_of<T>() * std::atanh(std::abs(tau) * v);
        const bool split = in.flag();
        bof = split ? lam / T(2) : lam;
        bulk = split ? lam - bof : T(0);
    } else {
        bof = in.real<T>(T(-3), T(3));
        bulk = in.flag() ? in.real<T>(T(-1), T(1)) : T(0);
        const fr::load_check<T> lc = fr::classify_load(T(1), bof, bulk);
        if (mode == 0 || !lc.ok()) {
            tau = in.real<T>(T(-1), T(1));
        } else {
            const T L = lc.validity_limit;
            const bool negative = in.flag();
            if (mode == 1) {
                tau = L + (T(1) - L) * in.real<T>(T(0), T(1));
            } else {
                tau = step(L, in.choice(7) - 3);
            }
            if (negative) tau = -tau;
        }
    }
    current.add(tau);
    const fr::load_check<T> c = check_load_rule(tau, bof, bulk);
    fr::stick_zone<T> s{};
    FUZZ_CHECK(accepted([&] { s = fr::solve_stick_zone(tau, bof, bulk); },
                        "fretting::solve_stick_zone", {load_parameter(c, bof)}) == c.ok());
    if (c.ok()) check_zone(s, tau, c.lambda, in);
}

// ------------------------------------------------------------------------- the load boundary

/// tau within a few ulps of the computed validity limit: one rule (equality accepted) in
/// classify_load, solve_stick_zone, the facade, the cycle; zones on the limit inside the contact.
template <class T>
void fuzz_validity_boundary(reader& in) {
    current.entry = "validity limit boundary";
    const T bof = in.real<T>(T(-0.99), T(0.99));
    const T bulk = in.flag() ? in.real<T>(T(-1), T(1)) : T(0);
    const fr::load_check<T> lc = fr::classify_load(T(1), bof, bulk);
    if (!lc.ok()) return;
    const T L = lc.validity_limit;
    const T tau0 = step(L, in.choice(9) - 4);
    const T tau = in.flag() ? -tau0 : tau0;
    current.add(tau);
    if (!(std::abs(tau) <= T(1))) return;
    const fr::load_check<T> c = check_load_rule(tau, bof, bulk);
    FUZZ_CHECK(c.ok() == (std::abs(tau) >= L && (tau != T(0) || L == T(0))));
    fr::stick_zone<T> s{};
    FUZZ_CHECK(accepted([&] { s = fr::solve_stick_zone(tau, bof, bulk); },
                        "fretting::solve_stick_zone", {"tau"}) == c.ok());
    if (c.ok()) check_zone(s, tau, c.lambda, in);
    // the facade at exact units (beta/f = bof, bulk term = eps2, tau = Q/(f P) exactly)
    if (std::abs(bof) < T(1)) {
        std::optional<fr::contact<T>> k;
        const bool built = accepted(
            [&] {
                k = fr::contact<T>::from_constants(T(1), bof, T(2), T(2) * tau, T(1), T(1),
                                                   fr::specimen_bulk_strain<T>{bulk});
            },
            "fretting::contact", {"Q"});
        FUZZ_CHECK(built == c.ok());
        if (built) {
            FUZZ_CHECK(k->tau() == tau && k->bulk_term() == bulk && k->beta_over_f() == bof);
            FUZZ_CHECK(k->stick_lower() >= T(-1) && k->stick_upper() <= T(1));
            FUZZ_CHECK(
                accepted([&] { (void)k->shear(k->stick_lower()); }, "fretting::contact::shear"));
            FUZZ_CHECK(
                accepted([&] { (void)k->slip(k->stick_upper()); }, "fretting::contact::slip"));
        }
    }
    // the facade in general units, without bulk strain: accepted exactly when classify_load
    // accepts its own tau = Q/(f P) and beta/f
    {
        const T A = in.real<T>(T(1e-12), T(1e-9)), f = in.real<T>(T(0.05), T(2));
        const T P = in.real<T>(T(1e-3), T(1e9)), a = in.real<T>(T(1e-9), T(1));
        const T beta = bof * f;
        const T Q = tau * f * P;
        const bool units = finite(A) && A > T(0) && finite(f) && f > T(0) && finite(P) &&
                           P > T(0) && finite(a) && a > T(0) && finite(beta) &&
                           std::abs(beta) < T(1) && finite(Q) && finite(f * P);
        if (units) {
            const bool rule =
                fr::classify_load(fr::detail::force_ratio(Q, f, P), beta / f, T(0)).ok();
            const bool built =
                accepted([&] { (void)fr::contact<T>::from_constants(A, beta, P, Q, a, f); },
                         "fretting::contact");
            if (built != rule) FUZZ_CHECK(rule && fuzz::last.overflow);  // units out of range
        }
    }
    // the cycle: the first-loading limit is classify_load's
    {
        const T t0 = std::abs(tau);
        const fr::cycle_check<T> cc = fr::classify_cycle(t0, bof, bulk);
        const auto same = [](const T& x, const T& y) {
            return x == y || (std::isnan(x) && std::isnan(y));
        };
        FUZZ_CHECK(same(cc.first_loading_limit, L));
        FUZZ_CHECK(same(cc.reversal_limit, fr::classify_load(t0, T(0), bulk).validity_limit));
        // (a limit that rounds to 1 is refused first, as lambda_too_large: the reversal's
        // tanh(pi |S|/2) may where the first loading's is below 1)
        const bool limits = L < T(1) && cc.reversal_limit < T(1);
        if (t0 > T(0) && t0 <= T(1))
            FUZZ_CHECK((cc.status == fr::cycle_status::first_loading_invalid) ==
                       (limits && t0 < L));
    }
}

// ----------------------------------------------------------------------------- materials

template <class T>
void fuzz_materials(reader& in) {
    current.entry = "materials";
    const T E1 = in.real<T>(T(1e3), T(1e12)), nu1 = in.real<T>(T(-1), T(0.5));
    const T E2 = in.real<T>(T(1e3), T(1e12)), nu2 = in.real<T>(T(-1), T(0.5));
    const auto st = in.flag() ? fr::plane_state::plane_stress : fr::plane_state::plane_strain;
    const T sigma = in.real<T>(T(-1e9), T(1e9));
    const fr::material<T> pad{E1, nu1}, spec{E2, nu2};
    const auto nu_ok = [](const T& nu) { return finite(nu) && nu > T(-1) && nu <= T(0.5); };
    const bool ok1 = finite(E1) && E1 > T(0) && nu_ok(nu1);
    const bool ok2 = finite(E2) && E2 > T(0) && nu_ok(nu2);
    const std::initializer_list<const char*> pair = {"pad.E", "pad.nu", "specimen.E", "specimen.nu",
                                                     "pad.E, specimen.E"};
    T k = 0, mu = 0, A = 0, beta = 0, beta_swapped = 0, Ar = 0, br = 0, E = 0;
    FUZZ_CHECK(accepted([&] { k = fr::kappa(nu1, st); }, "fretting::kappa", {"nu"}) == nu_ok(nu1));
    if (nu_ok(nu1)) FUZZ_CHECK(finite(k) && k >= T(1));
    const bool mu_acc =
        accepts([&] { mu = fr::shear_modulus(pad); }, ok1, "fretting::shear_modulus", {"E", "nu"});
    const bool E_acc = accepts([&] { E = fr::material<T>::from_shear_modulus(E1, nu1).E; }, ok1,
                               "fretting::material::from_shear_modulus", {"mu", "nu"});
    const bool A_acc = accepts([&] { A = fr::compliance_A(pad, spec, st); }, ok1 && ok2,
                               "fretting::compliance_A", pair);
    FUZZ_CHECK(accepted([&] { beta = fr::dundurs_beta(pad, spec, st); }, "fretting::dundurs_beta",
                        pair) == (ok1 && ok2));
    FUZZ_CHECK(accepted([&] { beta_swapped = fr::dundurs_beta(spec, pad, st); },
                        "fretting::dundurs_beta", pair) == (ok1 && ok2));
    const bool Ar_acc = accepts([&] { Ar = fr::compliance_A_rigid_pad(spec, st); }, ok2,
                                "fretting::compliance_A_rigid_pad", {"specimen.E", "specimen.nu"});
    FUZZ_CHECK(accepted([&] { br = fr::dundurs_beta_rigid_pad(spec, st); },
                        "fretting::dundurs_beta_rigid_pad", {"specimen.E", "specimen.nu"}) == ok2);
    if (mu_acc) FUZZ_CHECK(finite(mu) && mu > T(0));
    if (E_acc) FUZZ_CHECK(finite(E) && E > T(0));
    if (mu_acc && E_acc) {
        // mu -> E -> mu round trip
        T back = 0;
        if (accepted([&] { back = fr::material<T>::from_shear_modulus(mu, nu1).E; },
                     "fretting::material::from_shear_modulus"))
            FUZZ_CHECK(std::abs(back - E1) <= T(4) * eps_of<T>() * E1 + T(4) * tiny_of<T>());
    }
    if (A_acc) FUZZ_CHECK(finite(A) && A > T(0));
    if (ok1 && ok2) {
        FUZZ_CHECK(finite(beta) && beta > T(-1) && beta < T(1));
        FUZZ_CHECK(std::abs(beta + beta_swapped) <= T(8) * eps_of<T>());  // swapping negates
    }
    if (Ar_acc) FUZZ_CHECK(finite(Ar) && Ar > T(0));
    if (ok2) FUZZ_CHECK(finite(br) && br > T(-1) && br <= T(0));
    // Hooke's law of the bulk load and its inverse
    T eps2 = 0, back = 0;
    const bool s_ok = ok2 && finite(sigma);
    if (accepts([&] { eps2 = fr::bulk_strain_from_stress(spec, st, sigma); }, s_ok,
                "fretting::bulk_strain_from_stress", {"specimen.E", "specimen.nu", "sigma"})) {
        FUZZ_CHECK(finite(eps2) && (eps2 == T(0)) == (sigma == T(0)) &&
                   (eps2 < T(0)) == (sigma < T(0)));
        if (accepted([&] { back = fr::bulk_stress_from_strain(spec, st, eps2); },
                     "fretting::bulk_stress_from_strain", {"eps2"})) {
            // (a subnormal strain carries fewer digits: its granularity, scaled back by E/c)
            const T cst = st == fr::plane_state::plane_strain ? (T(1) - nu2) * (T(1) + nu2) : T(1);
            FUZZ_CHECK(std::abs(back - sigma) <=
                       T(8) * eps_of<T>() * std::abs(sigma) + T(2) * (E2 / cst) * tiny_of<T>());
        }
    }
}

// --------------------------------------------------------------- the (alpha, eps) functions

template <class T>
void fuzz_alpha_eps(reader& in) {
    current.entry = "consistency_residual / tangential_force";
    const T alpha = in.real<T>(T(0), T(1)), eps = in.real<T>(T(-1), T(1));
    const T bof = in.real<T>(T(-3), T(3)), bulk = in.real<T>(T(-1), T(1)),
            qs = in.real<T>(T(-1), T(1));
    const T slack = T(8) * eps_of<T>();
    const bool ae = finite(alpha) && alpha >= T(0) && alpha <= T(1) && finite(eps) &&
                    std::abs(eps) <= (T(1) - alpha) + slack && std::abs(eps) <= T(1);
    const bool ok = ae && finite(bof) && finite(bulk);
    const std::initializer_list<const char*> params = {
        "alpha", "eps", "beta_over_f", "bulk_term", "beta_over_f + bulk_term", "q_sign"};
    T r = 0, r2 = 0, c = 0;
    const char* fn = "fretting::consistency_residual";
    const bool r_acc =
        accepts([&] { r = fr::consistency_residual(alpha, eps, bof, bulk); }, ok, fn, params);
    const bool r2_acc = accepts([&] { r2 = fr::consistency_residual(alpha, eps, bof, bulk, qs); },
                                ok && (qs == T(1) || qs == T(-1)), fn, params);
    FUZZ_CHECK(accepted([&] { c = fr::tangential_force_coefficient(alpha, eps); },
                        "fretting::tangential_force_coefficient", {"alpha", "eps"}) == ae);
    // +-inf where x- or x+ is 0 (alpha = 0, |eps| = 1); never NaN
    if (r_acc) FUZZ_CHECK(!std::isnan(r));
    if (r2_acc) {
        FUZZ_CHECK(!std::isnan(r2));
        if (qs == T(1)) FUZZ_CHECK(r2 == r);
    }
    if (ok && std::abs(bof) + std::abs(bulk) < std::numeric_limits<T>::max() / T(8))
        FUZZ_CHECK(r_acc);
    if (ae) FUZZ_CHECK(finite(c) && c >= T(0) && c <= T(1));
    const bool a_ok = finite(alpha) && alpha >= T(0) && alpha <= T(1);
    T ts = 0, tc = 0, sz = 0;
    FUZZ_CHECK(accepted([&] { ts = fr::tangential_force_similar(alpha); },
                        "fretting::tangential_force_similar", {"alpha"}) == a_ok);
    FUZZ_CHECK(accepted([&] { tc = fr::tangential_force_cylinder(alpha); },
                        "fretting::tangential_force_cylinder", {"alpha"}) == a_ok);
    if (a_ok)
        FUZZ_CHECK(finite(ts) && ts >= T(0) && ts <= T(1) && finite(tc) && tc >= T(0) && tc <= ts);
    const bool t_ok = finite(eps) && std::abs(eps) <= T(1);
    FUZZ_CHECK(accepted([&] { sz = fr::stick_zone_similar(eps); }, "fretting::stick_zone_similar",
                        {"tau"}) == t_ok);
    if (t_ok) FUZZ_CHECK(finite(sz) && sz >= T(0) && sz <= T(1));
}

// ------------------------------------------------------------------ special cases of shear

template <class T>
void fuzz_shear_forms(reader& in) {
    current.entry = "similar_shear / complete_stick_shear / full_slip_shear";
    const T alpha = in.real<T>(T(0), T(1)), xi = in.real<T>(T(-1), T(1)),
            tau = in.real<T>(T(-1), T(1));
    const T bof = in.real<T>(T(-3), T(3)), bulk = in.real<T>(T(-1), T(1));
    T q = 0, c = 0, c2 = 0, u = 0;
    const bool a_ok = finite(alpha) && alpha >= T(0) && alpha <= T(1);
    const bool x_ok = finite(xi) && std::abs(xi) <= T(1);
    FUZZ_CHECK(accepted([&] { q = fr::similar_shear(alpha, xi); }, "fretting::similar_shear",
                        {"alpha", "xi"}) == (a_ok && x_ok));
    if (a_ok && x_ok) {
        FUZZ_CHECK(finite(q) && q >= T(0) && q <= T(1));
        if (std::abs(xi) > alpha) FUZZ_CHECK(q == T(1));
    }
    const bool c_ok = finite(tau) && std::abs(tau) <= T(1) && finite(bof) && finite(bulk) &&
                      finite(xi) && std::abs(xi) < T(1);
    const char* fn = "fretting::complete_stick_shear";
    const std::initializer_list<const char*> params = {"tau", "beta_over_f", "bulk_term", "xi",
                                                       "beta_over_f + bulk_term"};
    // (2 tau/pi + lambda xi)/sqrt(1 - xi^2) may overflow for a huge lambda: refused, saying so
    const bool c_acc =
        accepts([&] { c = fr::complete_stick_shear(tau, bof, bulk, xi); }, c_ok, fn, params);
    const bool c2_ok =
        finite(tau) && std::abs(tau) <= T(1) && finite(bof) && finite(xi) && std::abs(xi) < T(1);
    const bool c2_acc =
        accepts([&] { c2 = fr::complete_stick_shear(tau, bof, xi); }, c2_ok, fn, params);
    if (c_acc) FUZZ_CHECK(finite(c));
    if (c2_acc) FUZZ_CHECK(finite(c2));
    if (c2_acc && bulk == T(0) && c_acc) FUZZ_CHECK(c == c2);
    if (c_ok && std::abs(bof) + std::abs(bulk) < std::numeric_limits<T>::max() / T(1e8))
        FUZZ_CHECK(c_acc);
    FUZZ_CHECK(accepted([&] { u = fr::full_slip_shear(tau); }, "fretting::full_slip_shear",
                        {"tau_sign"}) == (finite(tau) && tau != T(0)));
    if (finite(tau) && tau != T(0)) FUZZ_CHECK(u == (tau > T(0) ? T(1) : T(-1)));
}

template <class T>
void fuzz_full_slip(reader& in) {
    current.entry = "full_slip_slip / full_slip_edge_slip";
    const T eps0 = in.real<T>(T(-1), T(1)), xi = in.real<T>(T(-1), T(1));
    const bool e_ok = finite(eps0) && std::abs(eps0) < T(1);
    const bool x_ok = finite(xi) && std::abs(xi) <= T(1);
    T g = 0, gl = 0, gt = 0;
    fr::edge_slips<T> e{};
    FUZZ_CHECK(accepted([&] { g = fr::full_slip_slip(eps0, xi); }, "fretting::full_slip_slip",
                        {"eps0", "xi"}) == (e_ok && x_ok));
    FUZZ_CHECK(accepted([&] { e = fr::full_slip_edge_slip(eps0); }, "fretting::full_slip_edge_slip",
                        {"eps0"}) == e_ok);
    const T eps = eps_of<T>();
    if (e_ok && x_ok) FUZZ_CHECK(finite(g) && g >= -T(8) * eps);
    if (e_ok) {
        FUZZ_CHECK(finite(e.leading) && finite(e.trailing) && e.leading >= T(0) &&
                   e.trailing >= T(0));
        // eqns (18a), (18b) are eqn (17) at the edges
        gl = fr::full_slip_slip(eps0, T(-1));
        gt = fr::full_slip_slip(eps0, T(1));
        FUZZ_CHECK(std::abs(gl - e.leading) <= T(8) * eps * std::max(T(1), e.leading));
        FUZZ_CHECK(std::abs(gt - e.trailing) <= T(8) * eps * std::max(T(1), e.trailing));
        // the stick point xi = -eps0 does not slip
        FUZZ_CHECK(std::abs(fr::full_slip_slip(eps0, -eps0)) <= T(8) * eps);
    }
}

// -------------------------------------------------------------------------------- worn profile

template <class T>
void fuzz_worn_profile(reader& in) {
    current.entry = "worn_profile";
    const T xi = in.real<T>(T(-1), T(1)), bf = in.real<T>(T(-2), T(2));
    const bool b_ok = finite(bf);
    const bool x_ok = finite(xi) && std::abs(xi) <= T(1);
    T h = 0, hm = 0, sl = 0, ex = 0, mn = 0, dp = 0;
    fr::worn_edges<T> ed{};
    FUZZ_CHECK(accepted([&] { h = fr::worn_profile_at(bf, xi); }, "fretting::worn_profile_at",
                        {"xi", "beta_times_f"}) == (x_ok && b_ok));
    FUZZ_CHECK(accepted([&] { hm = fr::worn_profile_at(-bf, -xi); }, "fretting::worn_profile_at",
                        {"xi", "beta_times_f"}) == (x_ok && b_ok));
    FUZZ_CHECK(accepted([&] { sl = fr::worn_profile_slope_at(bf, xi); },
                        "fretting::worn_profile_slope_at",
                        {"xi", "beta_times_f"}) == (b_ok && finite(xi) && std::abs(xi) < T(1)));
    FUZZ_CHECK(accepted([&] { ex = fr::worn_profile_extremum(bf); },
                        "fretting::worn_profile_extremum", {"beta_times_f"}) == b_ok);
    FUZZ_CHECK(accepted([&] { mn = fr::worn_profile_minimum(bf); },
                        "fretting::worn_profile_minimum", {"beta_times_f"}) == b_ok);
    FUZZ_CHECK(accepted([&] { ed = fr::worn_profile_edges(bf); }, "fretting::worn_profile_edges",
                        {"beta_times_f"}) == b_ok);
    const bool dp_acc = accepts([&] { dp = fr::worn_scar_depth(bf); }, b_ok,
                                "fretting::worn_scar_depth", {"beta_times_f"});
    if (x_ok && b_ok) {
        FUZZ_CHECK(finite(h) && h == hm);  // mirror symmetry, bit for bit
        FUZZ_CHECK(h >=
                   mn - T(8) * eps_of<T>() * (T(1) + std::abs(bf)));  // the extremum is the minimum
    }
    if (b_ok && finite(xi) && std::abs(xi) < T(1)) FUZZ_CHECK(finite(sl));
    if (b_ok) {
        FUZZ_CHECK(finite(ex) && std::abs(ex) <= T(1));
        FUZZ_CHECK(finite(ed.leading) && finite(ed.trailing));
        FUZZ_CHECK(finite(mn) && mn <= T(0));
        // the depth 2 |beta_f| + ... overflows for |beta_f| > max / 2: refused, saying so
        if (dp_acc) FUZZ_CHECK(finite(dp) && dp > T(0));
        if (std::abs(bf) < std::numeric_limits<T>::max() / T(4)) FUZZ_CHECK(dp_acc);
    }
}

// ------------------------------------------------------------------------------------- facade

/// Whether the positive unit u equals prod(num)/prod(den) to 4 ulps (its granularity where it is
/// subnormal), the reference carried as mantissa and exponent (no overflow or underflow).
template <class T>
bool unit_close(const T& u, std::initializer_list<T> num, std::initializer_list<T> den) {
    long double m = 1;
    long e = 0;
    int k = 0;
    for (const T& x : num) {
        m *= std::frexp(static_cast<long double>(x), &k);
        e += k;
        m = std::frexp(m, &k);
        e += k;
    }
    for (const T& x : den) {
        m /= std::frexp(static_cast<long double>(x), &k);
        e -= k;
        m = std::frexp(m, &k);
        e += k;
    }
    if (!(finite(u) && u > T(0))) return false;
    int ue = 0;
    const long double um = std::frexp(static_cast<long double>(u), &ue);
    const long shift = static_cast<long>(ue) - e;
    if (shift < -4 || shift > 4) return false;
    const long double back = std::ldexp(um, static_cast<int>(shift));  // u / 2^e
    // u's own granularity relative to the reference where u is subnormal
    const long double grain =
        u < std::numeric_limits<T>::min()
            ? std::ldexp(static_cast<long double>(tiny_of<T>()) / std::ldexp(1.0L, ue),
                         static_cast<int>(shift))
            : 0.0L;
    return std::fabs(back - m) <= 4 * static_cast<long double>(eps_of<T>()) * m + 2 * grain;
}

template <class T>
void fuzz_contact(reader& in) {
    current.entry = "contact";
    const int form = in.choice(3);  // 0 constants, 1 materials + strain, 2 materials + stress
    const T A = in.real<T>(T(1e-12), T(1e-9)), beta = in.real<T>(T(-0.5), T(0.5));
    const T P = in.real<T>(T(1e-3), T(1e9)), a = in.real<T>(T(1e-9), T(1)),
            f = in.real<T>(T(0.05), T(2));
    const T tau = in.real<T>(T(-1), T(1));
    const bool has_bulk = in.flag();
    const T bulk_in =
        has_bulk ? (form == 2 ? in.real<T>(T(-1e8), T(1e8)) : in.real<T>(T(-1e-3), T(1e-3))) : T(0);
    const T Q = tau * f * P;
    std::optional<fr::contact<T>> oc;
    bool ok;
    const char* fn = "fretting::contact";
    if (form != 0) {
        const fr::material<T> pad{in.real<T>(T(1e9), T(1e12)), in.real<T>(T(-1), T(0.5))};
        const fr::material<T> spec{in.real<T>(T(1e9), T(1e12)), in.real<T>(T(-1), T(0.5))};
        const auto st = in.flag() ? fr::plane_state::plane_stress : fr::plane_state::plane_strain;
        ok = accepted(
            [&] {
                if (form == 2)
                    oc.emplace(pad, spec, st, P, Q, a, f, fr::specimen_bulk_stress<T>{bulk_in});
                else
                    oc.emplace(pad, spec, st, P, Q, a, f, fr::specimen_bulk_strain<T>{bulk_in});
            },
            fn);
        if (ok) {
            FUZZ_CHECK(oc->pad().has_value() && oc->specimen().has_value() &&
                       oc->state().has_value());
            FUZZ_CHECK(oc->bulk_stress().has_value());
            FUZZ_CHECK(*oc->state() == st);
        }
    } else {
        ok = accepted(
            [&] { oc.emplace(fr::contact<T>::from_constants(A, beta, P, Q, a, f, {bulk_in})); },
            fn);
        // the contact must accept what the normalised model accepts (moderate magnitudes)
        const T p0 = P / (T(2) * a);
        const bool moderate = finite(A) && A > T(0) && finite(beta) && std::abs(beta) < T(1) &&
                              finite(P) && P > T(0) && finite(a) && a > T(0) && finite(f) &&
                              f > T(0) && finite(f * P) && finite(p0) && p0 > T(0) && finite(Q) &&
                              finite(bulk_in) && std::abs(Q) <= f * P;
        // (the reference bulk term only where its denominator is representable: the contact
        // forms it as one scaled product, finite where f p0 A alone overflows)
        const T den = f * p0 * A;
        if (moderate && finite(den) && den >= std::numeric_limits<T>::min()) {
            const T bulk = bulk_in / den;
            if (finite(bulk) &&
                fr::classify_load(fr::detail::force_ratio(Q, f, P), beta / f, bulk).ok())
                FUZZ_CHECK(ok || fuzz::last.overflow);
        }
        if (ok) FUZZ_CHECK(!oc->pad().has_value() && !oc->bulk_stress().has_value());
    }
    if (!ok) return;
    const fr::contact<T>& c = *oc;
    const T eps = eps_of<T>();
    // the units against an independent mantissa-exponent product (long double mantissas)
    FUZZ_CHECK(
        unit_close(c.shear_unit(), {c.friction(), c.normal_force()}, {T(2), c.half_width()}));
    FUZZ_CHECK(unit_close(c.slip_unit(), {c.A(), c.friction(), c.normal_force()}, {T(2)}));
    FUZZ_CHECK(unit_close(c.worn_unit(), {c.A(), c.normal_force()}, {T(2)}));
    const T unit = c.full_slip_amplitude();
    const T sg = c.tangential_force() < T(0) ? T(-1) : T(1);
    FUZZ_CHECK(finite(c.tau()) && std::abs(c.tau()) <= T(1));
    FUZZ_CHECK(c.lambda() == c.stick().lambda() && c.tau() == c.stick().tau());
    FUZZ_CHECK(c.stick_lower() <= c.stick_upper());
    FUZZ_CHECK(std::abs(c.stick_lower()) <= c.half_width() * (T(1) + T(4) * eps));
    FUZZ_CHECK(std::abs(c.stick_upper()) <= c.half_width() * (T(1) + T(4) * eps));
    FUZZ_CHECK(finite(c.stick_half_size()) && c.stick_half_size() >= T(0));
    const T ratio = c.slip_ratio();
    FUZZ_CHECK(finite(ratio) && ratio >= T(0) && ratio <= T(1));
    FUZZ_CHECK(ratio == fr::slip_ratio(c.stick()));
    // one sign convention: the facade's residual is the zone's own
    const T res = c.consistency_residual();
    FUZZ_CHECK(!std::isnan(res) && res == fr::consistency_residual(c.stick()));
    {
        const auto e = c.edge_slip();
        FUZZ_CHECK(finite(e.leading) && finite(e.trailing));
        FUZZ_CHECK(finite(c.full_slip_amplitude()) && c.full_slip_amplitude() > T(0));
        FUZZ_CHECK(finite(c.worn_scar_depth()) && c.worn_scar_depth() >= T(0));
        FUZZ_CHECK(finite(c.worn_profile_extremum()) &&
                   std::abs(c.worn_profile_extremum()) <= c.half_width());
    }
    for (int k = 0; k < 2; ++k) {
        const T x = in.real<T>(-c.half_width(), c.half_width());
        const bool inside = finite(x) && std::abs(x) <= c.half_width();
        T q = 0, g = 0, h = 0;
        FUZZ_CHECK(accepted([&] { q = c.shear(x); }, "fretting::contact::shear", {"x"}) == inside);
        FUZZ_CHECK(accepted([&] { g = c.slip(x); }, "fretting::contact::slip", {"x"}) == inside);
        FUZZ_CHECK(accepted([&] { h = c.worn_profile(x); }, "fretting::contact::worn_profile",
                            {"x"}) == inside);
        if (inside) {
            FUZZ_CHECK(finite(q) && sg * q >= T(0) &&
                       std::abs(q) <= c.shear_unit() * (T(1) + T(4) * eps));
            FUZZ_CHECK(finite(g) && sg * g >= -T(8) * eps * std::max(unit, std::abs(g)));
            FUZZ_CHECK(finite(h));
        }
    }
    // Section 4 in SI units
    const bool loaded = c.tangential_force() != T(0);
    fr::contact_edge edge{};
    FUZZ_CHECK(accepted([&] { edge = c.tensile_edge(); }, "fretting::contact::tensile_edge",
                        {"Q"}) == loaded);
    if (loaded)
        FUZZ_CHECK(edge == (c.tangential_force() > T(0) ? fr::contact_edge::trailing
                                                        : fr::contact_edge::leading));
    // a contact from constants with a bulk strain has no bulk stress (no E to convert it)
    const bool no_stress = form == 0 && c.bulk_strain() != T(0);
    const auto fin = [](const fr::stress_state<T>& v) {
        return finite(v.xx) && finite(v.yy) && finite(v.xy);
    };
    {
        const T x = in.real<T>(-T(3) * c.half_width(), T(3) * c.half_width());
        const T y = in.real<T>(T(0), T(3) * c.half_width());
        const bool point =
            finite(x) && finite(y) && y >= T(0) && (y > T(0) || std::abs(x) != c.half_width());
        fr::stress_state<T> st{};
        const bool acc = accepts([&] { st = c.specimen_stress(x, y); }, point && !no_stress,
                                 "fretting::contact::specimen_stress",
                                 {"x", "y", "bulk_strain", "bulk_stress", "f", "x, y"});
        if (acc) FUZZ_CHECK(fin(st));
        T sxx = 0;
        const bool s_acc = accepts([&] { sxx = c.surface_stress_xx(x); },
                                   finite(x) && std::abs(x) != c.half_width() && !no_stress,
                                   "fretting::contact::surface_stress_xx",
                                   {"x", "bulk_strain", "bulk_stress", "f", "x, y"});
        if (s_acc) FUZZ_CHECK(finite(sxx));
    }
    {
        const T cd = in.real<T>(T(1e-6) * c.half_width(), T(1.28) * c.half_width());
        // the member's own limit a N^2/200 (formed as the member forms it)
        const bool c_ok = finite(cd) && cd > T(0) &&
                          cd <= c.half_width() * (T(16) * T(16) / T(200)) && !no_stress;
        fr::stress_intensity<T> k1{}, k2{}, kl{};
        const bool acc1 =
            accepts([&] { k1 = c.template crack_sif<16>(cd); }, c_ok && loaded,
                    "fretting::contact::crack_sif", {"c", "Q", "bulk_strain", "bulk_stress", "f"});
        const bool acc_l =
            accepts([&] { kl = c.template crack_sif<16>(fr::contact_edge::leading, cd); }, c_ok,
                    "fretting::contact::crack_sif", {"c", "bulk_strain", "bulk_stress", "f"});
        if (acc1) {
            FUZZ_CHECK(finite(k1.K_I) && finite(k1.K_II));
            // the default edge is the tensile edge
            FUZZ_CHECK(accepted([&] { k2 = c.template crack_sif<16>(c.tensile_edge(), cd); },
                                "fretting::contact::crack_sif"));
            FUZZ_CHECK(k1.K_I == k2.K_I && k1.K_II == k2.K_II);
        }
        if (acc_l) FUZZ_CHECK(finite(kl.K_I) && finite(kl.K_II));
    }
}

// ------------------------------------------------------------------------------------- batch

/// The batch slip against the scalar slip at one point, to its documented accuracy "a few ulps
/// of its condition" (batch.hpp). Both evaluate the same formulas of u = xi + eps and of the
/// zone's ends -+alpha - eps; they differ in the order of the roundings (the vector log1p,
/// contractions to FMA, which the scalar code may or may not get from the compiler flags). The
/// condition of g at xi is that of these inputs: a relative change eps_mach of the position and
/// of the ends moves g by |dg/dxi| eps_mach (|xi| + |eps| + alpha) (near a stick-zone end
/// g ~ d^(3/2), so this is the relative 1.5 eps_mach (alpha + |eps|)/d of docs/slip.md), and the
/// evaluation itself rounds g relatively: bound = K eps_mach (|g| + |dg/dxi| (|xi| + |eps| +
/// alpha)) + K denorm_min, K = 8: each of the two evaluations is within 4 such units (as the
/// vector shear is within 4 ulps of the scalar one). Where dg/dxi is infinite (|xi| = 1) both
/// evaluate the scalar function.
template <class T>
void check_batch_slip(const fr::stick_zone<T>& s, const T& xi, const T& g, const T& gs) {
    if (g == gs) return;
    const T grad = fr::slip_gradient(s, xi);
    const T scale = std::abs(xi) + std::abs(s.eps()) + s.alpha();
    const T K = T(8);
    const T bound = K * eps_of<T>() * (std::abs(gs) + std::abs(grad) * scale) + K * tiny_of<T>();
    const T err = std::abs(g - gs);
    if (!(err <= bound)) {
        std::fprintf(stderr, "batch g = %a, scalar g = %a, dg/dxi = %a, bound %a\n",
                     static_cast<double>(g), static_cast<double>(gs), static_cast<double>(grad),
                     static_cast<double>(bound));
        fuzz::fail("batch slip within K eps (|g| + |dg/dxi| (|xi| + |eps| + alpha)) of slip",
                   __LINE__);
    }
    fuzz::note_ratio(static_cast<double>(err / bound));
}

template <class T>
void fuzz_batch(reader& in) {
    current.entry = "batch shear / slip";
    const T tau = in.real<T>(T(-1), T(1)), bof = in.real<T>(T(-3), T(3));
    fr::stick_zone<T> s{};
    if (!accepted([&] { s = fr::solve_stick_zone(tau, bof); }, "fretting::solve_stick_zone"))
        return;
    const std::size_t n = static_cast<std::size_t>(in.choice(41));
    std::array<T, 40> xi{};
    const T inf = std::numeric_limits<T>::infinity();
    const T special[] = {
        s.lower(), s.upper(), std::nextafter(s.lower(), -inf), std::nextafter(s.upper(), inf),
        T(-1),     T(1),      std::nextafter(T(-1), T(0)),     std::nextafter(T(1), T(0)),
        -s.eps(),  T(0)};
    std::size_t first_bad = n;
    for (std::size_t i = 0; i < n; ++i) {
        const int how = in.choice(4);
        xi[i] = how == 0 ? special[in.choice(10)] : in.real<T>(T(-1), T(1));
        if (how == 0) current.add(xi[i]);
        if (!(std::abs(xi[i]) <= T(1)) && first_bad == n) first_bad = i;
    }
    const bool all_inside = first_bad == n;
    const std::string bad = "xi[" + std::to_string(first_bad) + "]";
    std::array<T, 40> qs{}, gs{};
    if (all_inside)
        for (std::size_t i = 0; i < n; ++i) {
            qs[i] = fr::shear(s, xi[i]);
            gs[i] = fr::slip(s, xi[i]);
        }
    const fr::batch_kernel kernels[] = {fr::batch_kernel::automatic, fr::batch_kernel::scalar,
                                        fr::batch_kernel::vector128, fr::batch_kernel::avx2,
                                        fr::batch_kernel::avx512};
    constexpr bool vectors = std::is_same_v<T, float> || std::is_same_v<T, double>;
    std::array<T, 40> q128{}, g128{};
    bool have128 = false;
    for (const fr::batch_kernel k : kernels) {
        const bool vector_kernel =
            k != fr::batch_kernel::automatic && k != fr::batch_kernel::scalar;
        const bool runs = !vector_kernel || (vectors && fr::batch_kernel_available(k));
        std::array<T, 40> q{}, g{};
        q.fill(T(7));
        g.fill(T(7));
        const char* bad_name = bad.c_str();
        const bool ok_q = accepted([&] { fr::shear(s, xi.data(), q.data(), n, k); },
                                   "fretting::shear", {runs ? bad_name : "kernel"});
        const bool ok_g = accepted([&] { fr::slip(s, xi.data(), g.data(), n, k); },
                                   "fretting::slip", {runs ? bad_name : "kernel"});
        if (!runs) {  // a kernel this type or CPU does not have is refused, whatever the input
            FUZZ_CHECK(!ok_q && !ok_g);
            continue;
        }
        FUZZ_CHECK(ok_q == all_inside && ok_g == all_inside);
        for (std::size_t i = 0; i < n; ++i) {
            if (!all_inside) {
                FUZZ_CHECK(q[i] == T(7) && g[i] == T(7));  // nothing written
                continue;
            }
            if (!vector_kernel || !vectors) {
                // scalar, or a type without vector kernels: exactly the scalar functions
                if (k == fr::batch_kernel::scalar || !vectors)
                    FUZZ_CHECK(q[i] == qs[i] && g[i] == gs[i]);
            }
            FUZZ_CHECK(ulps(q[i], qs[i]) <= T(4));  // the vector atan2: within 4 ulps (batch.hpp)
            FUZZ_CHECK((g[i] == T(0)) == (gs[i] == T(0)));
            check_batch_slip(s, xi[i], g[i], gs[i]);
        }
        if (!all_inside) continue;
        if (k == fr::batch_kernel::vector128) {
            q128 = q;
            g128 = g;
            have128 = true;
        } else if (vector_kernel && have128) {
            // every vector kernel returns the values of vector128
            for (std::size_t i = 0; i < n; ++i) FUZZ_CHECK(q[i] == q128[i] && g[i] == g128[i]);
        }
        if (k == fr::batch_kernel::automatic) {
            // in place: the same values
            std::array<T, 40> qi = xi, gi = xi;
            fr::shear(s, qi.data(), qi.data(), n, k);
            fr::slip(s, gi.data(), gi.data(), n, k);
            for (std::size_t i = 0; i < n; ++i) FUZZ_CHECK(qi[i] == q[i] && gi[i] == g[i]);
        }
    }
}

// ----------------------------------------------------------------------- specimen stresses

template <class T>
void fuzz_specimen_stress(reader& in) {
    current.entry = "specimen_stress";
    const T tau = in.real<T>(T(-1), T(1)), bof = in.real<T>(T(-3), T(3));
    fr::stick_zone<T> s{};
    if (!accepted([&] { s = fr::solve_stick_zone(tau, bof); }, "fretting::solve_stick_zone"))
        return;
    const T f = in.real<T>(T(0.05), T(2)), xi = in.real<T>(T(-3), T(3)), y = in.real<T>(T(0), T(3));
    const T bulk = in.real<T>(T(-2), T(2));
    const bool point = finite(xi) && finite(y) && y >= T(0) && (y > T(0) || std::abs(xi) != T(1));
    const bool ok = point && finite(f) && f > T(0) && finite(bulk);
    fr::stress_state<T> st{}, st0{}, sp{}, su{}, ss{};
    T sxx = 0, sxx0 = 0;
    const std::initializer_list<const char*> params = {"f", "xi", "y", "bulk_stress"};
    const bool st_acc =
        accepts([&] { st = fr::specimen_stress(s, f, fr::bulk_stress_over_p0<T>{bulk}, xi, y); },
                ok, "fretting::specimen_stress", params);
    const bool st0_acc =
        accepts([&] { st0 = fr::specimen_stress(s, f, xi, y); }, point && finite(f) && f > T(0),
                "fretting::specimen_stress", params);
    FUZZ_CHECK(accepted([&] { sp = fr::specimen_stress_pressure(xi, y); },
                        "fretting::specimen_stress_pressure", {"xi", "y"}) == point);
    FUZZ_CHECK(accepted([&] { su = fr::specimen_stress_uniform_shear(xi, y); },
                        "fretting::specimen_stress_uniform_shear", {"xi", "y"}) == point);
    FUZZ_CHECK(accepted([&] { ss = fr::specimen_stress_shear(s, xi, y); },
                        "fretting::specimen_stress_shear", {"xi", "y"}) == point);
    const bool surface_ok =
        finite(xi) && std::abs(xi) != T(1) && finite(f) && f > T(0) && finite(bulk);
    const bool sxx_acc =
        accepts([&] { sxx = fr::surface_stress_xx(s, f, fr::bulk_stress_over_p0<T>{bulk}, xi); },
                surface_ok, "fretting::surface_stress_xx", params);
    const bool sxx0_acc = accepts([&] { sxx0 = fr::surface_stress_xx(s, f, xi); },
                                  finite(xi) && std::abs(xi) != T(1) && finite(f) && f > T(0),
                                  "fretting::surface_stress_xx", params);
    // finite everywhere (far field, denormal depth under an edge); only f times the shear
    // stress or the sum with bulk_stress may overflow: refused, saying so
    const auto fin = [](const fr::stress_state<T>& v) {
        return finite(v.xx) && finite(v.yy) && finite(v.xy);
    };
    if (point) FUZZ_CHECK(fin(sp) && fin(su) && fin(ss));
    if (st_acc) {
        FUZZ_CHECK(fin(st));
        // the sum of its parts (the same operations)
        FUZZ_CHECK(st.yy == sp.yy + f * ss.yy && st.xy == sp.xy + f * ss.xy);
        FUZZ_CHECK(st.xx == (sp.xx + f * ss.xx) + bulk);
    }
    if (st0_acc) FUZZ_CHECK(fin(st0));
    if (sxx_acc) {
        FUZZ_CHECK(finite(sxx));
        if (y == T(0) && st_acc) FUZZ_CHECK(sxx == st.xx);
    }
    if (sxx0_acc) FUZZ_CHECK(finite(sxx0));
    if (ok && f < std::numeric_limits<T>::max() / T(1e10) &&
        std::abs(bulk) < std::numeric_limits<T>::max() / T(1e10))
        FUZZ_CHECK(st_acc);
    // the tensile edge: trailing for Q > 0, leading for Q < 0, none at Q = 0
    fr::contact_edge edge{};
    FUZZ_CHECK(accepted([&] { edge = fr::tensile_edge(s); }, "fretting::tensile_edge", {"tau"}) ==
               (tau != T(0)));
    if (tau != T(0))
        FUZZ_CHECK(edge == (tau > T(0) ? fr::contact_edge::trailing : fr::contact_edge::leading));
}

// ------------------------------------------------------------------------------------ cracks

template <class T>
const fr::edge_crack_rule<16, T>& rule16() {
    static const auto rule = fr::make_edge_crack_rule<16, T>();
    return rule;
}

template <class T>
void fuzz_crack(reader& in) {
    current.entry = "fretting_crack_sif / edge_crack_sif";
    const auto& rule = rule16<T>();
    const T tau = in.real<T>(T(-1), T(1)), bof = in.real<T>(T(-3), T(3));
    fr::stick_zone<T> s{};
    if (!accepted([&] { s = fr::solve_stick_zone(tau, bof); }, "fretting::solve_stick_zone"))
        return;
    const T f = in.real<T>(T(0.05), T(2)), c = in.real<T>(T(1e-6), T(1.28)),
            bulk = in.real<T>(T(-2), T(2));
    const fr::contact_edge edge =
        in.flag() ? fr::contact_edge::leading : fr::contact_edge::trailing;
    // depths up to N^2/200 = 1.28
    const bool ok_nb = finite(f) && f > T(0) && finite(c) && c > T(0) && c <= T(256) / T(200);
    const bool ok = ok_nb && finite(bulk);
    const char* fn = "fretting::fretting_crack_sif";
    const std::initializer_list<const char*> params = {"f", "c", "bulk_stress", "tau"};
    const T big = std::numeric_limits<T>::max() / T(1e10);
    const bool moderate =
        c > std::numeric_limits<T>::min() * T(1e3) && f < big && std::abs(bulk) < big;
    fr::stress_intensity<T> k{}, kt{}, ke{}, kb{};
    const bool acc = accepts(
        [&] { k = fr::fretting_crack_sif<16>(rule, s, f, fr::bulk_stress_over_p0<T>{bulk}, c); },
        ok && tau != T(0), fn, params);
    const bool acc_e = accepts(
        [&] {
            ke = fr::fretting_crack_sif<16>(rule, s, f, fr::bulk_stress_over_p0<T>{bulk}, edge, c);
        },
        ok, fn, params);
    const bool acc_t = accepts([&] { kt = fr::fretting_crack_sif<16>(rule, s, f, c); },
                               ok_nb && tau != T(0), fn, params);
    const bool acc_b =
        accepts([&] { kb = fr::fretting_crack_sif<16>(rule, s, f, edge, c); }, ok_nb, fn, params);
    // refusals for valid (f, c, bulk) only where c y_k underflows or K overflows
    if (ok && moderate) FUZZ_CHECK(acc_e && acc_b && (tau == T(0) || (acc && acc_t)));
    if (acc) {
        FUZZ_CHECK(finite(k.K_I) && finite(k.K_II));
        const auto same = fr::fretting_crack_sif<16>(rule, s, f, fr::bulk_stress_over_p0<T>{bulk},
                                                     fr::tensile_edge(s), c);
        FUZZ_CHECK(same.K_I == k.K_I &&
                   same.K_II == k.K_II);  // the default edge is the tensile edge
    }
    if (acc_e) FUZZ_CHECK(finite(ke.K_I) && finite(ke.K_II));
    if (acc_t) FUZZ_CHECK(finite(kt.K_I) && finite(kt.K_II));
    if (acc_b) {
        FUZZ_CHECK(finite(kb.K_I) && finite(kb.K_II));
        if (acc_e && bulk == T(0)) FUZZ_CHECK(kb.K_I == ke.K_I && kb.K_II == ke.K_II);
    }
    // the edge crack under a uniform unit stress: K_I = 1.1215 sqrt(pi c) (the rule's error at
    // N = 16 is about 0.4/N^2)
    struct unit_stress {
        T xx, xy;
    };
    const auto uniform = [](const T&) { return unit_stress{T(1), T(0)}; };
    fr::stress_intensity<T> ku{};
    const bool c_ok = finite(c) && c > T(0);
    if (accepted([&] { ku = fr::edge_crack_sif<16, T>(rule, uniform, c); },
                 "fretting::edge_crack_sif", {"c"})) {
        FUZZ_CHECK(c_ok);
        using std::sqrt;
        const T root = sqrt(pi_of<T>()) * sqrt(c);
        FUZZ_CHECK(finite(ku.K_I) && ku.K_II == T(0));
        if (root > T(0) && finite(root) && root > std::numeric_limits<T>::min() * T(1e6))
            FUZZ_CHECK(std::abs(ku.K_I / root - T(1.1215)) <= T(0.01));
    } else {
        FUZZ_CHECK(!c_ok);
    }
}

// ------------------------------------------------------------------------- inverse problems

template <class T>
void fuzz_inverse(reader& in) {
    current.entry = "inverse problems";
    const T A = in.real<T>(T(1e-12), T(1e-9)), beta = in.real<T>(T(-0.5), T(0.5));
    const T P = in.real<T>(T(1e-3), T(1e9)), a = in.real<T>(T(1e-9), T(1));
    const T k = in.real<T>(T(-1), T(1));  // Q/P
    const T eps2 = in.flag() ? in.real<T>(T(-1e-3), T(1e-3)) : T(0);
    const fr::contact_loads<T> l{A, beta, P, k * P, a, eps2};
    const std::initializer_list<const char*> params = {"A", "beta", "P", "Q", "a", "bulk_strain"};
    fr::attainable_range<T> r{}, w{};
    const bool w_ok =
        accepted([&] { w = fr::stick_width_range(l); }, "fretting::stick_width_range", params);
    const bool r_ok =
        accepted([&] { r = fr::slip_amplitude_range(l); }, "fretting::slip_amplitude_range",
                 {"A", "beta", "P", "Q", "a", "bulk_strain", "A, Q"});
    // the same loads, except an amplitude the precision cannot represent
    if (r_ok != w_ok) FUZZ_CHECK(w_ok && fuzz::last.overflow && fuzz::last.parameter == "A, Q");
    const T eps = eps_of<T>();
    const T inf = std::numeric_limits<T>::infinity();
    // The amplitude is monotone in f only to its rounding: two amplitudes, each within about
    // 8 eps (measured against 50 digits: 1.1 eps mid-range, up to 5.8 eps within ulps of the
    // validity limit, long double, A = 1.3e3632, P = 2.8e-4879), compare to 16 eps; and where
    // the bulk term cancels beta the rounding of lambda = beta/f + 2 a eps2/(f P A) (each term
    // rounded, their sum small): an error of about eps (|beta| + |term| - |beta + term|)/f in
    // lambda, 2 eps per unit of it allowed (measured in float next to f = |Q|/P: 43 eps at 223,
    // where the slack is 462 eps).
    T amp_slack = T(16) * eps;
    if (r_ok && eps2 != T(0)) {
        using R = wider_t<T>;
        // (the term as the library forms it: one scaled product without intermediate under- or
        // overflow, finite where the range is accepted)
        const R term = R(fr::detail::scaled_product({eps2, a, T(2)}, {P, A}));
        const R cancel =
            (fuzz::m_abs(R(beta)) + fuzz::m_abs(term) - fuzz::m_abs(R(beta) + term)) / R(r.f_min);
        FUZZ_CHECK(cancel >= R(0));
        amp_slack = T(16) * eps + T(2) * eps * static_cast<T>(cancel);
    }
    if (r_ok) {
        FUZZ_CHECK(r.f_min == w.f_min && r.f_max == w.f_max);
        FUZZ_CHECK(finite(r.f_min) && r.f_min > T(0) && r.f_max >= r.f_min);
        // (up to the rounding of the amplitude where f_max is within a few ulps of f_min)
        FUZZ_CHECK(finite(r.upper) && r.upper >= r.lower * (T(1) - amp_slack) && r.lower >= T(0));
        FUZZ_CHECK(w.lower == T(0) && w.upper <= T(2) * a && w.upper >= T(0));
        // the ends are the contact's own rule: f_min the first f with |Q| <= f P, f_max the
        // largest f classify_load accepts
        const auto contact_ok = [&](const T& f) {
            return accepted(
                [&] { (void)fr::contact<T>::from_constants(A, beta, P, l.Q, a, f, {eps2}); },
                "fretting::contact");
        };
        FUZZ_CHECK(contact_ok(r.f_min) || fuzz::last.overflow);
        FUZZ_CHECK(!contact_ok(std::nextafter(r.f_min, T(0))) ||
                   std::nextafter(r.f_min, T(0)) * P >= std::abs(l.Q));
        if (finite(r.f_max)) {
            FUZZ_CHECK(contact_ok(r.f_max) || fuzz::last.overflow);
            FUZZ_CHECK(!contact_ok(std::nextafter(r.f_max, inf)));
        }
    }
    // edge_slip_amplitude at a friction coefficient of the range, and back
    const T u = in.real<T>(T(0), T(1));
    if (!r_ok) return;
    const T f_hi = finite(r.f_max) ? r.f_max : r.f_min * T(100);
    const T f = r.f_min + (f_hi - r.f_min) * u;
    T amp = 0;
    const bool in_range = finite(f) && f >= r.f_min && f <= r.f_max;
    FUZZ_CHECK(accepted([&] { amp = fr::edge_slip_amplitude(l, f); },
                        "fretting::edge_slip_amplitude", {"f", "A, Q"}) == in_range);
    if (!in_range) return;
    // (the amplitude is monotone in f up to its rounding)
    FUZZ_CHECK(finite(amp) && amp >= r.lower * (T(1) - amp_slack) &&
               amp <= r.upper * (T(1) + amp_slack));
    {
        // the facade at f gives the same tip-to-tip amplitude
        std::optional<fr::contact<T>> c;
        if (accepted(
                [&] { c.emplace(fr::contact<T>::from_constants(A, beta, P, l.Q, a, f, {eps2})); },
                "fretting::contact")) {
            const auto e = c->edge_slip();
            // (a subnormal slip unit of the facade carries its granularity times g)
            const auto gn = fr::edge_slip(c->stick());
            const T grain =
                T(2) * tiny_of<T>() * (T(1) + std::abs(gn.leading) + std::abs(gn.trailing));
            FUZZ_CHECK(std::abs(std::abs(e.leading + e.trailing) - amp) <=
                       T(8) * eps * amp + grain);
        }
    }
    T back = 0;
    const bool b_ok = accepted([&] { back = fr::friction_from_slip_amplitude(l, amp); },
                               "fretting::friction_from_slip_amplitude", {"amplitude", "A, Q"});
    // refused only outside the attainable range (by rounding) or outside the precision
    FUZZ_CHECK(b_ok || amp == T(0) || fuzz::last.overflow || amp < r.lower || amp > r.upper);
    if (b_ok) {
        FUZZ_CHECK(back >= r.f_min && back <= r.f_max);
        // the root brackets the measurement: amplitude decreases with f
        const T d = T(4) * std::sqrt(eps);
        const T f1 = back * (T(1) - d), f2 = back * (T(1) + d);
        // (up to the rounding of the amplitude, where it is flat at that level, and the
        // granularity of the normalised edge slips where they are subnormal: f ~ 1/sqrt(tiny))
        const T noise =
            amp_slack * amp + fr::detail::scaled_product({A, back, P, T(4) * tiny_of<T>()});
        if (f1 >= r.f_min) FUZZ_CHECK(fr::edge_slip_amplitude(l, f1) >= amp - noise);
        if (f2 <= r.f_max) FUZZ_CHECK(fr::edge_slip_amplitude(l, f2) <= amp + noise);
    }
    // the stick width at f and back; the tangential force for that width
    std::optional<fr::contact<T>> c;
    if (!accepted([&] { c.emplace(fr::contact<T>::from_constants(A, beta, P, l.Q, a, f, {eps2})); },
                  "fretting::contact"))
        return;
    const T width = T(2) * a * c->stick().alpha();
    T fw = 0;
    if (accepted([&] { fw = fr::friction_from_stick_width(l, width); },
                 "fretting::friction_from_stick_width", {"width"})) {
        FUZZ_CHECK(fw >= r.f_min && fw <= r.f_max);
        const T d = T(4) * std::sqrt(eps);
        const T f1 = fw * (T(1) - d), f2 = fw * (T(1) + d);
        // the width at f (NaN where the facade refuses f: its units outside the precision)
        const auto width_at = [&](const T& ff) {
            T wd = std::numeric_limits<T>::quiet_NaN();
            (void)accepted(
                [&] {
                    wd = T(2) * a *
                         fr::contact<T>::from_constants(A, beta, P, l.Q, a, ff, {eps2})
                             .stick()
                             .alpha();
                },
                "fretting::contact");
            return wd;
        };
        // alpha's rounding (flat next to alpha = 1), the granularity of a subnormal width
        const T noise = T(8) * eps * T(2) * a + T(4) * tiny_of<T>();
        if (f1 >= r.f_min && f1 <= r.f_max) FUZZ_CHECK(!(width_at(f1) > width + noise));
        if (f2 <= r.f_max) FUZZ_CHECK(!(width_at(f2) < width - noise));
    } else {
        FUZZ_CHECK(width >= w.upper || fuzz::last.overflow);  // only the widest zone itself
    }
    T Qw = 0;
    if (accepted([&] { Qw = fr::tangential_force_for_stick_width(l, f, width); },
                 "fretting::tangential_force_for_stick_width", {"width", "f"})) {
        FUZZ_CHECK(finite(Qw) && Qw >= T(0) && Qw <= f * P);
        std::optional<fr::contact<T>> cw;
        // the contact accepts the force it returns, and gives the width back
        if (accepted(
                [&] { cw.emplace(fr::contact<T>::from_constants(A, beta, P, Qw, a, f, {eps2})); },
                "fretting::contact")) {
            const T al = cw->stick().alpha(), al0 = c->stick().alpha();
            const T floor = std::max(al0, std::sqrt(eps));
            // (a subnormal width 2a alpha carries its granularity)
            const T grain = T(4) * tiny_of<T>() / (T(2) * a);
            FUZZ_CHECK(std::abs(al - al0) <= (T(64) * eps + grain) * (T(1) + T(1) / floor));
        } else {
            FUZZ_CHECK(fuzz::last.overflow);
        }
    }
}

// ---------------------------------------------------------------------------- the cycle

template <class T>
fr::cycle_status expected_cycle_status(const T& tau0, const T& bof, const T& S) {
    const T lambda0 = bof + S;
    if (!finite(tau0)) return fr::cycle_status::tau0_not_finite;
    if (!finite(bof) || !finite(S) || !finite(lambda0)) return fr::cycle_status::lambda_not_finite;
    if (!(tau0 > T(0))) return fr::cycle_status::no_amplitude;
    if (!(tau0 <= T(1))) return fr::cycle_status::pad_slides;
    const T first = fr::classify_load(tau0, bof, S).validity_limit;
    const T reversal = fr::classify_load(tau0, T(0), S).validity_limit;
    if (!(first < T(1)) || !(reversal < T(1))) return fr::cycle_status::lambda_too_large;
    if (tau0 < first) return fr::cycle_status::first_loading_invalid;
    if (tau0 < reversal) return fr::cycle_status::edge_slips_against_load;
    if (tau0 < pi_of<T>() * std::abs(S) / T(2)) return fr::cycle_status::edge_reverses_late;
    return fr::cycle_status::ok;
}

template <class T>
void fuzz_cycle(reader& in) {
    current.entry = "cycle closed forms";
    using R = wider_t<T>;
    const int mode = in.choice(4);
    const T bof = in.real<T>(T(-0.8), T(0.8));
    const T S = in.flag() ? in.real<T>(T(-0.5), T(0.5)) : T(0);
    T tau0;
    if (mode == 0) {
        tau0 = in.real<T>(T(0), T(1));
    } else {
        // on and next to the limits the cycle compares with
        const fr::cycle_check<T> c0 = fr::classify_cycle(T(1), bof, S);
        const T lim[] = {c0.first_loading_limit, c0.bulk_limit, c0.reversal_limit};
        const T base = lim[mode - 1];
        tau0 = finite(base) ? step(base, in.choice(7) - 3) : in.real<T>(T(0), T(1));
        current.add(tau0);
    }
    const fr::cycle_check<T> cc = fr::classify_cycle(tau0, bof, S);
    FUZZ_CHECK(cc.status == expected_cycle_status(tau0, bof, S));
    std::optional<fr::steady_cycle<T>> oc;
    const char* fn = "fretting::solve_steady_cycle";
    FUZZ_CHECK(accepted([&] { oc.emplace(fr::solve_steady_cycle(tau0, bof, S)); }, fn,
                        {"tau0", "beta_over_f", "bulk_term", "beta_over_f + bulk_term"}) ==
               cc.ok());
    if (!cc.ok()) return;
    const fr::steady_cycle<T>& c = *oc;
    const T eps = eps_of<T>();
    FUZZ_CHECK(c.tau0() == tau0 && c.beta_over_f() == bof && c.bulk_term() == S);
    FUZZ_CHECK(c.lower() >= T(-1) && c.upper() <= T(1) && c.lower() <= c.upper());
    FUZZ_CHECK(c.alpha() == c.increment().alpha() && c.eps() == c.increment().eps());
    // the steady zone: alpha* = sqrt(1 - tau0^2)/cosh(pi S/2), eps* = tau0 tanh(pi S/2)
    {
        const R t = R(tau0), lam = R(S);
        const zone_reference<R> z = zone_ref(t, lam);
        const R h = m_pi<R>() * m_abs(lam) / R(2);
        FUZZ_CHECK(m_abs(R(c.alpha()) - z.alpha) <=
                   R(4) * (R(1) + h * m_tanh(h)) * (R(eps) * z.alpha + R(tiny_of<T>())));
        FUZZ_CHECK(m_abs(R(c.eps()) - z.eps_pos) <=
                   R(4) * (R(eps) * m_abs(z.eps_pos) + R(tiny_of<T>())));
    }
    // cyclic slip range, edge ranges, energy
    const auto er = fr::cyclic_edge_slip_range(c);
    const auto e1 = fr::edge_slip(c.increment());
    FUZZ_CHECK(er.leading == T(2) * e1.leading && er.trailing == T(2) * e1.trailing);
    const T scale = std::abs(er.leading) + std::abs(er.trailing);
    const T tol = T(16) * eps * std::max(T(1), scale);
    FUZZ_CHECK(finite(er.leading) && finite(er.trailing) && er.leading >= -tol &&
               er.trailing >= -tol);
    const T W = fr::cycle_energy(c);
    FUZZ_CHECK(finite(W) && W >= T(0));
    {
        const R t = R(tau0), y = m_pi<R>() * R(S) / R(2);
        const R ref =
            R(4) / m_pi<R>() *
            (R(2) * energy_f_reference(t) + energy_h_reference(y) + R(2) * t * t * y * m_tanh(y));
        // the rounding of pi S/2 in the type moves H and the last term by about 2 |y| ulp of them
        const R bound =
            R(32) * R(eps) * (m_abs(ref) + R(4) * (R(1) + m_abs(y)) * m_abs(y) * m_abs(y) * t * t) +
            R(64) * R(tiny_of<T>());
        if (!(m_abs(R(W) - ref) <= bound)) {
            std::fprintf(stderr, "W = %.21Lg, reference %.21Lg\n", static_cast<long double>(W),
                         static_cast<long double>(ref));
            fuzz::fail("cycle_energy against the series in the wider type", __LINE__);
        }
    }
    const T inf = std::numeric_limits<T>::infinity();
    const T points[] = {
        c.lower(), c.upper(), T(-1), T(1), in.real<T>(T(-1), T(1)), std::nextafter(c.upper(), inf)};
    for (const T xi : points) {
        const bool inside = finite(xi) && std::abs(xi) <= T(1);
        T dg = 0;
        FUZZ_CHECK(accepted([&] { dg = fr::cyclic_slip_range(c, xi); },
                            "fretting::cyclic_slip_range", {"xi"}) == inside);
        if (!inside) continue;
        FUZZ_CHECK(finite(dg) && dg >= -tol && dg == T(2) * fr::slip(c.increment(), xi));
        if (c.lower() < xi && xi < c.upper()) FUZZ_CHECK(dg == T(0));
    }
    // the steady branches at a load tau in [-tau0, tau0]
    const int tmode = in.choice(4);
    T tau;
    if (tmode == 0) {
        tau = in.real<T>(-tau0, tau0);
    } else if (tmode == 1) {
        tau = step(-tau0, in.choice(4));  // just after the start of the loading branch
    } else if (tmode == 2) {
        tau = step(tau0, -in.choice(4));  // just after the start of the unloading branch
    } else {
        tau = in.flag() ? tau0 : -tau0;
    }
    current.add(tau);
    const bool t_ok = finite(tau) && std::abs(tau) <= tau0;
    const T xi = in.real<T>(T(-1), T(1));
    const bool x_ok = finite(xi) && std::abs(xi) <= T(1);
    for (const fr::cycle_branch b : {fr::cycle_branch::loading, fr::cycle_branch::unloading}) {
        const T dir = b == fr::cycle_branch::loading ? T(1) : T(-1);
        T dq = 0, dg = 0, q = 0;
        fr::edge_slips<T> loop{};
        FUZZ_CHECK(accepted([&] { dq = fr::steady_shear_increment(c, tau, b, xi); },
                            "fretting::steady_shear_increment", {"tau", "xi"}) == (t_ok && x_ok));
        FUZZ_CHECK(accepted([&] { dg = fr::steady_slip_increment(c, tau, b, xi); },
                            "fretting::steady_slip_increment", {"tau", "xi"}) == (t_ok && x_ok));
        const T start = in.real<T>(T(-1), T(1));
        const bool s_ok = finite(start) && std::abs(start) <= T(1);
        FUZZ_CHECK(accepted([&] { q = fr::steady_shear(c, tau, b, start, xi); },
                            "fretting::steady_shear",
                            {"tau", "xi", "shear_at_start"}) == (t_ok && x_ok && s_ok));
        FUZZ_CHECK(accepted([&] { loop = fr::fretting_loop(c, tau, b); }, "fretting::fretting_loop",
                            {"tau"}) == t_ok);
        if (t_ok && x_ok) {
            FUZZ_CHECK(finite(dq) && dir * dq >= T(0) && dir * dq <= T(2));
            FUZZ_CHECK(finite(dg) && dir * dg >= -tol);
            const bool at_end = tau == (b == fr::cycle_branch::loading ? tau0 : -tau0);
            const bool at_start = tau == -dir * tau0;
            if (at_end) FUZZ_CHECK(dq == dir * T(2) * fr::shear(c.increment(), xi));
            if (at_start) FUZZ_CHECK(dq == T(0) && dg == T(0));
            if (s_ok) FUZZ_CHECK(q == start + dq);
        }
        if (t_ok) {
            FUZZ_CHECK(finite(loop.leading) && finite(loop.trailing));
            FUZZ_CHECK(std::abs(loop.leading) <= std::abs(e1.leading) * (T(1) + T(8) * eps) + tol);
            FUZZ_CHECK(std::abs(loop.trailing) <=
                       std::abs(e1.trailing) * (T(1) + T(8) * eps) + tol);
            if (tau == tau0) FUZZ_CHECK(loop.leading == e1.leading && loop.trailing == e1.trailing);
            if (tau == -tau0)
                FUZZ_CHECK(loop.leading == -e1.leading && loop.trailing == -e1.trailing);
        }
    }
}

// ------------------------------------------------------------------------------- fatigue

/// The rules of the closed-form crack solver of cycle_fatigue::crack (three dense solves: built
/// once per type).
template <class T>
const fr::cycle_crack_rules<64, T>& cycle_rules64() {
    static const auto rules = fr::make_cycle_crack_rules<64, T>();
    return rules;
}

constexpr fr::cycle_state cycle_states[] = {fr::cycle_state::first_max, fr::cycle_state::first_min,
                                            fr::cycle_state::steady_max,
                                            fr::cycle_state::steady_min};

/// cycle_fatigue (zero residual: beta/f = 0 or tau0 = 1) and every member on points read from the
/// input: the refusal rules, finite values, the signs and bounds of the shear, the range as the
/// difference of the steady extremes, the surface stress as the stress at y = 0, the edge
/// asymptote's pressure jump, the Ruiz products, the critical planes' values and angles.
template <class T>
void fuzz_fatigue(reader& in) {
    current.entry = "cycle_fatigue";
    const T eps = eps_of<T>();
    const T tau0 = in.choice(4) == 0 ? T(1) : in.real<T>(T(0), T(1));
    const T S = in.flag() ? in.real<T>(T(-0.5), T(0.5)) : T(0);
    const T bof = in.choice(8) == 0 ? in.real<T>(T(-0.5), T(0.5)) : T(0);
    const T f = in.real<T>(T(0.05), T(2)), b = in.real<T>(T(-2), T(2));
    const fr::cycle_check<T> cc = fr::classify_cycle(tau0, bof, S);
    std::optional<fr::steady_cycle<T>> oc;
    FUZZ_CHECK(accepted([&] { oc.emplace(fr::solve_steady_cycle(tau0, bof, S)); },
                        "fretting::solve_steady_cycle") == cc.ok());
    if (!cc.ok()) return;
    // (near complete stick, tau0 down to the subnormals, every member is checked for values
    // too: alpha rounds to 1 there and the zones' ends lie closer to the edges than the
    // rounding of 1)
    const bool f_ok = finite(f) && f > T(0);
    const bool residual_ok = bof == T(0) || tau0 == T(1);
    std::optional<fr::cycle_fatigue<T>> of;
    const bool built = accepted([&] { of.emplace(fr::solve_cycle_fatigue(*oc, f, {b})); }, nullptr,
                                {"f", "bulk_stress", "beta_over_f"});
    if (!built)
        FUZZ_CHECK(fuzz::last.function == "fretting::cycle_fatigue" ||
                   fuzz::last.function == "fretting::zero_residual");
    // The values are linear in f and b (stresses, K) or quadratic (SWT ~ (f + |b|)^2, the Ruiz
    // products): f and |b| beyond sqrt(max)/1e4 are refused, saying so
    using std::sqrt;
    const T moderate = sqrt(std::numeric_limits<T>::max()) / T(1e4);
    const bool moderate_ok = f <= moderate && std::abs(b) <= moderate;
    FUZZ_CHECK(built == (f_ok && finite(b) && moderate_ok && residual_ok));
    if (!built) return;
    const fr::cycle_fatigue<T>& F = *of;
    FUZZ_CHECK(F.friction() == f && F.bulk_stress() == b);
    const fr::cycle_half<T> h = F.first_unloading();
    FUZZ_CHECK(finite(h.lower) && finite(h.upper) && h.lower >= T(-1) && h.upper <= T(1));
    FUZZ_CHECK(finite(h.energy) && h.energy >= T(0));
    // points a few ulps from an edge in one input of four (where the rounded stick-zone ends
    // matter), otherwise read from the input
    const auto point_near_edges = [&](const T& lo, const T& hi) {
        if (in.choice(4) != 0) return in.real<T>(lo, hi);
        const T v = step(in.flag() ? T(1) : T(-1), in.choice(9) - 4);
        current.add(v);
        return v;
    };
    // tractions and slip at a point of the contact
    const T xi = point_near_edges(T(-1), T(1));
    const bool x_ok = finite(xi) && std::abs(xi) <= T(1);
    for (const fr::cycle_state st : cycle_states) {
        T q = 0;
        FUZZ_CHECK(accepted([&] { q = F.shear(st, xi); }, "fretting::cycle_fatigue::shear",
                            {"xi"}) == x_ok);
        if (!x_ok) continue;
        const bool at_max = st == fr::cycle_state::first_max || st == fr::cycle_state::steady_max;
        // q on the pad has the sign of the load at that state, |q| <= f p0
        FUZZ_CHECK(finite(q) && std::abs(q) <= T(1) && (at_max ? q >= T(0) : q <= T(0)));
    }
    T dg = 0;
    FUZZ_CHECK(accepted([&] { dg = F.slip_range(xi); }, "fretting::cycle_fatigue::slip_range",
                        {"xi"}) == x_ok);
    if (x_ok) FUZZ_CHECK(finite(dg) && dg == fr::cyclic_slip_range(*oc, xi));
    // stresses at a point of the specimen
    const T x = point_near_edges(T(-3), T(3)), y = in.real<T>(T(0), T(3));
    const bool point = finite(x) && finite(y) && y >= T(0) && (y > T(0) || std::abs(x) != T(1));
    const auto fin = [](const fr::stress_state<T>& v) {
        return finite(v.xx) && finite(v.yy) && finite(v.xy);
    };
    const std::initializer_list<const char*> xy = {"xi", "y"};
    fr::stress_state<T> smax{}, smin{}, rng{}, mean{};
    bool ok = accepted([&] { smax = F.stress(fr::cycle_state::steady_max, x, y); },
                       "fretting::cycle_fatigue::stress", xy);
    FUZZ_CHECK(ok == point);
    FUZZ_CHECK(accepted([&] { smin = F.stress(fr::cycle_state::steady_min, x, y); },
                        "fretting::cycle_fatigue::stress", xy) == point);
    FUZZ_CHECK(accepted([&] { rng = F.stress_range(x, y); },
                        "fretting::cycle_fatigue::stress_range", xy) == point);
    FUZZ_CHECK(accepted([&] { mean = F.stress_mean(x, y); }, "fretting::cycle_fatigue::stress_mean",
                        xy) == point);
    if (point) {
        FUZZ_CHECK(fin(smax) && fin(smin) && fin(rng) && fin(mean));
        FUZZ_CHECK(fin(F.stress(fr::cycle_state::first_max, x, y)));
        // the range is the difference of the steady extremes, the mean their average (to the
        // rounding of the stresses: the terms are O(1 + f + |b|), the pressure's cancels)
        const T scale =
            T(4) * (std::abs(smax.xx) + std::abs(smin.xx) + std::abs(smax.yy) + std::abs(smin.yy) +
                    std::abs(smax.xy) + std::abs(smin.xy) + f + std::abs(b) + T(1));
        const T tol = T(16) * eps * scale;
        FUZZ_CHECK(std::abs(rng.xx - (smax.xx - smin.xx)) <= tol);
        FUZZ_CHECK(std::abs(rng.yy - (smax.yy - smin.yy)) <= tol);
        FUZZ_CHECK(std::abs(rng.xy - (smax.xy - smin.xy)) <= tol);
        FUZZ_CHECK(std::abs(mean.xx - (smax.xx + smin.xx) / T(2)) <= tol);
        FUZZ_CHECK(std::abs(mean.yy - (smax.yy + smin.yy) / T(2)) <= tol);
    }
    // the surface: sigma_xx at y = 0, its range and extremes over the cycle
    const bool surf = finite(x) && std::abs(x) != T(1);
    T sxx = 0, sr = 0;
    fr::cycle_range<T> ex{};
    FUZZ_CHECK(accepted([&] { sxx = F.surface_stress_xx(fr::cycle_state::steady_max, x); },
                        "fretting::cycle_fatigue::surface_stress_xx", {"xi"}) == surf);
    FUZZ_CHECK(accepted([&] { sr = F.surface_stress_xx_range(x); },
                        "fretting::cycle_fatigue::stress_range", {"xi"}) == surf);
    FUZZ_CHECK(accepted([&] { ex = F.surface_stress_xx_extremes(x); },
                        "fretting::cycle_fatigue::surface_stress_xx_extremes", {"xi"}) == surf);
    // (also within a few ulps of an edge, e.g. tau0 = 1, S = -0.5, xi = -1 + 1 ulp, where the
    // extremes were -inf, +inf)
    if (surf) {
        FUZZ_CHECK(finite(sxx) && finite(sr) && finite(ex.min) && finite(ex.max) &&
                   ex.min <= ex.max);
        FUZZ_CHECK(sxx == F.stress(fr::cycle_state::steady_max, x, T(0)).xx);
        const T smin0 = F.surface_stress_xx(fr::cycle_state::steady_min, x);
        const T tol = T(64) * eps * (std::abs(sxx) + std::abs(smin0) + f + std::abs(b) + T(1));
        // the turning points lie within the extremes over the cycle
        FUZZ_CHECK(ex.min <= std::min(sxx, smin0) + tol && ex.max >= std::max(sxx, smin0) - tol);
    }
    // the edge asymptotes: c = +-2 f/pi (to the rounding of a subnormal f too), the pressure
    // jump p0 at an extreme, none in the range; finite also where alpha rounds to 1 (near
    // complete stick). Only a zone on its validity limit in the working precision (|tau| =
    // tanh(pi |lambda|/2): it touches the near edge, where the shear no longer jumps) has an
    // infinite regular part there; never NaN.
    const bool on_limit = fr::classify_load(tau0, bof, S).validity_limit == tau0 ||
                          fr::classify_load(tau0, T(0), S).validity_limit == tau0;
    for (const fr::contact_edge e : {fr::contact_edge::leading, fr::contact_edge::trailing}) {
        for (const fr::cycle_state st : cycle_states) {
            const fr::edge_asymptote<T> a = F.edge_stress_xx(st, e);
            FUZZ_CHECK(finite(a.log_coefficient) && !std::isnan(a.inside) &&
                       !std::isnan(a.outside));
            FUZZ_CHECK(std::abs(std::abs(a.log_coefficient) - T(2) * f / pi_of<T>()) <=
                       T(4) * eps * f + T(2) * tiny_of<T>());
            if (on_limit) continue;
            FUZZ_CHECK(finite(a.inside) && finite(a.outside));
            FUZZ_CHECK(std::abs(a.outside - a.inside - T(1)) <=
                       T(4) * eps * (T(1) + std::abs(a.inside)));
            // similar materials without a bulk term: the regular part in closed form, in the
            // wider type, (2/pi) (ln 2 + 2 ln tau0) at the trailing edge of the paper's solution
            // (1 - r^2 = 2 tau0/(1 + tau0) of r = alpha/x+-), of either sign by the state and
            // the edge
            if (bof == T(0) && S == T(0)) {
                using R = wider_t<T>;
                const bool at_max =
                    st == fr::cycle_state::first_max || st == fr::cycle_state::steady_max;
                const R side = e == fr::contact_edge::trailing ? R(1) : R(-1);
                const R reg = R(2) / m_pi<R>() * (m_log(R(2)) + R(2) * m_log(R(tau0)));
                const R want = -R(1) + (at_max ? R(1) : R(-1)) * (R(f) * side * reg + R(b));
                // the terms' magnitudes (the sum cancels where tau0 ~ 0.7: ln 2 + 2 ln tau0 ~ 0):
                // (2/pi) (ln 2 + 2 |ln(1 - r^2)| + 2 ln(1 + r^2)), |ln(1 - r^2)| <= |ln tau0| + 1
                const R terms =
                    R(2) / m_pi<R>() *
                    (m_log(R(2)) + R(2) * (m_abs(m_log(R(tau0))) + R(1)) + R(2) * m_log(R(2)));
                const R scale = R(1) + R(f) * terms + m_abs(R(b));
                if (!(m_abs(R(a.inside) - want) <= R(16) * R(eps) * scale)) {
                    std::fprintf(stderr, "edge regular part %.21Lg, closed form %.21Lg\n",
                                 static_cast<long double>(a.inside),
                                 static_cast<long double>(want));
                    fuzz::fail("edge_stress_xx against (2/pi)(ln 2 + 2 ln tau0)", __LINE__);
                }
            }
        }
        const fr::edge_asymptote<T> r = F.edge_stress_xx_range(e);
        FUZZ_CHECK(finite(r.log_coefficient) && !std::isnan(r.inside));
        if (!on_limit) FUZZ_CHECK(finite(r.inside) && r.inside == r.outside);
    }
    // Ruiz at a point inside the contact
    const bool inner = finite(xi) && std::abs(xi) < T(1);
    fr::ruiz_values<T> rz{};
    FUZZ_CHECK(accepted([&] { rz = F.ruiz(xi); }, "fretting::cycle_fatigue::ruiz", {"xi"}) ==
               inner);
    if (inner) {
        FUZZ_CHECK(finite(rz.sigma) && finite(rz.shear) && finite(rz.slip_range));
        FUZZ_CHECK(rz.sigma >= T(0) && rz.shear >= T(0) && rz.shear <= T(1));
        FUZZ_CHECK(rz.slip_range == F.slip_range(xi));
        FUZZ_CHECK(finite(rz.sigma_shear) && finite(rz.shear_slip) && finite(rz.sigma_shear_slip));
        const T r1 = rz.sigma * rz.shear, r2 = rz.shear * rz.slip_range;
        FUZZ_CHECK(std::abs(rz.sigma_shear - r1) <= T(4) * eps * std::abs(r1));
        FUZZ_CHECK(std::abs(rz.shear_slip - r2) <= T(4) * eps * std::abs(r2));
    }
    // the critical planes
    const T nu = in.real<T>(T(-1), T(0.5));
    const fr::elastic_specimen<T> sp{
        nu, in.flag() ? fr::plane_state::plane_stress : fr::plane_state::plane_strain};
    const bool nu_ok = finite(nu) && nu > T(-1) && nu <= T(0.5);
    const T k = in.real<T>(T(0), T(2)), sy = in.real<T>(T(0.1), T(10));
    const bool fs_ok = nu_ok && finite(k) && k >= T(0) && finite(sy) && sy > T(0);
    fr::critical_plane<T> swt{}, fs{};
    const bool swt_acc = accepted([&] { swt = F.swt(sp, x, y); }, "fretting::cycle_fatigue::swt",
                                  {"specimen.nu", "xi", "y"});
    FUZZ_CHECK(swt_acc == (nu_ok && point));
    // k and sigma_y over their whole ranges: where Delta gamma/2 (1 + k sigma_n,max/sigma_y)
    // overflows, refused naming k ("overflows")
    const bool fs_acc = accepts(
        [&] {
            fs = F.fatemi_socie(sp, {k, sy}, x, y);
        },
        fs_ok && point, "fretting::cycle_fatigue::fatemi_socie",
        {"specimen.nu", "k", "yield_stress", "xi", "y"});
    if (!fs_acc && fs_ok && point) FUZZ_CHECK(fuzz::last.parameter == "k");
    const T pi = pi_of<T>();
    // (the planes over the whole accepted range of f and b, up to sqrt(max)/1e4)
    // SWT takes max(0, sigma_n,max): >= 0. Fatemi-Socie's factor 1 + k sigma_n,max/sigma_y is
    // negative where the plane's normal stress is compressive beyond sigma_y/k (the pressure p0
    // at the surface with k = 0.8, sigma_y = 0.1 p0): any sign.
    for (const auto& [acc, pl, nonnegative] :
         {std::tuple<bool, fr::critical_plane<T>, bool>{swt_acc, swt, true}, {fs_acc, fs, false}}) {
        if (!acc) continue;
        if (!(finite(pl.value) && (!nonnegative || pl.value >= T(0)) && finite(pl.angle)))
            std::fprintf(stderr, "critical plane: value %Lg, angle %Lg\n",
                         static_cast<long double>(pl.value), static_cast<long double>(pl.angle));
        FUZZ_CHECK(finite(pl.value) && (!nonnegative || pl.value >= T(0)) && finite(pl.angle) &&
                   pl.angle >= T(0) && pl.angle < pi + T(4) * eps);
        FUZZ_CHECK(finite(pl.normal_stress_max) && finite(pl.strain_amplitude) &&
                   pl.strain_amplitude >= T(0));
    }
    // the scans along the surface and the crack (slow: one input in eight)
    if (in.choice(8) != 0) return;
    const T d = in.flag() ? in.real<T>(T(1e-6), T(0.25)) : step(eps, in.choice(5) - 1);
    current.add(d);
    // down to the machine epsilon (below it 1 -+ d rounds towards the edges: refused)
    const bool d_ok = finite(d) && d >= eps && d <= T(0.25);
    fr::surface_peak<T> pk{};
    FUZZ_CHECK(accepted([&] { pk = F.largest_tensile_stress(d); },
                        "fretting::cycle_fatigue::largest_tensile_stress",
                        {"edge_distance"}) == d_ok);
    if (d_ok) {
        FUZZ_CHECK(finite(pk.value) && finite(pk.position) && std::abs(pk.position) <= T(2));
        // no farther than d from an edge (a little slack for the rounding of 1 -+ d)
        FUZZ_CHECK(std::abs(std::abs(pk.position) - T(1)) >= d * (T(1) - T(8) * eps) - T(4) * eps);
        const fr::ruiz_maxima<T> rm = F.ruiz_max(d);
        FUZZ_CHECK(finite(rm.sigma_shear.value) && finite(rm.shear_slip.value) &&
                   finite(rm.sigma_shear_slip.value));
        FUZZ_CHECK(rm.sigma_shear.value >= T(0) && rm.shear_slip.value >= -T(16) * eps);
    }
    const T c = in.real<T>(T(1e-3), T(2));
    const bool c_ok = finite(c) && c > T(0) && c <= T(64) * T(64) / T(200);
    fr::cycle_crack<T> ck{};
    const fr::contact_edge edge =
        in.flag() ? fr::contact_edge::leading : fr::contact_edge::trailing;
    const bool ck_acc = accepted([&] { ck = F.crack(cycle_rules64<T>(), edge, c); },
                                 "fretting::cycle_fatigue::crack", {"c"});
    if (c_ok && c > T(1e-3)) FUZZ_CHECK(ck_acc);
    // (near complete stick too: long double tau0 = 1.1e-4803 gave cycle_min.K_I >
    // cycle_max.K_I where the cycle's range lies below the rounding of K)
    if (ck_acc) {
        const auto fe = [](const fr::sif_estimate<T>& v) {
            return finite(v.K_I) && finite(v.K_II) && finite(v.K_I_error) && finite(v.K_II_error) &&
                   v.K_I_error >= T(0) && v.K_II_error >= T(0);
        };
        FUZZ_CHECK(fe(ck.first_max) && fe(ck.steady_max) && fe(ck.steady_min) && fe(ck.cycle_max) &&
                   fe(ck.cycle_min));
        FUZZ_CHECK(ck.depth == c && ck.edge == edge);
        FUZZ_CHECK(ck.cycle_min.K_I <= ck.cycle_max.K_I && ck.cycle_min.K_II <= ck.cycle_max.K_II);
        FUZZ_CHECK(finite(ck.delta_K_I) && ck.delta_K_I >= T(0) && finite(ck.delta_K_II) &&
                   ck.delta_K_II >= T(0));
        FUZZ_CHECK(finite(ck.open_delta_K_I));
    }
}

/// contact_cycle: the cycle of a facade built from materials or constants (moderate units; the
/// normalised functions carry the extremes), the refusal rule (Q > 0, classify_cycle, a bulk
/// strain needs materials, beta/f = 0 for the zero residual) and its members in SI units.
template <class T>
void fuzz_contact_cycle(reader& in) {
    current.entry = "contact_cycle";
    const bool materials = in.flag();
    const T P = in.real<T>(T(1e2), T(1e7)), a = in.real<T>(T(1e-5), T(1e-2)),
            f = in.real<T>(T(0.1), T(1.5));
    const T tau = in.real<T>(T(-0.2), T(1));
    const T Q = tau * f * P;
    std::optional<fr::contact<T>> oc;
    if (materials) {
        const T E = in.real<T>(T(5e10), T(4e11)), nu = in.real<T>(T(0), T(0.5));
        const bool same = in.flag();  // similar materials: beta = 0
        const fr::material<T> pad{same ? E : in.real<T>(T(5e10), T(4e11)),
                                  same ? nu : in.real<T>(T(0), T(0.5))};
        const fr::material<T> spec{E, nu};
        const T sigma = in.flag() ? in.real<T>(T(-3e8), T(3e8)) : T(0);
        if (!accepted(
                [&] {
                    oc.emplace(pad, spec, fr::plane_state::plane_strain, P, Q, a, f,
                               fr::specimen_bulk_stress<T>{sigma});
                },
                "fretting::contact"))
            return;
    } else {
        const T A = in.real<T>(T(1e-12), T(1e-10)),
                beta = in.flag() ? in.real<T>(T(-0.3), T(0.3)) : T(0);
        const T eps2 = in.flag() ? in.real<T>(T(-1e-4), T(1e-4)) : T(0);
        if (!accepted(
                [&] { oc.emplace(fr::contact<T>::from_constants(A, beta, P, Q, a, f, {eps2})); },
                "fretting::contact"))
            return;
    }
    const fr::contact<T>& c = *oc;
    // the SI members are products of the units of the contact and normalised values: checked for
    // finite values where the units are moderate (the ranges read above)
    const auto in_range = [](const T& v, const T& lo, const T& hi) { return v >= lo && v <= hi; };
    const bool moderate = in_range(P, T(1e2), T(1e7)) && in_range(a, T(1e-5), T(1e-2)) &&
                          in_range(f, T(0.1), T(1.5)) && in_range(c.A(), T(1e-13), T(1e-9)) &&
                          std::abs(c.bulk_strain()) <= T(1e-2);
    const fr::cycle_check<T> cc = fr::classify_cycle(c.tau(), c.beta_over_f(), c.bulk_term());
    // (f and |bulk stress|/p0 up to sqrt(max)/1e4, as cycle_fatigue)
    using std::sqrt;
    const T big = sqrt(std::numeric_limits<T>::max()) / T(1e4);
    const T b_over_p0 = c.bulk_stress() ? *c.bulk_stress() / c.p0() : T(0);
    const bool valid = c.tangential_force() > T(0) && cc.ok() &&
                       (c.beta_over_f() == T(0) || c.tau() == T(1)) &&
                       (c.bulk_strain() == T(0) || c.specimen().has_value()) &&
                       (!cc.ok() || (f <= big && std::abs(b_over_p0) <= big));
    std::optional<fr::contact_cycle<T>> ok;
    const bool built = accepted([&] { ok.emplace(c); }, nullptr,
                                {"Q", "tau0", "beta_over_f", "bulk_term", "beta_over_f + bulk_term",
                                 "bulk_strain", "f", "bulk_stress"});
    if (!built)
        FUZZ_CHECK(fuzz::last.function == "fretting::contact_cycle" ||
                   fuzz::last.function == "fretting::zero_residual");
    FUZZ_CHECK(built == valid);
    if (!built || !moderate) return;
    const fr::contact_cycle<T>& k = *ok;
    const T eps = eps_of<T>();
    FUZZ_CHECK(k.amplitude() == c.tangential_force());
    FUZZ_CHECK(k.stick_lower() <= k.stick_upper() &&
               std::abs(k.stick_lower()) <= a * (T(1) + T(4) * eps) &&
               std::abs(k.stick_upper()) <= a * (T(1) + T(4) * eps));
    const auto er = k.edge_slip_range();
    FUZZ_CHECK(finite(er.leading) && finite(er.trailing) && finite(k.energy_per_cycle()) &&
               k.energy_per_cycle() >= T(0));
    const T x = in.real<T>(-a, a);
    const bool inside = finite(x) && std::abs(x) <= a;
    T q = 0, dg = 0;
    FUZZ_CHECK(accepted([&] { q = k.shear(fr::cycle_state::steady_max, x); },
                        "fretting::contact_cycle::shear", {"x"}) == inside);
    FUZZ_CHECK(accepted([&] { dg = k.slip_range(x); }, "fretting::contact_cycle::slip_range",
                        {"x"}) == inside);
    if (inside) {
        FUZZ_CHECK(finite(q) && q >= T(0) && q <= c.shear_unit() * (T(1) + T(4) * eps));
        FUZZ_CHECK(finite(dg) && dg >= -T(16) * eps * (c.slip_unit() + std::abs(dg)));
    }
    const T xs = in.real<T>(-T(3) * a, T(3) * a), y = in.real<T>(T(0), T(3) * a);
    // every finite point (x/a, y/a overflowing: the far field, as contact takes it) but the
    // surface at the edges, also where y/a underflows under an edge
    const bool point = finite(xs) && finite(y) && y >= T(0) && (y > T(0) || std::abs(xs) != a) &&
                       !(!(y / a > T(0)) && std::abs(xs) == a);
    fr::stress_state<T> st{};
    FUZZ_CHECK(accepted([&] { st = k.stress(fr::cycle_state::first_max, xs, y); },
                        "fretting::contact_cycle::stress", {"x", "y"}) == point);
    if (point) FUZZ_CHECK(finite(st.xx) && finite(st.yy) && finite(st.xy));
    fr::critical_plane<T> sw{};
    const bool swt_acc = accepted([&] { sw = k.swt(xs, y); }, "fretting::contact_cycle::swt",
                                  {"x", "y", "specimen"});
    FUZZ_CHECK(swt_acc == (point && c.specimen().has_value()));
    if (swt_acc) FUZZ_CHECK(finite(sw.value) && sw.value >= T(0));
    fr::stress_state<T> rg{};
    FUZZ_CHECK(accepted([&] { rg = k.stress_range(xs, y); },
                        "fretting::contact_cycle::stress_range", {"x", "y"}) == point);
    if (point) FUZZ_CHECK(finite(rg.xx) && finite(rg.yy) && finite(rg.xy));
    // the scans, in metres: edge distances down to a epsilon
    if (in.choice(8) != 0) return;
    const T d = in.flag() ? in.real<T>(T(1e-6) * a, a / T(4)) : a * step(eps, in.choice(5) - 1);
    current.add(d);
    const bool d_ok = finite(d) && d > T(0) && d <= a / T(4) && d / a >= eps;
    fr::surface_peak<T> pk{};
    FUZZ_CHECK(accepted([&] { pk = k.largest_stress_range(d); },
                        "fretting::contact_cycle::largest_stress_range",
                        {"edge_distance"}) == d_ok);
    if (d_ok)
        FUZZ_CHECK(finite(pk.value) && pk.value >= T(0) &&
                   std::abs(pk.position) <= T(2) * a * (T(1) + T(4) * eps));
}

// ------------------------------------------------------------------------------- dispatch

template <class T>
void run(int entry, reader& in) {
    current.type = fuzz::type_name<T>();
    switch (entry) {
        case 0:
            fuzz_materials<T>(in);
            break;
        case 1:
            fuzz_stick_zone<T>(in);
            break;
        case 2:
            fuzz_alpha_eps<T>(in);
            break;
        case 3:
            fuzz_shear_forms<T>(in);
            break;
        case 4:
            fuzz_full_slip<T>(in);
            break;
        case 5:
            fuzz_worn_profile<T>(in);
            break;
        case 6:
            fuzz_contact<T>(in);
            break;
        case 7:
            fuzz_batch<T>(in);
            break;
        case 8:
            fuzz_specimen_stress<T>(in);
            break;
        case 9:
            fuzz_crack<T>(in);
            break;
        case 10:
            fuzz_validity_boundary<T>(in);
            break;
        case 11:
            fuzz_inverse<T>(in);
            break;
        case 12:
            fuzz_cycle<T>(in);
            break;
        case 13:
            fuzz_fatigue<T>(in);
            break;
        default:
            fuzz_contact_cycle<T>(in);
            break;
    }
}

#if defined(FRETTING_FUZZ_FAST)
// The fast target (fuzz_public_api_fast): every entry but the two of the fatigue quantities,
// cycle_fatigue and its facade contact_cycle, whose critical-plane searches and scans take 1 to
// 18 ms per accepted input, 30 to 200 times the mean of the others; the full target fuzzes them.
// The entry is the first byte modulo 13. Long double for one input in eight (bits 5-7 equal to
// 2) instead of a quarter: its entries took 70 % of the rest of the time (the inverse problems'
// walks, the contact's crack rule, the cycle); float for 1, 3, 5, double for 0, 4, 6, 7.
constexpr int entries = 13;
int entry_of(std::uint8_t first) {
    return (first & 31) % entries;
}
int precision_of(std::uint8_t first) {
    const int v = first >> 5;
    return v == 2 ? 2 : (v % 2 == 1 ? 1 : 0);
}
#else
constexpr int entries = 15;
int entry_of(std::uint8_t first) {
    return (first & 31) % entries;
}
int precision_of(std::uint8_t first) {
    return (first >> 5) % 3;
}
#endif

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    reader in(data, size);
    current = fuzz::trace{};
    const std::uint8_t first = in.byte();
    const int entry = entry_of(first);
    switch (precision_of(first)) {
        case 0:
            run<double>(entry, in);
            break;
        case 1:
            run<float>(entry, in);
            break;
        default:
            run<long double>(entry, in);
            break;
    }
    fuzz::print_trace();
    return 0;
}
