// Batch evaluation (batch.hpp): agreement with the scalar shear and slip to a few ulps, bad
// input refused before anything is written, in-place evaluation, every tail length.
#include "catch.hpp"

#include <fretting/batch.hpp>
#include <fretting/shear.hpp>
#include <fretting/slip.hpp>
#include <fretting/stick_zone.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace {

// Distance in units in the last place of the larger magnitude (0 for equal values).
template <class Real>
Real ulps(Real a, Real b) {
    if (a == b) return Real(0);
    const Real scale = std::fmax(std::fabs(a), std::fabs(b));
    const Real ulp = scale >= std::numeric_limits<Real>::min()
                         ? scale * std::numeric_limits<Real>::epsilon()
                         : std::numeric_limits<Real>::denorm_min();
    return std::fabs(a - b) / ulp;
}

// Positions: a uniform grid over the contact, the stick-zone ends and their neighbours, the
// edges, and points a few ulps inside them.
template <class Real>
std::vector<Real> positions(const fretting::stick_zone<Real>& s, std::size_t grid) {
    std::vector<Real> x;
    for (std::size_t i = 0; i <= grid; ++i)
        x.push_back(Real(-1) + Real(2) * static_cast<Real>(i) / static_cast<Real>(grid));
    const Real inf = std::numeric_limits<Real>::infinity();
    for (Real end : {s.lower(), s.upper(), -s.lower(), -s.upper(), Real(-1), Real(1)}) {
        Real lo = end, hi = end;
        for (int k = 0; k < 4; ++k) {
            lo = std::nextafter(lo, -inf);
            hi = std::nextafter(hi, inf);
            for (Real v : {lo, hi, end})
                if (std::fabs(v) <= Real(1)) x.push_back(v);
        }
    }
    return x;
}

template <class Real>
struct zone_case {
    Real tau, beta_over_f;
};

template <class Real>
std::vector<zone_case<Real>> zone_cases() {
    std::vector<zone_case<Real>> c = {
        {Real(0.5), Real(0)},
        {Real(0.9), Real(-0.11) / Real(0.5)},
        {Real(-0.7), Real(0.2)},
        {Real(0.3), Real(-0.05)},
        {Real(1e-6), Real(0)},
        {Real(-1e-6), Real(0)},
        {Real(1) - Real(1e-6), Real(0.3)},
        {Real(0.999), Real(-0.3)},
        {Real(1), Real(0.1)},
        {Real(0), Real(0)},
    };
    // stick zone touching / close to an edge
    for (Real lam : {Real(0.1), Real(-0.2)}) {
        const Real limit = fretting::validity_limit(lam);
        c.push_back({limit, lam});
        c.push_back({-limit * (Real(1) + Real(16) * std::numeric_limits<Real>::epsilon()), lam});
    }
    return c;
}

template <class Real>
void check_shear_agreement(Real max_ulps) {
    for (const auto& zc : zone_cases<Real>()) {
        const auto s = fretting::solve_stick_zone(zc.tau, zc.beta_over_f);
        const std::vector<Real> x = positions(s, 997);
        std::vector<Real> q(x.size());
        fretting::shear(s, x.data(), q.data(), x.size());
        Real worst = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            const Real ref = fretting::shear(s, x[i]);
            const Real d = ulps(q[i], ref);
            if (d > worst) worst = d;
            // the result is a shear value: never NaN, |q| <= 1
            REQUIRE(std::fabs(q[i]) <= Real(1));
        }
        INFO("tau = " << zc.tau << ", beta/f = " << zc.beta_over_f << ", worst = " << worst);
        CHECK(worst <= max_ulps);
    }
}

template <class Real>
void check_slip_agreement() {
    for (const auto& zc : zone_cases<Real>()) {
        if (zc.tau == Real(0)) continue;
        const auto s = fretting::solve_stick_zone(zc.tau, zc.beta_over_f);
        std::vector<Real> x = positions(s, 501);
        std::vector<Real> g(x.size());
        fretting::slip(s, x.data(), g.data(), x.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
            const Real ref = fretting::slip(s, x[i]);
            INFO("tau = " << zc.tau << ", xi = " << x[i]);
            CHECK((g[i] == ref || (std::isnan(ref) && std::isnan(g[i]))));
        }
    }
}

}  // namespace

TEST_CASE("batch shear agrees with the scalar shear to a few ulps", "[batch]") {
    check_shear_agreement<double>(4);
    check_shear_agreement<float>(4);
    check_shear_agreement<long double>(0);  // the scalar function point by point
}

TEST_CASE("batch slip is the scalar slip bit for bit", "[batch]") {
    check_slip_agreement<double>();
    check_slip_agreement<float>();
    check_slip_agreement<long double>();
}

TEST_CASE("batch shear: every length, in place, n = 0", "[batch]") {
    const auto s = fretting::solve_stick_zone(0.6, -0.1);
    for (std::size_t n = 0; n <= 19; ++n) {
        std::vector<double> x(n), q(n, 42.0);
        for (std::size_t i = 0; i < n; ++i)
            x[i] = -1.0 + 2.0 * static_cast<double>(i) / static_cast<double>(n + 1);
        fretting::shear(s, x.data(), q.data(), n);
        std::vector<double> in_place = x;
        fretting::shear(s, in_place.data(), in_place.data(), n);
        for (std::size_t i = 0; i < n; ++i) {
            CHECK(ulps(q[i], fretting::shear(s, x[i])) <= 4.0);
            CHECK(in_place[i] == q[i]);
        }
        std::vector<double> g(n), g_in_place = x;
        fretting::slip(s, x.data(), g.data(), n);
        fretting::slip(s, g_in_place.data(), g_in_place.data(), n);
        for (std::size_t i = 0; i < n; ++i) CHECK(g_in_place[i] == g[i]);
    }
    // n = 0 accepts null pointers
    fretting::shear<double>(s, nullptr, nullptr, 0);
    fretting::slip<double>(s, nullptr, nullptr, 0);
}

TEST_CASE("batch shear at full slip and without load", "[batch]") {
    const double x[] = {-1.0, -0.3, 0.0, 0.5, 1.0};
    double q[5];
    const auto full = fretting::solve_stick_zone(-1.0, 0.2);
    fretting::shear(full, x, q, 5);
    for (double v : q) CHECK(v == -1.0);
    const auto none = fretting::solve_stick_zone(0.0, 0.0);
    fretting::shear(none, x, q, 5);
    for (std::size_t i = 0; i < 5; ++i) CHECK(q[i] == fretting::shear(none, x[i]));
}

TEST_CASE("batch evaluation refuses bad input and writes nothing", "[batch][errors]") {
    const auto s = fretting::solve_stick_zone(0.5, 0.0);
    double out[4] = {7, 7, 7, 7};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double bad_range[4] = {0.0, 0.5, 1.0 + 1e-15, 0.0};
    const double bad_nan[4] = {0.0, nan, 0.0, 0.0};
    const double bad_inf[4] = {0.0, 0.0, 0.0, -std::numeric_limits<double>::infinity()};
    for (const double* bad : {bad_range, bad_nan, bad_inf}) {
        CHECK_THROWS_AS(fretting::shear(s, bad, out, 4), fretting::input_error);
        CHECK_THROWS_AS(fretting::slip(s, bad, out, 4), fretting::input_error);
    }
    for (double v : out) CHECK(v == 7.0);
    CHECK_THROWS_AS(fretting::shear<double>(s, nullptr, out, 4), fretting::input_error);
    CHECK_THROWS_AS(fretting::shear(s, bad_nan, nullptr, 4), fretting::input_error);
    CHECK_THROWS_AS(fretting::slip<double>(s, nullptr, out, 1), fretting::input_error);
    try {
        fretting::shear(s, bad_range, out, 4);
    } catch (const fretting::input_error& e) {
        CHECK(e.function() == "fretting::shear");
        CHECK(e.parameter() == "xi[2]");
    }
    const float badf[2] = {0.0f, 2.0f};
    float outf[2];
    CHECK_THROWS_AS(fretting::shear(fretting::solve_stick_zone(0.5f, 0.0f), badf, outf, 2),
                    fretting::input_error);
}

// Regression: a caller's uninitialised output array must not trigger g++ -O3
// -Wmaybe-uninitialized inside the header (the tests build with -Werror).
TEST_CASE("batch calls accept an uninitialised output array", "[batch]") {
    const auto s = fretting::solve_stick_zone(0.5, 0.1);
    const double xs[5] = {-1.0, -0.5, 0.0, 0.5, 1.0};
    double qs[5];
    double gs[5];
    fretting::shear(s, xs, qs, 5);
    fretting::slip(s, xs, gs, 5);
    for (int i = 0; i < 5; ++i) {
        const double q = fretting::shear(s, xs[i]);
        CHECK(std::abs(qs[i] - q) <= 8 * std::numeric_limits<double>::epsilon() * std::abs(q));
        CHECK(gs[i] == fretting::slip(s, xs[i]));  // the batch slip is the scalar loop
    }
}
