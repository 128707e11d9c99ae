// Regression checks of the inputs the GSL-routes fuzzer (tests/fuzz/fuzz_gsl_routes.cpp,
// docs/robustness.md "Findings") found: each failed before its fix.
#include "catch.hpp"

#include <fretting/fretting.hpp>
#include <fretting/gsl.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace fr = fretting;

TEST_CASE("fuzz regression: the stress quadrature of a zone on the validity limit", "[fuzz]") {
    // beta/f = -0.98699, bulk term -0.49490, tau = -+validity_limit: the zone touches an edge and
    // eqn (9) of the route took the square root of a rounded negative radicand (the integrand
    // was NaN: gsl_error GSL_EBADFUNC at x = -+0.96268)
    const double bof = -0.986990114624595626935, bulk = -0.494901661837430228985;
    const double L = fr::validity_limit(bof, bulk);
    for (const double tau : {-L, L}) {
        const auto s = fr::solve_stick_zone(tau, bof, bulk);
        const double f = 0.811803395490984791572, xi = 0.5, y = 0.679792844175408861318;
        const fr::bulk_stress_over_p0<double> b{-1.0};
        fr::gsl::stress_quadrature_result r{};
        REQUIRE_NOTHROW(r = fr::gsl::specimen_stress_quadrature(s, f, b, xi, y));
        const auto c = fr::specimen_stress(s, f, b, xi, y);
        CHECK(std::abs(r.value.xx - c.xx) <= 1e-10);
        CHECK(std::abs(r.value.yy - c.yy) <= 1e-10);
        CHECK(std::abs(r.value.xy - c.xy) <= 1e-10);
        CHECK(std::isfinite(
            fr::gsl::detail::eqn9_shear(s, tau < 0 ? 0.9626765853728545 : -0.9626765853728545)));
    }
}

TEST_CASE("fuzz regression: the GSL inverse problems refuse an amplitude that overflows",
          "[fuzz]") {
    const fr::contact_loads<double> big{1e300, 0.1, 1e10, 5e9, 1e-3, 0.0};
    std::string who;
    try {
        (void)fr::gsl::slip_amplitude_range(big);
    } catch (const fr::input_error& e) {
        who = e.function() + " / " + e.parameter();
    }
    CHECK(who == "fretting::gsl::slip_amplitude_range / A, Q");
}

namespace {
/// The positive problem's gaps gm = 1 - eps - alpha, gp = 1 + eps - alpha of a valid load with
/// their relative accuracy (as tests/fuzz/fuzz_gsl_routes.cpp forms them): |tau| = cos a,
/// L = cos b, the near-side gap 1 - cos(a - b) = (|tau| - L)^2 / (1 - |tau| L + sqrt((1 -
/// tau^2)(1 - L^2))), the far side (|tau| + L)^2 / (1 + |tau| L + sqrt(...)).
struct zone_gaps {
    double gm, gp;
};
zone_gaps gaps_of(double tau, double lambda) {
    const double t = std::abs(tau), L = fr::validity_limit(lambda);
    const double root = std::sqrt((1 - t) * (1 + t) * ((1 - L) * (1 + L)));
    const double d = (t - L) * (t - L) / (((1 - t) + t * (1 - L)) + root);
    const double D = (t + L) * (t + L) / ((1 + t * L) + root);
    return lambda < 0 ? zone_gaps{D, d} : zone_gaps{d, D};
}
}  // namespace

TEST_CASE("fuzz regression: the slip routes at a stick-zone end with the default tolerance",
          "[fuzz]") {
    // xi exactly at an end of the zone: its rounding leaves xi a distance of ~1e-17 outside,
    // where a double s = 1 - v no longer resolved the kernel's 1/(X - s): QAGS reported
    // GSL_ESING or GSL_EROUND (also with an absolute floor 1e-15). Now in the distance from the
    // end.
    struct load {
        double beta_over_f, tau;
    };
    for (const load l : {load{-1.7744013051756524, 0.99248545234093988},
                         load{-1.7744013051756524, -0.99654186172123271},
                         load{-1.2061736579224398, -0.99310640839342046},
                         load{1.3060913090180439, -0.96870010995956812},
                         load{-1.2260913712487991, 0.99999989802017208}}) {
        const auto s = fr::solve_stick_zone(l.tau, l.beta_over_f);
        for (const double xi : {s.lower(), s.upper(), std::nextafter(s.lower(), -2.0),
                                std::nextafter(s.upper(), 2.0)}) {
            INFO("beta/f = " << l.beta_over_f << ", tau = " << l.tau << ", xi = " << xi);
            fr::gsl::slip_route_result g{}, dg{};
            REQUIRE_NOTHROW(g = fr::gsl::slip_route(s, xi));
            REQUIRE_NOTHROW(dg = fr::gsl::slip_gradient_route(s, xi));
            const auto e = fr::edge_slip(s);
            // the slip there is a cancellation of O(D) terms: absolute accuracy of the edge slips
            CHECK(std::abs(g.value - fr::slip(s, xi)) <=
                  1e-14 * (std::abs(e.leading) + std::abs(e.trailing)));
            // the gradient ~ sqrt(D): within the rounding of D (upper end next to the edge:
            // 4e-10 at gap 6.4e-8)
            CHECK(std::abs(dg.value - fr::slip_gradient(s, xi)) <= 1e-9);
        }
    }
}

TEST_CASE("fuzz regression: tangential_force_quadrature at full slip next to an edge", "[fuzz]") {
    // alpha = 0 with |eps| = 1 (the centred logarithm was 0/0) and alpha = DBL_MIN (2 alpha
    // sin^2 underflowed: log(0)): gsl_error GSL_EBADFUNC (integrand NaN or inf)
    const double tiny = std::numeric_limits<double>::min();
    for (const double a : {0.0, tiny, 1e-300})
        for (const double e : {-1.0, 1.0}) {
            INFO("alpha = " << a << ", eps = " << e);
            fr::gsl::integration_result r{};
            REQUIRE_NOTHROW(r = fr::gsl::tangential_force_quadrature(a, e));
            CHECK(std::abs(r.value - 1.0) <= 1e-15);
            CHECK(std::abs(r.value - fr::tangential_force_coefficient(a, e)) <= 1e-15);
        }
}

TEST_CASE("fuzz regression: the stress quadrature at any depth and position", "[fuzz]") {
    // was: GSL_EDIVERGE or GSL_EROUND where the stresses or pieces were tiny (depths 1e-302 ..
    // 1e-174, values near the underflow threshold), the far field (xi = -1e300) and next to
    // complete stick (eqn (9) rounding, its cusps at the zone's ends narrower than the pieces)
    struct point {
        double tau, beta_over_f, bulk_term, f, xi, y;
    };
    const point points[] = {
        {-0.98116083562933476, -0.98699011462459563, -0.49490166183743023, 0.6, 0.3, 1e-302},
        {0.5, -0.11, 0.0, 0.6, 2.0, 1e-174},
        {0.5, -0.11, 0.0, 0.6, 0.3, 1e-174},
        {0.5, -0.11, 0.0, 0.6, -1.0, 1e-200},
        {0.000686705452093594459484, 0.0, 4.91595029721664587121e-151, 0.05, -0.207847595203993762,
         2.37270944571719599736},
        {-0.9991, 2.0, 0.45, 0.05, -1e300, 3.0},
        // a subnormal depth (h quantised in unscaled arithmetic: GSL_EMAXITER)
        {-0.913133191682233724684, -0.984252869733609703218, 0.0, 0.069128608673761152148,
         0.275399208074678547575, 1.04741916918344267365e-321},
    };
    for (const point& p : points) {
        const auto s = fr::solve_stick_zone(p.tau, p.beta_over_f, p.bulk_term);
        INFO("tau = " << p.tau << ", xi = " << p.xi << ", y = " << p.y);
        fr::gsl::stress_quadrature_result r{};
        REQUIRE_NOTHROW(r = fr::gsl::specimen_stress_quadrature(s, p.f, p.xi, p.y));
        const auto c = fr::specimen_stress(s, p.f, p.xi, p.y);
        CHECK(std::abs(r.value.xx - c.xx) <= 1e-12);
        CHECK(std::abs(r.value.yy - c.yy) <= 1e-12);
        CHECK(std::abs(r.value.xy - c.xy) <= 1e-12);
    }
}

TEST_CASE("fuzz regression: eqn (8) next to the zone's end nearer to an edge, from the gaps",
          "[fuzz]") {
    // shear_route(alpha, eps): the near-side gap from the rounded (alpha, eps) carries an
    // absolute error of ~eps_d, and next to that end the shear depends on it like gap^-1/2:
    // lambda = -0.1855, tau = 0.2835 (gap 4.7e-9), t = 1 - 1e-k: route - closed form 2.1e-11
    // (k = 3), 6.6e-10 (6), 4.4e-9 (8), 3.5e-9 (9) with abserr ~1e-12. From the gaps: < 1e-14.
    const double lambda = -0.1855, tau = 0.2835;
    const auto s = fr::solve_stick_zone(tau, lambda);
    const zone_gaps g = gaps_of(tau, lambda);
    double worst_eps = 0;
    for (const int k : {3, 6, 8, 9, 10, 12}) {
        for (const double sg : {1.0, -1.0}) {
            const double t = sg * (1 - std::pow(10.0, -k));
            const double closed = fr::stick_zone_shear(s, t);
            const auto r = fr::gsl::shear_route_gaps(s.alpha(), g.gm, g.gp, s.lambda(), t);
            INFO("t = " << t << ": closed form " << closed << ", route " << r.value);
            CHECK(std::abs(r.value - closed) <= 1e-12);
            const auto re = fr::gsl::shear_route(s.alpha(), s.eps(), s.lambda(), t);
            worst_eps = std::max(worst_eps, std::abs(re.value - closed));
        }
    }
    CHECK(worst_eps > 1e-9);  // the (alpha, eps) form there (documented, not a defect of it)
    // on the validity limit itself (gap 0: a log singularity at an end of the QAWC, GSL_ESING
    // until split off) and next to complete stick (gaps 1.3e-78)
    struct load {
        double beta_over_f, bulk_term, tau, t;
    };
    for (const load l : {load{1.96287878327507980813, 0.458868541719737343954,
                              0.999007707558114521618, 0.860111441002743504214},
                         load{1.62287476276975711421e-39, -1.62287476276975711421e-39,
                              1.62287476276975711421e-39, 0.878692626953124777955}}) {
        const auto z = fr::solve_stick_zone(l.tau, l.beta_over_f, l.bulk_term);
        const zone_gaps gz = gaps_of(l.tau, z.lambda());
        for (const double t : {l.t, -l.t, 0.5, 0.99, -0.99}) {
            INFO("tau = " << l.tau << ", t = " << t);
            fr::gsl::integration_result r{};
            REQUIRE_NOTHROW(r = fr::gsl::shear_route_gaps(z.alpha(), gz.gm, gz.gp, z.lambda(), t));
            CHECK(std::abs(r.value - fr::stick_zone_shear(z, t)) <= 1e-12);
        }
    }
}

TEST_CASE("fuzz regression: the stress quadrature on the validity limit, from the gaps", "[fuzz]") {
    // eqn (9) from (alpha, eps) on the validity limit moved with the rounding of the gap
    // (lambda = -1.3073, f = 1.14, xi = 0.99, y = 1e-4: route - closed form -2.5e-8, 1.1e-11,
    // -2.0e-8 for tau = L + 0, 1e-12, 1e-10); from the gaps it follows the closed form.
    const double lambda = -1.3073469480171358, L = fr::validity_limit(lambda);
    for (const double dt : {0.0, 1e-12, 1e-10, 1e-8}) {
        const double tau = L + dt;
        const auto s = fr::solve_stick_zone(tau, lambda);
        const zone_gaps g = gaps_of(tau, lambda);
        const fr::bulk_stress_over_p0<double> b{0.0};
        const auto r = fr::gsl::specimen_stress_quadrature_gaps(s, g.gm, g.gp, 1.14, b, 0.99, 1e-4);
        const auto c = fr::specimen_stress(s, 1.14, 0.99, 1e-4);
        INFO("tau = L + " << dt << ": xx " << r.value.xx << " closed " << c.xx);
        CHECK(std::abs(r.value.xx - c.xx) <= 1e-10);
        CHECK(std::abs(r.value.yy - c.yy) <= 1e-10);
        CHECK(std::abs(r.value.xy - c.xy) <= 1e-10);
    }
}

TEST_CASE("fuzz regression: a steady stick zone of the cycle route other than the closed form's",
          "[fuzz][cycle]") {
    // The steady unloading ends on [0.0530835, 0.0627083], the closed form's zone is
    // [0.0517475, 0.0627083]: on the difference the traction at -Q0 is at the friction limit
    // and does not slip, so both zones describe the same state (not a second solution).
    const double tau0 = 0.999984932999331110892, bof = -0.5, S = -0.0364728055283152219346;
    const auto run = fr::gsl::run_cycle(tau0, bof, S);
    const auto c = fr::solve_steady_cycle(tau0, bof, S);
    REQUIRE(run.closed_form());
    const auto& u = run.steady_unloading();
    CHECK(u.lower - c.lower() > 1e-3);  // the zones differ
    CHECK(std::abs(u.upper - c.upper()) <= 1e-12);
    const std::size_t n = run.history().size();
    for (int i = 0; i <= 8; ++i) {
        const double x = c.lower() + (u.lower - c.lower()) * i / 8.0;
        const double start = run.steady_shear_max(x);
        const double closed_end =
            start + fr::steady_shear_increment(c, -tau0, fr::cycle_branch::unloading, x);
        INFO("xi = " << x);
        CHECK(std::abs(closed_end + 1) <= 1e-12);                        // at the friction limit
        CHECK(std::abs(run.steady_shear_min(x) - closed_end) <= 1e-12);  // the same traction
        // and no slip during the steady unloading there
        CHECK(std::abs(run.slip_after(n - 1, x) - run.slip_after(n - 2, x)) <= 1e-12);
    }
    // the same state in the common zone and outside
    for (const double x : {-0.9, 0.0, 0.055, 0.06, 0.5}) {
        const double closed_end =
            run.steady_shear_max(x) +
            fr::steady_shear_increment(c, -tau0, fr::cycle_branch::unloading, x);
        CHECK(std::abs(run.steady_shear_min(x) - closed_end) <= 1e-10);
    }
}

TEST_CASE("fuzz regression: eqn (8) from the gaps where the near-side gap is 1e-32 .. 1e-9",
          "[fuzz]") {
    // beta/f = 1, tau = -(validity_limit + 1 ulp): gap_minus = 3.9e-32. QAWC over the whole
    // zone failed (GSL_ESING) on the log near-singularity of width sqrt(2 gap/alpha) ~ 7e-16 at
    // theta = 0 (gaps below 1e-32 were split off, larger ones not)
    const double bof = 1.0, L = fr::validity_limit(bof);
    double tau = L;
    for (int k = 0; k < 40; ++k) {
        tau = std::nextafter(tau, 1.0);
        if (k > 0 && k % 4 != 0) continue;
        const auto s = fr::solve_stick_zone(-tau, bof);
        const double root = std::sqrt((1 - tau) * (1 + tau) * ((1 - L) * (1 + L)));
        const double gm = (tau - L) * (tau - L) / (((1 - tau) + tau * (1 - L)) + root);
        const double gp = (tau + L) * (tau + L) / ((1 + tau * L) + root);
        REQUIRE(gm > 0);
        REQUIRE(gm < 1e-8);
        for (const double t : {-0.99, -0.5, 0.0, 0.5, 0.890196078431372495032, 0.999}) {
            fr::gsl::integration_result q{0, 0, 0};
            REQUIRE_NOTHROW(q = fr::gsl::shear_route_gaps(s.alpha(), gm, gp, bof, t));
            CHECK(std::abs(q.value - fr::stick_zone_shear(s, t)) <= 1e-12);
        }
    }
}
