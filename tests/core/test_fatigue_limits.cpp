// Fatigue over the fretting cycle at the limits of its domain (fretting/fatigue.hpp,
// fretting/cycle_contact.hpp): near complete stick, where the stick zone's alpha rounds to 1 and
// its ends lie closer to the edges than the rounding of 1; within a few ulps of an edge; edge
// distances at the machine epsilon; points far from a small contact; material constants near
// the overflow threshold. Errors in ulps of the value, against closed forms evaluated in a wider
// type (docs/robustness.md, Findings).
#include "catch.hpp"

#include <fretting/cycle_contact.hpp>
#include <fretting/fatigue.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

using Catch::Matchers::Contains;
using fretting::contact_edge;
using fretting::cycle_state;

namespace {

template <class T>
T ulps_between(const T& value, const long double& reference) {
    const long double u =
        static_cast<long double>(std::nextafter(static_cast<T>(std::fabs(reference)),
                                                std::numeric_limits<T>::infinity())) -
        std::fabs(static_cast<long double>(static_cast<T>(std::fabs(reference))));
    return static_cast<T>(std::fabs(static_cast<long double>(value) - reference) / u);
}

/// A small deterministic generator of uniform numbers in [0, 1) (the same on every platform).
struct lcg {
    std::uint64_t s;
    double next() {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0);
    }
};

/// The regular part of the edge asymptote of beta/f = 0, S = 0 at tau0 (normalised, f p0 = 1
/// of the shear's share): with r1 = r2 = r, r^2 = (1 - t)/(1 + t), 1 - r^2 = 2t/(1 + t), the
/// trailing edge's (2/pi) [ln 2 - 2 ln(1 + r^2) + 2 ln(1 - r^2)] = (2/pi) (ln 2 + 2 ln t).
long double similar_edge_regular(long double t) {
    const long double pi = 3.141592653589793238462643383279502884L;
    return 2.0L / pi * (std::log(2.0L) + 2.0L * std::log(t));
}

template <class T>
void check_edge_near_complete_stick(T tau0, T f, T b, T max_ulps) {
    CAPTURE(tau0, f, b);
    const auto c = fretting::solve_steady_cycle(tau0, T(0), T(0));
    const auto F = fretting::solve_cycle_fatigue(c, f, fretting::bulk_stress_over_p0<T>{b});
    const long double reg = similar_edge_regular(static_cast<long double>(tau0));
    const long double fl = static_cast<long double>(f), bl = static_cast<long double>(b);
    T worst = 0;
    // first_max and steady_max: the paper's solution at tau0; steady_min its opposite
    for (const cycle_state st : {cycle_state::first_max, cycle_state::steady_max,
                                 cycle_state::steady_min, cycle_state::first_min}) {
        const bool at_max = st == cycle_state::first_max || st == cycle_state::steady_max;
        const long double sgn = at_max ? 1.0L : -1.0L, bulk = at_max ? bl : -bl;
        for (const contact_edge e : {contact_edge::leading, contact_edge::trailing}) {
            const auto a = F.edge_stress_xx(st, e);
            const long double side = e == contact_edge::trailing ? 1.0L : -1.0L;
            const long double want = -1.0L + fl * sgn * side * reg + bulk;
            REQUIRE(std::isfinite(a.inside));
            REQUIRE(std::isfinite(a.outside));
            worst = std::max(worst, ulps_between(a.inside, want));
            worst = std::max(worst, ulps_between(a.outside, want + 1.0L));
        }
    }
    for (const contact_edge e : {contact_edge::leading, contact_edge::trailing}) {
        const auto r = F.edge_stress_xx_range(e);
        const long double side = e == contact_edge::trailing ? 1.0L : -1.0L;
        const long double want = 2.0L * (fl * side * reg + bl);
        REQUIRE(std::isfinite(r.inside));
        CHECK(r.inside == r.outside);
        worst = std::max(worst, ulps_between(r.inside, want));
    }
    INFO("largest error " << worst << " ulps");
    CHECK(worst <= max_ulps);
}

}  // namespace

TEST_CASE("edge asymptotes near complete stick: finite, against (2/pi)(ln 2 + 2 ln tau0)",
          "[fatigue][limits]") {
    // alpha rounds to 1 below tau0 ~ sqrt(eps); the regular part grows like (4/pi) ln tau0.
    // Before: +-inf at tau0 = 2.65e-309 (double) and 1e-5 (float gave 6.549 for 6.109 at the
    // leading edge), 12.41 for 11.97 at tau0 = 1e-9 (double).
    for (const double t : {1e-3, 1e-7, 1e-9, 1e-20, 1e-100, 1e-300, 2.65e-309, 4.9e-324})
        check_edge_near_complete_stick<double>(t, 0.5, 0.25, 8);
    for (const float t : {1e-3f, 1e-5f, 1e-20f, 1e-40f})
        check_edge_near_complete_stick<float>(t, 0.5f, -0.25f, 8);
    for (const long double t : {1e-9L, 1e-300L, 1e-4900L})
        check_edge_near_complete_stick<long double>(t, 0.5L, 0.25L, 8);
}

TEST_CASE("edge asymptote with a subnormal friction coefficient: c = 2 f/pi rounded",
          "[fatigue][limits]") {
    // the log coefficient f (2/pi) of a subnormal f carries the absolute rounding of a
    // subnormal (not a relative one): within one unit of denorm_min of 2 f/pi
    const double f = 2.65e-309;
    const auto c = fretting::solve_steady_cycle(0.3, 0.0, -0.1);
    const auto F = fretting::solve_cycle_fatigue(c, f, fretting::bulk_stress_over_p0<>{0.2});
    const long double want = 2.0L * static_cast<long double>(f) / 3.141592653589793238462643L;
    for (const contact_edge e : {contact_edge::leading, contact_edge::trailing}) {
        const auto a = F.edge_stress_xx(cycle_state::first_max, e);
        CHECK(std::fabs(std::fabs(static_cast<long double>(a.log_coefficient)) - want) <=
              static_cast<long double>(std::numeric_limits<double>::denorm_min()));
    }
}

TEST_CASE("crack near complete stick: the lowest K over the cycle below the highest",
          "[fatigue][limits]") {
    // The cycle's range of K lies below the rounding of K there: the extremes extrapolated from
    // the rounded sums crossed (long double tau0 = 1.1e-4803: cycle_min.K_II above cycle_max by
    // 6e-20; 15 of 300 random loads in long double, 12 in double, 2 in float); the ranges are
    // rounding noise there and must still be >= 0.
    static const auto rules_d = fretting::make_cycle_crack_rules<64, double>();
    static const auto rules_l = fretting::make_cycle_crack_rules<64, long double>();
    lcg g{12345};
    int checked = 0;
    auto check = [&](const auto& F, const auto& rules, auto c, contact_edge e) {
        const auto k = F.crack(rules, e, c);
        CAPTURE(static_cast<double>(F.cycle().tau0()), static_cast<double>(F.friction()),
                static_cast<double>(F.bulk_stress()), static_cast<double>(c));
        CHECK(k.cycle_min.K_I <= k.cycle_max.K_I);
        CHECK(k.cycle_min.K_II <= k.cycle_max.K_II);
        CHECK(k.delta_K_I >= 0);
        CHECK(k.delta_K_II >= 0);
        CHECK(std::isfinite(k.cycle_max.K_I));
        CHECK(std::isfinite(k.cycle_min.K_II));
        ++checked;
    };
    for (int i = 0; i < 40; ++i) {
        const double f = 0.05 + 2 * g.next(), b = -2 + 4 * g.next(), c = 1e-3 + 2 * g.next();
        const contact_edge e = g.next() < 0.5 ? contact_edge::leading : contact_edge::trailing;
        const long double tl = 1.1e-4803L;
        const auto cl = fretting::solve_steady_cycle(tl, 0.0L, 0.0L);
        const auto Fl = fretting::solve_cycle_fatigue(
            cl, static_cast<long double>(f),
            fretting::bulk_stress_over_p0<long double>{static_cast<long double>(b)});
        check(Fl, rules_l, static_cast<long double>(c), e);
        const double td = std::pow(10.0, -300 - 8 * g.next());
        const auto cd = fretting::solve_steady_cycle(td, 0.0, 0.0);
        const auto Fd = fretting::solve_cycle_fatigue(cd, f, fretting::bulk_stress_over_p0<>{b});
        check(Fd, rules_d, c, e);
    }
    // the finding itself
    const auto cl = fretting::solve_steady_cycle(1.1e-4803L, 0.0L, 0.0L);
    const auto Fl = fretting::solve_cycle_fatigue(
        cl, 1.23613L, fretting::bulk_stress_over_p0<long double>{0.686616L});
    check(Fl, rules_l, 0.824576L, contact_edge::leading);
    CHECK(checked == 81);
}

namespace {
template <class T>
void check_extremes_next_to_edges(T f, T max_ulps) {
    // tau0 = 1 with S = -0.5: the steady half-cycle passes through increment zones near
    // complete stick (tt -> 0), whose rounded ends lie up to an ulp off the exact ones
    const auto c = fretting::solve_steady_cycle(T(1), T(0), T(-0.5));
    const auto F = fretting::solve_cycle_fatigue(c, f, fretting::bulk_stress_over_p0<T>{T(0)});
    const auto cl = fretting::solve_steady_cycle(1.0L, 0.0L, -0.5L);
    const auto Fl = fretting::solve_cycle_fatigue(cl, static_cast<long double>(f),
                                                  fretting::bulk_stress_over_p0<long double>{0});
    T worst = 0;
    for (const T edge : {T(-1), T(1)}) {
        T xi = edge;
        for (int k = 1; k <= 8; ++k) {
            xi = std::nextafter(xi, T(0));
            CAPTURE(edge, k);
            const auto ex = F.surface_stress_xx_extremes(xi);
            REQUIRE(std::isfinite(ex.min));
            REQUIRE(std::isfinite(ex.max));
            const T smax = F.surface_stress_xx(cycle_state::steady_max, xi),
                    smin = F.surface_stress_xx(cycle_state::steady_min, xi);
            // the turning points lie within the cycle's extremes
            CHECK(ex.min <= std::min(smax, smin));
            CHECK(ex.max >= std::max(smax, smin));
            const auto r = F.ruiz(xi);
            CHECK(std::isfinite(r.sigma));
            CHECK(r.sigma == std::max(ex.max, T(0)));
            if (!std::is_same<T, long double>::value) {
                const auto el = Fl.surface_stress_xx_extremes(static_cast<long double>(xi));
                worst =
                    std::max({worst, ulps_between(ex.min, el.min), ulps_between(ex.max, el.max)});
            }
        }
    }
    INFO("largest error against long double " << worst << " ulps");
    CHECK(worst <= max_ulps);
}
}  // namespace

TEST_CASE("surface extremes over the cycle and Ruiz within a few ulps of an edge",
          "[fatigue][limits]") {
    // Before: -inf, +inf at xi = -1 + 1 ulp (double, long double), [-14.22, 12.22] for the
    // turning points [-12.69, 10.69] at 2 ulps (the onset of slip located at the rounded zone
    // ends: by up to 2 (2/pi) ln(1/tt) off)
    check_extremes_next_to_edges<double>(0.5, 16);
    check_extremes_next_to_edges<float>(0.5f, 16);
    check_extremes_next_to_edges<long double>(0.5L, 0);
}

TEST_CASE("surface scans at the smallest edge distance: epsilon accepted, below it refused",
          "[fatigue][limits]") {
    const auto cf = fretting::solve_steady_cycle(0.5f, 0.0f, 0.0f);
    const auto ff =
        fretting::solve_cycle_fatigue(cf, 0.5f, fretting::bulk_stress_over_p0<float>{0.1f});
    // before: float d = 6.9e-38 refused as fretting::specimen_stress_pressure: xi = -1; and
    // d = epsilon too (a uniform sample rounded past the end of its interval onto the edge)
    CHECK_THROWS_WITH(ff.largest_tensile_stress(6.9e-38f),
                      Contains("fretting::cycle_fatigue::largest_tensile_stress") &&
                          Contains("edge_distance = 6.9e-38"));
    CHECK_THROWS_WITH(ff.ruiz_max(1e-30f),
                      Contains("fretting::cycle_fatigue::ruiz_max") && Contains("edge_distance"));
    const float ef = std::numeric_limits<float>::epsilon();
    const auto pf = ff.largest_tensile_stress(ef);
    CHECK(std::isfinite(pf.value));
    CHECK(std::fabs(std::fabs(pf.position) - 1.0f) >= ef);
    CHECK(std::isfinite(ff.largest_stress_range(ef).value));
    CHECK(std::isfinite(ff.ruiz_max(ef).sigma_shear.value));
    CHECK(std::isfinite(ff.swt_surface_max({0.3f}, ef).plane.value));
    const auto cd = fretting::solve_steady_cycle(0.5, 0.0, 0.1);
    const auto fd = fretting::solve_cycle_fatigue(cd, 0.5, fretting::bulk_stress_over_p0<>{0.1});
    const double ed = std::numeric_limits<double>::epsilon();
    CHECK(std::isfinite(fd.largest_tensile_stress(cycle_state::steady_max, ed).value));
    CHECK_THROWS_WITH(fd.largest_tensile_stress(ed / 2),
                      Contains("edge_distance") && Contains("<= edge_distance <= 0.25"));
    // the facade in metres: d/a below epsilon refused under its own name
    const fretting::material<float> steel{2e11f, 0.3f};
    const fretting::contact<float> k(steel, steel, fretting::plane_state::plane_strain, 1e5f,
                                     2.5e4f, 0.01f, 0.5f);
    const fretting::contact_cycle<float> cy(k);
    CHECK_THROWS_WITH(
        cy.largest_tensile_stress(cycle_state::steady_max, 1e-12f),
        Contains("fretting::contact_cycle::largest_tensile_stress") && Contains("edge_distance"));
    CHECK_THROWS_WITH(cy.ruiz_max(1e-40f),
                      Contains("fretting::contact_cycle::ruiz_max") && Contains("edge_distance"));
    CHECK(std::isfinite(cy.largest_stress_range(0.02f * ef).value));
}

TEST_CASE("contact_cycle far from a small contact: the far field, as contact takes it",
          "[fatigue][limits][contact]") {
    // before: float x = -1e38, a = 0.01 refused by fretting::cycle_fatigue::stress as xi = -inf
    const fretting::material<float> steel{2e11f, 0.3f};
    const float sigma = 1e6f;  // bulk term S ~ 0.1 (tau0 = 0.5 >= pi |S|/2)
    const fretting::contact<float> k(steel, steel, fretting::plane_state::plane_strain, 1e5f,
                                     2.5e4f, 0.01f, 0.5f,
                                     fretting::specimen_bulk_stress<float>{sigma});
    const fretting::contact_cycle<float> cy(k);
    for (const float x : {-1e38f, 3e38f}) {
        const auto s = cy.stress(cycle_state::steady_max, x, 1e-3f);
        // the tractions' field has decayed: the bulk stress alone
        CHECK(s.xx == Approx(sigma).epsilon(1e-6));
        CHECK(std::fabs(s.yy) < 1e-20f);
        CHECK(std::fabs(s.xy) < 1e-20f);
        CHECK(cy.stress_mean(x, 0.0f).xx == Approx(0.0f).margin(1e-20f));
        CHECK(cy.stress_range(x, 2e38f).xx == Approx(2 * sigma).epsilon(1e-6));
        CHECK(cy.surface_stress_xx(cycle_state::steady_min, x) == Approx(-sigma).epsilon(1e-6));
        const auto w = cy.swt(x, 1e38f);
        CHECK(std::isfinite(w.value));
        CHECK(w.value >= 0);
        CHECK(std::isfinite(cy.fatemi_socie({0.5f, 3e8f}, x, 0.0f).value));
    }
    // a point under an edge whose depth underflows in units of a: on the edge itself (before:
    // refused by the inner fretting::cycle_fatigue::stress as xi = 1)
    const fretting::contact<double> kd(fretting::material<double>{2e11, 0.3},
                                       fretting::material<double>{2e11, 0.3},
                                       fretting::plane_state::plane_strain, 1e5, 2.5e4, 3.0, 0.5);
    const fretting::contact_cycle<double> cd(kd);
    const double y_tiny = std::numeric_limits<double>::denorm_min();
    REQUIRE(y_tiny / 3.0 == 0.0);
    CHECK_THROWS_WITH(cd.stress(cycle_state::steady_max, 3.0, y_tiny),
                      Contains("fretting::contact_cycle::stress") &&
                          Contains("within the rounding of a contact edge"));
    CHECK(std::isfinite(cd.stress(cycle_state::steady_max, 3.0, 1e-300).xx));
}

TEST_CASE("Fatemi-Socie with k near the overflow threshold: finite or refused",
          "[fatigue][limits]") {
    const auto c = fretting::solve_steady_cycle(0.5, 0.0, 0.0);
    const auto F = fretting::solve_cycle_fatigue(c, 0.5, fretting::bulk_stress_over_p0<>{0.1});
    const fretting::elastic_specimen<double> sp{0.3};
    // before: +-inf (k = 1.9e185 with sigma_y = 1e-150 p0)
    CHECK_THROWS_WITH(F.fatemi_socie(sp, {1.9e185, 1e-150}, 0.3, 0.0),
                      Contains("fretting::cycle_fatigue::fatemi_socie") && Contains("k = ") &&
                          Contains("overflows"));
    // k sigma_n/sigma_y finite although k sigma_n is not
    const auto big = F.fatemi_socie(sp, {1e308, 1e300}, 0.3, 0.0);
    const auto ref = F.fatemi_socie(sp, {1.0, 1e-8}, 0.3, 0.0);
    CHECK(std::isfinite(big.value));
    CHECK(big.value == Approx(ref.value).epsilon(1e-12));
    // the facade names itself
    const fretting::material<double> steel{2e11, 0.3};
    const fretting::contact<double> k(steel, steel, fretting::plane_state::plane_strain, 1e5, 2.5e4,
                                      0.01, 0.5);
    const fretting::contact_cycle<double> cy(k);
    CHECK_THROWS_WITH(cy.fatemi_socie({1.9e185, 1e-140}, 0.0, 0.0),
                      Contains("fretting::contact_cycle::fatemi_socie") && Contains("k"));
    CHECK_THROWS_WITH(
        cy.fatemi_socie({0.5, 1e-320}, 0.0, 0.0),
        Contains("fretting::contact_cycle::fatemi_socie") && Contains("yield_stress"));
}

TEST_CASE("Ruiz q_peak near complete stick next to an edge: the increment shear monotone",
          "[fatigue][limits]") {
    // The increment zones' rounded ends put xi = 1 - 3 ulp in the slip zone of one zone and in
    // the stick zone of a later, smaller one: the shear history was not monotone and q_peak came
    // out 1.35 (> f p0). With the ends from the zones' gaps q_peak = q~(tau0), the same in
    // double and long double (found by the fuzzer: tau0 = 2.41e-8, beta/f = S = 0).
    const double tau0 = 2.41302905434892522862e-08, xi = 0.999999999999999666933;
    const auto c = fretting::solve_steady_cycle(tau0, 0.0, 0.0);
    const auto F = fretting::solve_cycle_fatigue(c, 0.5, fretting::bulk_stress_over_p0<>{0.0});
    const auto cl = fretting::solve_steady_cycle(static_cast<long double>(tau0), 0.0L, 0.0L);
    const auto Fl =
        fretting::solve_cycle_fatigue(cl, 0.5L, fretting::bulk_stress_over_p0<long double>{0});
    double x = xi;
    for (int k = 0; k < 6; ++k, x = std::nextafter(x, 0.0)) {
        CAPTURE(k);
        const auto r = F.ruiz(x);
        CHECK(r.shear >= 0);
        CHECK(r.shear <= 1);
        const long double want = Fl.ruiz(static_cast<long double>(x)).shear;
        CHECK(ulps_between(r.shear, want) <= 4);
    }
}
