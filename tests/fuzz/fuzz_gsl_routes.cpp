// libFuzzer harness of the numerical routes of fretting::gsl (docs/robustness.md, "Fuzzing"):
// the paper's integral equations by GSL quadrature and root finding, against the closed forms
// of the core. GSL works in double, so the routes exist in double only. The first byte picks
// the entry (modulo the number of entries); the real arguments are read as in fuzz_common.hpp.
//
// For every call: bad input is refused with fretting::input_error naming the route (checked
// both ways where the rule is the core's: classify_load, the pad positions, the points of the
// specimen); any other exception (also fretting::gsl::gsl_error) is a finding, as are a NaN and
// a route value farther from the closed form than its own error estimate allows:
//   |route - closed| <= 100 abserr + 1e-8 (scaled by the size of the quantity where it is not
//   O(1)),
// the floor 1e-8 being far above the routes' tolerances (1e-12 to 1e-13 relative) and far below
// any defect of a formula (the closed forms are correct to a few ulps of their condition). Each
// call costs 0.1-10 ms (the cycle route more): the harness is run for a bounded time.
#include "fuzz_common.hpp"

#include <fretting/fretting.hpp>
#include <fretting/gsl.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>

namespace fr = fretting;
namespace fg = fretting::gsl;
using fuzz::accepted;
using fuzz::current;
using fuzz::finite;
using fuzz::reader;

namespace {

constexpr double eps_d = std::numeric_limits<double>::epsilon();

/// |route - closed| within the route's own estimate (times 100) plus the floor 1e-8 scale.
void check_close(double route, double abserr, double closed, double scale, const char* what,
                 int line) {
    const double err = std::abs(route - closed);
    const double bound = 100 * abserr + 1e-8 * std::max(1.0, scale);
    if (!(finite(route) && err <= bound)) {
        std::fprintf(stderr, "%s: route %.17g (abserr %.3g), closed form %.17g, bound %.3g\n", what,
                     route, abserr, closed, bound);
        fuzz::fail("the route agrees with the closed form within its error estimate", line);
    }
}
#define CHECK_CLOSE(route, abserr, closed, scale) \
    check_close((route), (abserr), (closed), (scale), #route, __LINE__)

/// GSL failures (gsl_error: a quadrature or root finder that did not reach its tolerance) on
/// valid input: the documented way a route reports that it could not converge, not a refusal.
/// They are counted, the first few printed with their inputs (FRETTING_FUZZ_STATS=1: the count
/// at exit), and the call's values are not checked.
struct gsl_failures {
    long count = 0;
    long calls = 0;
    // per route: the calls and the gsl_error among them (a few dozen routes at most)
    struct tally {
        const char* route;
        long calls, errors;
    };
    std::array<tally, 32> routes{};
    std::size_t n_routes = 0;
    tally& of(const char* route) {
        for (std::size_t i = 0; i < n_routes; ++i)
            if (std::strcmp(routes[i].route, route) == 0) return routes[i];
        if (n_routes < routes.size()) routes[n_routes++] = {route, 0, 0};
        return routes[n_routes - 1];  // (the last entry collects any beyond 32)
    }
    // periodic cycle runs with a steady stick zone other than the closed form's that describes
    // the same state (the traction at the friction limit with no slip increment in between)
    long cycle_zone = 0;
    long cycle_runs = 0;
};
gsl_failures failures;
void print_failures() {
    std::fprintf(stderr, "fuzz_gsl_routes: %ld gsl_error of %ld route calls on valid input\n",
                 failures.count, failures.calls);
    for (std::size_t i = 0; i < failures.n_routes; ++i)
        std::fprintf(stderr, "fuzz_gsl_routes:   %s: %ld gsl_error of %ld calls\n",
                     failures.routes[i].route, failures.routes[i].errors, failures.routes[i].calls);
    std::fprintf(stderr,
                 "fuzz_gsl_routes: %ld of %ld periodic cycle runs with a steady zone other than "
                 "the closed form's, the same state (the traction at the friction limit)\n",
                 failures.cycle_zone, failures.cycle_runs);
}
/// FRETTING_FUZZ_STATS set: the counts at exit and the first 20 gsl_error with their inputs
/// (FRETTING_FUZZ_STATS=all: every one).
bool stats_on() {
    static const bool on = [] {
        const bool set = std::getenv("FRETTING_FUZZ_STATS") != nullptr;
        if (set) std::atexit(print_failures);
        return set;
    }();
    return on;
}
bool print_all() {
    static const bool all = [] {
        const char* v = std::getenv("FRETTING_FUZZ_STATS");
        return v != nullptr && std::strcmp(v, "all") == 0;
    }();
    return all;
}
/// Runs a route: true if it returned, false if it threw gsl_error (recorded under `route`); an
/// input_error or any other exception propagates to accepted().
template <class F>
bool converged(const char* route, F&& call) {
    const bool stats = stats_on();
    ++failures.calls;
    gsl_failures::tally& t = failures.of(route);
    ++t.calls;
    try {
        call();
        return true;
    } catch (const fg::gsl_error& e) {
        ++t.errors;
        if ((++failures.count <= 20 || print_all()) && stats) {
            std::fprintf(stderr, "gsl_error in %s (%s): %s\n  args:", route, current.entry,
                         e.what());
            for (std::size_t i = 0; i < current.count; ++i)
                std::fprintf(stderr, " %.17Lg", current.args[i]);
            std::fprintf(stderr, "\n");
        }
        return false;
    }
}

/// Runs a route that must converge on valid input (the quadratures of the slip, the stresses and
/// eqns (8), (12): their gsl_error on valid input were findings, fixed): a gsl_error is a
/// failure. Counted like converged; returns true.
template <class F>
bool must_converge(const char* route, F&& call) {
    (void)stats_on();
    ++failures.calls;
    ++failures.of(route).calls;
    try {
        call();
    } catch (const fg::gsl_error& e) {
        std::fprintf(stderr, "gsl_error in %s: %s\n", route, e.what());
        fuzz::fail("the route converges on valid input (no gsl_error)", __LINE__);
    }
    return true;
}

/// A load (tau, beta/f, bulk term) read from the input: often valid, near the validity limit,
/// near complete stick, or any value at all.
struct load {
    double tau, bof, bulk;
};
load read_load(reader& in) {
    const int mode = in.choice(4);
    const double bof = in.real(-2.0, 2.0);
    const double bulk = in.flag() ? in.real(-0.5, 0.5) : 0.0;
    double tau;
    const fr::load_check<double> c1 = fr::classify_load(1.0, bof, bulk);
    if (mode == 0 || !c1.ok()) {
        tau = in.real(-1.0, 1.0);
    } else {
        const double L = c1.validity_limit;
        const double u = in.real(0.0, 1.0);
        tau = mode == 1   ? L + (1 - L) * u
              : mode == 2 ? fuzz::step(L, in.choice(5))
                          : L + (1 - L) * u * u * u;
        if (in.flag()) tau = -tau;
        current.add(tau);
    }
    return {tau, bof, bulk};
}

/// The quadratures of the slip, the shear and the stresses resolve stick zones that keep a
/// distance from the contact edges: the slip and eqn (8), (12) routes are fuzzed for |tau| >= L +
/// 1e-6 (1 - L), alpha >= 1e-6 (on the validity limit itself GSL may report a singularity,
/// gsl_error GSL_ESING, e.g. slip_route at tau = validity_limit(1.131) = 0.9443 at a stick-zone
/// end) and a near-side gap 1 - |eps| - alpha >= 1e-10: eqns (8), (12) take (alpha, eps), whose
/// rounding leaves the gap an absolute error of about eps_d, and the shear of eqn (8) next to
/// the edge is sensitive to it like gap^-1/2 (lambda = -2.439: route - closed form 6.7e-11 at a
/// gap of 2.4e-10, 1.1e-9 at 2.4e-12, 1.3e-8 at 2.3e-14, with abserr 4e-14 throughout; the
/// closed form in double and long double agree to 1.3e-14 there). The stick-zone route is
/// fuzzed on the limit too.
bool resolvable(const load& l) {
    const fr::load_check<double> c = fr::classify_load(l.tau, l.bof, l.bulk);
    if (!c.ok()) return false;
    const double L = c.validity_limit, t = std::abs(l.tau);
    const fr::stick_zone<double> s = fr::solve_stick_zone(l.tau, l.bof, l.bulk);
    return t >= L + 1e-6 * (1 - L) && s.alpha() >= 1e-6 &&
           1 - std::abs(s.eps()) - s.alpha() >= 1e-10;
}

/// The gaps of the positive problem, gm = 1 - eps - alpha, gp = 1 + eps - alpha, of a valid load
/// with their relative accuracy (1 -+ eps - alpha from a rounded eps and alpha would carry an
/// absolute error of about eps_d): with |tau| = cos a, L = cos b the near-side gap is
/// 1 - cos(a - b) = (|tau| - L)^2 / (1 - |tau| L + sqrt((1 - tau^2)(1 - L^2))), |tau| - L exact,
/// the far side (|tau| + L)^2 / (1 + |tau| L + sqrt(...)); the near side is gp for lambda < 0.
struct zone_gaps {
    double gm, gp;
};
zone_gaps gaps_of(const load& l) {
    const fr::load_check<double> c = fr::classify_load(l.tau, l.bof, l.bulk);
    const double t = std::abs(l.tau), L = c.validity_limit;
    const double root = std::sqrt((1 - t) * (1 + t) * ((1 - L) * (1 + L)));
    const double d = (t - L) * (t - L) / (((1 - t) + t * (1 - L)) + root);
    const double D = (t + L) * (t + L) / ((1 + t * L) + root);
    return c.lambda < 0 ? zone_gaps{D, d} : zone_gaps{d, D};
}

/// With the gaps given (gsl::shear_route_gaps, tangential_force_quadrature_gaps,
/// specimen_stress_quadrature_gaps) the routes keep their accuracy up to the validity limit: all
/// valid loads with alpha >= 1e-6 (near full slip the zone is narrower than the routes' grids).
bool resolvable_with_gaps(const load& l) {
    if (!fr::classify_load(l.tau, l.bof, l.bulk).ok()) return false;
    return fr::solve_stick_zone(l.tau, l.bof, l.bulk).alpha() >= 1e-6;
}

// ----------------------------------------------------------------------------- stick zone

void fuzz_stick_zone_route(reader& in) {
    current.entry = "gsl::solve_stick_zone_route";
    const load l = read_load(in);
    const fr::load_check<double> c = fr::classify_load(l.tau, l.bof, l.bulk);
    std::optional<fg::route_stick_zone> r;
    bool conv = true;
    FUZZ_CHECK(accepted(
                   [&] {
                       conv = converged("solve_stick_zone_route", [&] {
                           r = fg::solve_stick_zone_route(l.tau, l.bof, l.bulk);
                       });
                   },
                   "fretting::gsl::solve_stick_zone_route",
                   {"tau", "beta_over_f", "bulk_term", "beta_over_f + bulk_term"}) == c.ok());
    if (!c.ok() || !conv) return;
    const fr::stick_zone<double> s = fr::solve_stick_zone(l.tau, l.bof, l.bulk);
    FUZZ_CHECK(finite(r->alpha_abserr) && finite(r->eps_abserr) && r->alpha_abserr >= 0);
    CHECK_CLOSE(r->alpha, r->alpha_abserr, s.alpha(), 1.0);
    CHECK_CLOSE(r->eps, r->eps_abserr, s.eps(), 1.0);
    FUZZ_CHECK(r->alpha >= 0 && r->alpha <= 1 && std::abs(r->eps) <= 1 - r->alpha + 4 * eps_d);
}

// The quadratures of eqns (8), (10a), (12) at (alpha, eps) of a solved zone, and the other
// root finders of the route.
void fuzz_quadratures(reader& in) {
    current.entry = "gsl quadratures of eqns (8), (12); eps_from_consistency, alpha_max_route";
    const load l = read_load(in);
    const fr::load_check<double> c = fr::classify_load(l.tau, l.bof, l.bulk);
    const double lambda = l.bof + l.bulk;
    // alpha_max_route(lambda): the widest zone, alpha at tau = validity_limit
    double amax = 0;
    const bool lam_ok =
        fr::classify_load(1.0, l.bof, l.bulk).status != fr::load_status::lambda_too_large &&
        finite(lambda);
    bool conv = true;
    FUZZ_CHECK(accepted(
                   [&] {
                       conv = converged("alpha_max_route",
                                        [&] { amax = fg::alpha_max_route(lambda); });
                   },
                   "fretting::gsl::alpha_max_route", {"lambda"}) == lam_ok);
    if (lam_ok && conv) {
        const double L = fr::validity_limit(lambda);
        const double closed =
            std::sqrt((1 - L) * (1 + L)) / std::cosh(fr::numbers::pi<double>() * lambda / 2);
        FUZZ_CHECK(finite(amax) && amax > 0 && amax <= 1);
        CHECK_CLOSE(amax, 0.0, closed, 1.0);
    }
    if (!c.ok()) return;
    // the (alpha, eps) forms within their gates (resolvable), the gap forms on all zones
    if (!resolvable_with_gaps(l)) return;
    const bool res = resolvable(l);
    const fr::stick_zone<double> s = fr::solve_stick_zone(l.tau, l.bof, l.bulk);
    const double alpha = s.alpha(), eps = s.eps();
    const zone_gaps g = gaps_of(l);
    // eqn (12): 1 - |tau| as J, the tangential force coefficient
    const double coeff = fr::tangential_force_coefficient(alpha, eps);
    fr::gsl::integration_result J{0, 0, 0};
    if (res) {
        FUZZ_CHECK(accepted(
            [&] {
                must_converge("tangential_force_quadrature",
                              [&] { J = fg::tangential_force_quadrature(alpha, eps); });
            },
            "fretting::gsl::tangential_force_quadrature"));
        CHECK_CLOSE(J.value, J.abserr, coeff, 1.0);
    }
    FUZZ_CHECK(accepted(
        [&] {
            must_converge("tangential_force_quadrature_gaps",
                          [&] { J = fg::tangential_force_quadrature_gaps(alpha, g.gm, g.gp); });
        },
        "fretting::gsl::tangential_force_quadrature_gaps"));
    // (against |tau| itself, the coefficient the zone was solved for: near complete stick
    // tangential_force_coefficient(alpha, eps) is ill-conditioned in the rounded alpha, e.g.
    // tau = 1.8e-32 gives 1.49e-8 there, the gap form 3.3e-16 +- 1.2e-14)
    CHECK_CLOSE(J.value, J.abserr, std::abs(l.tau), 1.0);
    // eqn (10a): eps from alpha and lambda (the near-side gap, accurate to the edge)
    if (res && alpha > 0 && alpha < 1) {
        fr::gsl::root_result e{0, 0, 0, 0};
        bool conv_e = true;
        FUZZ_CHECK(accepted(
            [&] {
                conv_e = converged("eps_from_consistency",
                                   [&] { e = fg::eps_from_consistency(alpha, lambda); });
            },
            "fretting::gsl::eps_from_consistency"));
        // (the positive problem's eccentricity: eps of the zone times the sign of tau)
        if (conv_e) CHECK_CLOSE(e.root, std::abs(e.upper - e.lower), l.tau < 0 ? -eps : eps, 1.0);
    }
    // eqn (8) at the stick-zone coordinate t: q of the positive problem
    const double t = in.real(-1.0, 1.0);
    const bool t_ok = finite(t) && std::abs(t) < 1;
    fr::gsl::integration_result q{0, 0, 0};
    // (both of the positive problem: the eccentricity times the sign of tau)
    const double eps_pos = l.tau < 0 ? -eps : eps;
    const double closed = t_ok && alpha > 0 ? fr::stick_zone_shear(s, t) : 0.0;
    if (res) {
        const bool q_acc = accepted(
            [&] {
                must_converge("shear_route",
                              [&] { q = fg::shear_route(alpha, eps_pos, lambda, t); });
            },
            nullptr, {"t", "alpha", "eps", "lambda"});
        if (!t_ok) FUZZ_CHECK(!q_acc || (finite(t) && std::abs(t) <= 1));
        // (compared for |t| <= 1 - 1e-6: next to the end of the zone nearer to an edge the
        // shear depends on the near-side gap like gap^-1/2, and (alpha, eps) carry that gap with
        // an absolute error of about eps_d, which the estimate cannot see: lambda = -0.1855, tau
        // = 0.2835 (gap 4.7e-9), t = 1 - 1e-k: route - closed form 2.1e-11 (k = 3), 6.6e-10 (6),
        // 4.4e-9 (8); the gap form below agrees to 1e-14 there)
        if (q_acc && t_ok && alpha > 0 && std::abs(t) <= 1 - 1e-6)
            CHECK_CLOSE(q.value, q.abserr, closed, 1.0);
    }
    // the gap form at every |t| < 1 and every zone (gaps with their relative accuracy)
    const bool qg_acc = accepted(
        [&] {
            must_converge("shear_route_gaps",
                          [&] { q = fg::shear_route_gaps(alpha, g.gm, g.gp, lambda, t); });
        },
        nullptr, {"t", "alpha", "gap_minus", "gap_plus", "lambda"});
    FUZZ_CHECK(qg_acc == (finite(t) && std::abs(t) <= 1));
    if (qg_acc && t_ok && alpha > 0) CHECK_CLOSE(q.value, q.abserr, closed, 1.0);
    // the argument checks of the routes: a bad alpha or eps is refused, never integrated
    const double a2 = in.real(0.0, 1.0), e2 = in.real(-1.0, 1.0);
    const bool ae = finite(a2) && a2 >= 0 && a2 <= 1 && finite(e2) && std::abs(e2) <= 1 - a2;
    FUZZ_CHECK(accepted(
                   [&] {
                       (void)must_converge("tangential_force_quadrature",
                                           [&] { (void)fg::tangential_force_quadrature(a2, e2); });
                   },
                   "fretting::gsl::tangential_force_quadrature", {"alpha", "eps"}) ||
               !ae);
    // (the core's check_alpha_eps accepts |eps| up to 1 - alpha plus a rounding slack)
    const bool bad = !(finite(a2) && a2 >= 0 && a2 <= 1 && finite(e2) && std::abs(e2) <= 1 &&
                       std::abs(e2) <= (1 - a2) + 8 * eps_d);
    if (bad)
        FUZZ_CHECK(!accepted([&] { (void)fg::stick_reduction_integral(a2, e2); },
                             "fretting::gsl::stick_reduction_integral", {"alpha", "eps"}));
}

// ------------------------------------------------------------------------------------ slip

void fuzz_slip_routes(reader& in) {
    current.entry = "gsl::slip_route / slip_gradient_route / edge_slip_route";
    const load l = read_load(in);
    if (!resolvable(l)) return;
    const fr::stick_zone<double> s = fr::solve_stick_zone(l.tau, l.bof, l.bulk);
    const double xi = in.flag() ? (in.flag() ? s.lower() : s.upper()) : in.real(-1.0, 1.0);
    const bool inside = finite(xi) && std::abs(xi) <= 1;
    fg::slip_route_result g{0, 0}, dg{0, 0};
    // the default tolerance (relative only, epsabs = 0; at a stick-zone end g = 0) or one with
    // an absolute floor
    const fg::tolerances tol =
        in.flag() ? fg::tolerances{1e-15, 1e-12, 1000} : fg::tolerances{0.0, 1e-12, 1000};
    FUZZ_CHECK(
        accepted([&] { must_converge("slip_route", [&] { g = fg::slip_route(s, xi, tol); }); },
                 "fretting::gsl::slip_route", {"xi"}) == inside);
    const bool grad_ok = inside && std::abs(xi) < 1;
    const bool dg_acc = accepted(
        [&] {
            must_converge("slip_gradient_route", [&] { dg = fg::slip_gradient_route(s, xi, tol); });
        },
        "fretting::gsl::slip_gradient_route", {"xi"});
    FUZZ_CHECK(dg_acc == grad_ok || (dg_acc && inside));
    const fr::edge_slips<double> e = fr::edge_slip(s);
    const double scale = std::abs(e.leading) + std::abs(e.trailing);
    if (inside) CHECK_CLOSE(g.value, g.abserr, fr::slip(s, xi), scale);
    if (dg_acc && grad_ok) {
        const double closed = fr::slip_gradient(s, xi);
        // the log singularity at the edges: the scale of the gradient there. In the slip zone
        // next to an edge where the near-side gap g is tiny both forms took the distance from
        // the zone's end from the rounded eps, alpha (lambda = 1.356, tau = -0.97216, g 2.3e-10:
        // closed form - route 1.1e-7 .. 1.4e-7, each ~7e-8 from the exact gradient); both take
        // it from the exact gap now and agree within 1.2e-10 (1 + |grad|) (test_slip_route.cpp).
        // Allowed as 16 eps_d/g (1 + |grad|), wider than needed.
        const zone_gaps zg = gaps_of(l);
        const double cond = 16 * eps_d / std::fmin(zg.gm, zg.gp);
        CHECK_CLOSE(dg.value, dg.abserr, closed,
                    std::max(std::abs(closed), 1e8 * cond * (1 + std::abs(closed))));
    }
    fr::edge_slips<double> er{};
    FUZZ_CHECK(accepted(
        [&] { must_converge("edge_slip_route", [&] { er = fg::edge_slip_route(s, tol); }); },
        "fretting::gsl::edge_slip_route"));
    CHECK_CLOSE(er.leading, 0.0, e.leading, scale);
    CHECK_CLOSE(er.trailing, 0.0, e.trailing, scale);
}

// ------------------------------------------------------------------------ specimen stress

void fuzz_stress_route(reader& in) {
    current.entry = "gsl::specimen_stress_quadrature";
    const load l = read_load(in);
    // (on the validity limit too: eqn (9) of the route clamps its radicands there)
    if (!fr::classify_load(l.tau, l.bof, l.bulk).ok()) return;
    const fr::stick_zone<double> s = fr::solve_stick_zone(l.tau, l.bof, l.bulk);
    const double f = in.real(0.05, 2.0), xi = in.real(-3.0, 3.0), y = in.real(0.0, 3.0);
    const double b = in.flag() ? in.real(-2.0, 2.0) : 0.0;
    // y > 0 (the quadrature's domain: on the surface the shear's Cauchy kernel is singular)
    const bool ok = finite(f) && f > 0 && finite(xi) && finite(y) && y > 0 && finite(b);
    fg::stress_quadrature_result r{}, rg{};
    const fr::bulk_stress_over_p0<double> bs{b};
    const bool acc = accepted(
        [&] {
            must_converge("specimen_stress_quadrature",
                          [&] { r = fg::specimen_stress_quadrature(s, f, bs, xi, y); });
        },
        "fretting::gsl::specimen_stress_quadrature", {"f", "xi", "y", "bulk_stress"});
    // the gap form: the pad-frame gaps 1 + lower, 1 - upper with their relative accuracy
    const zone_gaps g = gaps_of(l);
    const bool positive = !(l.tau < 0);
    const double g_lo = positive ? g.gm : g.gp, g_hi = positive ? g.gp : g.gm;
    const bool acc_g = accepted(
        [&] {
            must_converge("specimen_stress_quadrature_gaps", [&] {
                rg = fg::specimen_stress_quadrature_gaps(s, g_lo, g_hi, f, bs, xi, y);
            });
        },
        "fretting::gsl::specimen_stress_quadrature_gaps", {"f", "xi", "y", "bulk_stress"});
    FUZZ_CHECK(acc == ok && acc_g == ok);
    if (!ok) return;
    // Any point (xi, y > 0): the route integrates every half-piece in the distance from its cut
    // point and in units of its distance from the point. Values compared for f <= 1e3, as
    // before (for a larger f the stresses ~ f, and the floor 1e-8 max(1, scale) loses meaning).
    if (!(f <= 1e3)) return;
    FUZZ_CHECK(finite(r.value.xx) && finite(r.value.yy) && finite(r.value.xy));
    FUZZ_CHECK(finite(rg.value.xx) && finite(rg.value.yy) && finite(rg.value.xy));
    const fr::stress_state<double> c = fr::specimen_stress(s, f, bs, xi, y);
    const double scale = 1 + f + std::abs(b);
    // (the closed form's zone carries its near-side gap to about eps_d: where the gap is below
    // 1e-10 the shear next to that edge differs from the exact one over a width ~1e-16, felt
    // at points closer than ~1e-6 to the edge: e.g. on the validity limit, lambda = -1.3073,
    // f = 2, tau 4e-16 above it (gap 1.5e-30), xi = 1, y = 4.9e-324: gap form 864.5, closed
    // form 903.4, the log singularity (2 f/pi) ln(w/y) of a step of the shear of width w =
    // 1e-30 or ~1e-15)
    // (near complete stick both gaps are tiny: tau = -1e-20, beta/f = 1e-300, f = 0.765,
    // xi = -1, y = 1e-100: gap form 94.23, closed form 94.06, both the log singularity of the
    // slip zone, of width 5e-41 or the zone's ulp; at tau = -1.6e-300 (alpha = 1): -0.5 and
    // -0.838)
    const bool near_lo = g_lo < 1e-10 && std::hypot(xi + 1, y) < 1e-6;
    const bool near_hi = g_hi < 1e-10 && std::hypot(xi - 1, y) < 1e-6;
    if (near_lo || near_hi) return;
    CHECK_CLOSE(rg.value.xx, rg.abserr.xx, c.xx, scale);
    CHECK_CLOSE(rg.value.yy, rg.abserr.yy, c.yy, scale);
    CHECK_CLOSE(rg.value.xy, rg.abserr.xy, c.xy, scale);
    // (the route's eqn (9) from (alpha, eps): within 1e-10 of an edge the rounding of the
    // near-side gap moves it erratically; on the validity limit, lambda = -1.3073, f = 1.14, xi =
    // 0.99, y = 1e-4: route - closed form -2.5e-8, 1.1e-11, -2.0e-8 for tau = L + 0, 1e-12,
    // 1e-10 (gaps +-4e-17), -1.3e-9 at a gap of 8e-16, -5.5e-10 at 7.9e-12, 3e-13 at 7.9e-8,
    // while the closed form and the gap form move smoothly)
    if (1 - std::abs(s.eps()) - s.alpha() < 1e-10) return;
    CHECK_CLOSE(r.value.xx, r.abserr.xx, c.xx, scale);
    CHECK_CLOSE(r.value.yy, r.abserr.yy, c.yy, scale);
    CHECK_CLOSE(r.value.xy, r.abserr.xy, c.xy, scale);
}

// -------------------------------------------------------------------------------- inverse

void fuzz_inverse_routes(reader& in) {
    current.entry = "gsl inverse problems";
    const double A = in.real(1e-12, 1e-9), beta = in.real(-0.5, 0.5), P = in.real(1e-3, 1e9);
    const double a = in.real(1e-9, 1.0), k = in.real(-1.0, 1.0);
    const double eps2 = in.flag() ? in.real(-1e-3, 1e-3) : 0.0;
    const fr::contact_loads<double> l{A, beta, P, k * P, a, eps2};
    fr::attainable_range<double> rc{}, rg{};
    const bool c_ok =
        accepted([&] { rc = fr::slip_amplitude_range(l); }, "fretting::slip_amplitude_range");
    bool conv = true;
    const bool g_ok = accepted(
        [&] {
            conv = converged("slip_amplitude_range", [&] { rg = fg::slip_amplitude_range(l); });
        },
        "fretting::gsl::slip_amplitude_range");
    FUZZ_CHECK(c_ok == g_ok);  // one rule: make_inverse_setup
    if (!c_ok || !conv) return;
    // the same bracket, the roots by different solvers: f_max to its tolerance
    FUZZ_CHECK(rg.f_min == rc.f_min);
    FUZZ_CHECK(std::isinf(rg.f_max) == std::isinf(rc.f_max));
    if (finite(rc.f_max)) FUZZ_CHECK(std::abs(rg.f_max - rc.f_max) <= 1e-10 * rc.f_max);
    const double u = in.real(0.0, 1.0);
    const double f_hi = finite(rc.f_max) ? rc.f_max : rc.f_min * 100;
    const double f = rc.f_min + (f_hi - rc.f_min) * u;
    if (!(f >= rc.f_min && f <= rc.f_max && f <= rg.f_max)) return;
    double ac = 0, ag = 0;
    if (!accepted([&] { ac = fr::edge_slip_amplitude(l, f); }, "fretting::edge_slip_amplitude"))
        return;
    FUZZ_CHECK(accepted([&] { ag = fg::edge_slip_amplitude(l, f); },
                        "fretting::gsl::edge_slip_amplitude"));
    FUZZ_CHECK(ag == ac);  // the same closed form at the same f
    double fc = 0, fgv = 0;
    const bool bc = accepted([&] { fc = fr::friction_from_slip_amplitude(l, ac); },
                             "fretting::friction_from_slip_amplitude");
    const bool bg = accepted(
        [&] {
            conv = converged("friction_from_slip_amplitude",
                             [&] { fgv = fg::friction_from_slip_amplitude(l, ac); });
        },
        "fretting::gsl::friction_from_slip_amplitude");
    // (the two f_max are roots by different solvers, each walked to an f the contact accepts:
    // the validity rule is not monotone in f at the ulp level, and they can differ by a few
    // ulps (3.3223642942867664 and ...673, with the amplitudes there 0.047858203534375872 and
    // ...886): within 16 eps of an end of either range one may refuse what the other accepts)
    const double e16 = 16 * eps_d;
    const auto near = [&](double v, double end) { return std::abs(v - end) <= e16 * end; };
    const bool at_end =
        near(ac, rc.lower) || near(ac, rg.lower) || near(ac, rc.upper) || near(ac, rg.upper);
    FUZZ_CHECK(bc == bg || at_end);
    // the amplitude is ill-conditioned in f near f_max and f_min (flat): the two roots agree to
    // the root finders' tolerance in amplitude
    if (bc && bg && conv) {
        FUZZ_CHECK(fgv >= rg.f_min && fgv <= rg.f_max);
        const double a1 = fr::edge_slip_amplitude(l, std::min(fgv, rc.f_max));
        FUZZ_CHECK(std::abs(a1 - ac) <= 1e-9 * ac + 1e-12 * rc.upper);
    }
}

// ---------------------------------------------------------------------------------- cycle

void fuzz_cycle_route(reader& in) {
    current.entry = "gsl::run_cycle / route_residual / gsl::solve_cycle_fatigue";
    const double tau0 = in.real(0.0, 1.0);
    const double S = in.flag() ? in.real(-0.3, 0.3) : 0.0;
    const double bof = in.flag() ? in.real(-0.5, 0.5) : 0.0;
    const fr::cycle_check<double> cc = fr::classify_cycle(tau0, bof, S);
    // the route needs a cycle with a first loading; the closed-form regime is compared
    const bool runs = cc.ok();
    if (!runs) {
        // refused exactly like solve_steady_cycle where the load itself is bad
        if (cc.status == fr::cycle_status::tau0_not_finite ||
            cc.status == fr::cycle_status::lambda_not_finite ||
            cc.status == fr::cycle_status::no_amplitude ||
            cc.status == fr::cycle_status::pad_slides ||
            cc.status == fr::cycle_status::first_loading_invalid)
            FUZZ_CHECK(!accepted(
                [&] { (void)converged("run_cycle", [&] { (void)fg::run_cycle(tau0, bof, S); }); },
                "fretting::gsl::run_cycle"));
        return;
    }
    // moderate loads only: the route resolves zones down to widths of 1e-6 (its grids)
    if (!(tau0 >= 1e-3 && tau0 <= 1 - 1e-6 && tau0 >= cc.first_loading_limit + 1e-3)) return;
    const fr::steady_cycle<double> c = fr::solve_steady_cycle(tau0, bof, S);
    std::optional<fg::cycle_run> run;
    bool conv = true;
    FUZZ_CHECK(accepted(
        [&] { conv = converged("run_cycle", [&] { run.emplace(fg::run_cycle(tau0, bof, S)); }); },
        "fretting::gsl::run_cycle"));
    if (!conv) return;
    FUZZ_CHECK(run->closed_form());
    FUZZ_CHECK(finite(run->lower()) && finite(run->upper()) && run->lower() <= run->upper());
    ++failures.cycle_runs;
    // A steady half-cycle's stick zone is not unique where its traction ends at the friction
    // limit with no slip increment there (stick and slip alike): tau0 = 0.999984932999331110892,
    // beta/f = -0.5, S = -0.0364728055283152219346 gives the unloading zone [0.0530835, ...]
    // against the closed form's [0.0517475, ...], and on [0.0517475, 0.0530835] the closed
    // form's traction at -Q0 (from the route's at +Q0) is -0.99999999999997, the route's -1 with
    // a slip increment below 1.4e-16: the same state. A zone may differ from the closed form's
    // only on such intervals (checked at 7 points of each); counted (FRETTING_FUZZ_STATS).
    const auto same_state_on = [&](double a, double b, bool unloading) {
        if (!(std::abs(b - a) > 1e-8)) return true;
        for (int i = 1; i <= 7; ++i) {
            const double x = a + (b - a) * i / 8.0;
            const double start = unloading ? run->steady_shear_max(x) : run->steady_shear_min(x);
            const double end = unloading ? run->steady_shear_min(x) : run->steady_shear_max(x);
            const double closed_end =
                start + fr::steady_shear_increment(
                            c, unloading ? -tau0 : tau0,
                            unloading ? fr::cycle_branch::unloading : fr::cycle_branch::loading, x);
            if (!(std::abs(closed_end) >= 1 - 1e-9 && std::abs(end - closed_end) <= 1e-9))
                return false;
        }
        return true;
    };
    bool zone_differs = false;
    for (const bool unloading : {true, false}) {
        const fg::half_cycle& h = unloading ? run->steady_unloading() : run->steady_loading();
        const bool lo_same = std::abs(h.lower - c.lower()) <= 1e-8;
        const bool hi_same = std::abs(h.upper - c.upper()) <= 1e-8;
        zone_differs = zone_differs || !lo_same || !hi_same;
        if ((!lo_same || !hi_same) && stats_on() && failures.cycle_zone < 20)
            std::fprintf(stderr,
                         "cycle route: steady %s zone [%.17g, %.17g], closed form [%.17g, %.17g]; "
                         "tau0 %.17g beta/f %.17g S %.17g\n",
                         unloading ? "unloading" : "loading", h.lower, h.upper, c.lower(),
                         c.upper(), tau0, bof, S);
        FUZZ_CHECK(lo_same || same_state_on(std::min(h.lower, c.lower()),
                                            std::max(h.lower, c.lower()), unloading));
        FUZZ_CHECK(hi_same || same_state_on(std::min(h.upper, c.upper()),
                                            std::max(h.upper, c.upper()), unloading));
    }
    if (zone_differs) ++failures.cycle_zone;
    // the fatigue quantities with the route's residual
    const double f = in.real(0.1, 1.5);
    if (!(f >= 0.1 && f <= 1.5)) return;
    std::optional<fg::route_cycle_fatigue> F;
    FUZZ_CHECK(accepted(
        [&] {
            conv =
                converged("solve_cycle_fatigue", [&] { F.emplace(fg::solve_cycle_fatigue(c, f)); });
        },
        nullptr));
    if (!conv) return;
    const double xi = in.real(-1.0, 1.0);
    if (!(finite(xi) && std::abs(xi) <= 1)) return;
    for (const fr::cycle_state st : {fr::cycle_state::first_max, fr::cycle_state::first_min,
                                     fr::cycle_state::steady_max, fr::cycle_state::steady_min}) {
        // (Coulomb's |q| <= f p0; with a residual q_m the shear need not have the sign of the
        // load: e.g. tau0 = 0.3267, beta/f = -0.2725, S = 0.0882 gives q = +0.097 at -Q0, xi =
        // -0.687)
        const double q = F->shear(st, xi);
        FUZZ_CHECK(finite(q) && std::abs(q) <= 1 + 1e-9);
    }
    // with beta/f = 0 the residual vanishes: the closed-form fatigue gives the same values
    if (bof == 0) {
        const fr::cycle_fatigue<double> Z = fr::solve_cycle_fatigue(c, f);
        for (const fr::cycle_state st : {fr::cycle_state::steady_max, fr::cycle_state::steady_min})
            FUZZ_CHECK(std::abs(F->shear(st, xi) - Z.shear(st, xi)) <= 1e-9);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    reader in(data, size);
    current = fuzz::trace{};
    current.type = "double";
    switch (in.byte() % 6) {
        case 0:
            fuzz_stick_zone_route(in);
            break;
        case 1:
            fuzz_quadratures(in);
            break;
        case 2:
            fuzz_slip_routes(in);
            break;
        case 3:
            fuzz_stress_route(in);
            break;
        case 4:
            fuzz_inverse_routes(in);
            break;
        default:
            fuzz_cycle_route(in);
            break;
    }
    fuzz::print_trace();
    return 0;
}
