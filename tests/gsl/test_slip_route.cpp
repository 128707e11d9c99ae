// Slip closed forms (slip.hpp) against the paper's numerical route, eqn (15) by GSL quadrature
// with the stick-zone term from its integral (gsl/slip_route.hpp), over a grid of
// (tau, beta/f, xi) including the hard cases: near full slip, near complete stick, the stick
// zone near a contact edge, points next to the stick-zone ends and at the contact edges.
#include "catch.hpp"

#include <fretting/gsl/slip_route.hpp>
#include <fretting/slip.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {
struct worst {
    double err = 0;
    double tau = 0, lam = 0, xi = 0;
    void see(double e, double t, double l, double x) {
        if (e > err) {
            err = e;
            tau = t;
            lam = l;
            xi = x;
        }
    }
};

// Points of both slip zones at relative distances r of the zone from the stick-zone end, up to
// the contact edge. Next to the stick-zone end the route itself loses accuracy: there eqn (15)
// integrated is a sum of O(D) terms (D the distance from the end) that cancel to O(D^(3/2)),
// so GSL's 1e-12 on the stick term becomes ~1e-12 (zone/D) in g; at r = 1e-3 in the tiny slip
// zones of near complete stick that is 1e-9. The slip near the stick-zone ends is therefore
// checked against the route through its gradient (no such cancellation: checked at every r
// here) and against cpp_bin_float_50 (tests/mp/test_slip_highprec.cpp).
std::vector<double> zone_points(const fretting::stick_zone<double>& s, bool near_end) {
    std::vector<double> xs;
    const double lo = s.lower(), hi = s.upper();
    const double all[] = {1e-3, 1e-2, 0.1, 0.3, 0.6, 0.9, 0.999, 1.0};
    for (double r : all) {
        if (!near_end && r < 0.1) continue;
        if (hi < 1) xs.push_back(std::min(1.0, hi + r * (1 - hi)));
        if (lo > -1) xs.push_back(std::max(-1.0, lo - r * (lo + 1)));
    }
    return xs;
}
}  // namespace

TEST_CASE("Slip: closed form against quadrature of eqn (15) to 1e-10", "[slip][route]") {
    worst wg, wd, we;
    std::vector<std::pair<double, double>> cases;
    for (double tau : {0.05, 0.2, 0.5, 0.8, 0.9, 0.99, 0.9999, 1 - 1e-6, 1 - 1e-10, 1.0})
        for (double lam : {-0.6, -0.22, -0.05, 0.0, 0.1, 0.3})
            if (tau >= fretting::validity_limit(lam)) cases.emplace_back(tau, lam);
    // hard cases: near complete stick, stick zone near an edge (both signs of beta), large beta/f
    cases.emplace_back(0.01, 0.0);
    cases.emplace_back(fretting::validity_limit(0.3) + 1e-3, 0.3);
    cases.emplace_back(fretting::validity_limit(-0.2) + 1e-2, -0.2);
    cases.emplace_back(fretting::validity_limit(0.1) + 1e-4, 0.1);
    cases.emplace_back(0.999, 1.5);
    cases.emplace_back(-0.7, -0.15);  // Q < 0
    for (const auto& c : cases) {
        const auto s = fretting::solve_stick_zone(c.first, c.second);
        const auto e = fretting::edge_slip(s);
        const double scale = std::max(std::fabs(e.leading), std::fabs(e.trailing));
        // Not in the grid: tau = 1e-3, beta = 0 (slip zones of width 1 - alpha = 5e-7, g ~ 1e-9
        // .. 1e-12): there g is a 1e-3 remainder of the route's O(D ln D) terms, its 1e-12
        // becomes ~1e-8, and QAGS fails (GSL_ESING) on the kernel next to the edge. That case
        // is checked against cpp_bin_float_50 (tests/mp), where the closed form agrees to 1e-15.
        // Likewise any slip zone narrower than 0.02 a (the stick zone next to an edge, near
        // complete stick): the route reaches only ~1e-9 there; such zones are checked in tests/mp.
        const auto tiny_zone = [&](double x) {
            return x > s.upper() ? 1 - s.upper() < 0.02 : s.lower() + 1 < 0.02;
        };
        for (double xi : zone_points(s, false)) {
            if (tiny_zone(xi)) continue;
            const double g = fretting::slip(s, xi);
            const auto r = fretting::gsl::slip_route(s, xi);
            INFO("tau = " << c.first << ", beta/f = " << c.second << ", xi = " << xi
                          << ": g = " << g << ", route " << r.value << " +- " << r.abserr);
            const double err = std::fabs(g - r.value) / std::fabs(r.value);
            CHECK(err < 1e-10);
            wg.see(err, c.first, c.second, xi);
        }
        for (double xi : zone_points(s, true)) {
            INFO("tau = " << c.first << ", beta/f = " << c.second << ", xi = " << xi);
            if (std::fabs(xi) < 1 && !tiny_zone(xi)) {
                const double d = fretting::slip_gradient(s, xi);
                const auto rd = fretting::gsl::slip_gradient_route(s, xi);
                const double errd = std::fabs(d - rd.value) / std::fabs(rd.value);
                CHECK(errd < 1e-10);
                wd.see(errd, c.first, c.second, xi);
            }
        }
        if (scale > 0 && !tiny_zone(-1.0) && !tiny_zone(1.0)) {
            const auto re = fretting::gsl::edge_slip_route(s);
            const double err =
                std::max(std::fabs(re.leading - e.leading) / std::fabs(re.leading),
                         std::fabs(re.trailing - e.trailing) / std::fabs(re.trailing));
            CHECK(err < 1e-10);
            we.see(err, c.first, c.second, 0);
        }
    }
    std::printf("slip vs route: max rel error %.3g (tau %.17g, beta/f %g, xi %.17g)\n", wg.err,
                wg.tau, wg.lam, wg.xi);
    std::printf("gradient vs route: max rel error %.3g (tau %.17g, beta/f %g, xi %.17g)\n", wd.err,
                wd.tau, wd.lam, wd.xi);
    std::printf("edge slips vs route: max rel error %.3g (tau %.17g, beta/f %g)\n", we.err, we.tau,
                we.lam);
}

TEST_CASE("Slip route: Table 1's last column by quadrature", "[slip][route][paper]") {
    const double beta = -0.11;
    auto sum = [&](double f) {
        const auto e =
            fretting::gsl::edge_slip_route(fretting::solve_stick_zone(0.5 / f, beta / f));
        return e.leading + e.trailing;
    };
    const double s0 = sum(0.5);
    const double f[] = {5.0 / 9.0, 0.625, 5.0 / 7.0, 5.0 / 6.0, 1.0};
    const double printed[] = {0.801, 0.673, 0.567, 0.474, 0.387};
    for (int i = 0; i < 5; ++i) {
        const double column = f[i] * sum(f[i]) / (0.5 * s0);
        INFO("f = " << f[i] << ": " << column);
        CHECK(std::fabs(column - printed[i]) < 0.0025);
    }
}

// A stick zone on the validity limit touches a contact edge exactly (x- = alpha or x+ = alpha):
// the kernel's arctangent at that end is its limit pi/2, not 0/0.
TEST_CASE("slip route on a stick zone touching an edge", "[slip_route][regression]") {
    for (double b : {-0.2972750263513555, 0.3, -0.22}) {
        const auto s = fretting::solve_stick_zone(fretting::validity_limit(b), b);
        for (double sg : {1.0, -1.0}) {
            const auto z = fretting::solve_stick_zone(sg * s.tau(), b);
            // the slip zone away from the touching end: the far side of the stick zone
            const double far = b < 0 ? -1.0 : 1.0;  // Q > 0: the zone drifts to the other edge
            for (double w : {0.3, 0.7, 1.0}) {
                const double edge_side = sg * far;
                const double xi = edge_side > 0 ? z.upper() + w * (1 - z.upper())
                                                : z.lower() - w * (1 + z.lower());
                INFO("b = " << b << ", tau = " << z.tau() << ", xi = " << xi);
                fretting::gsl::slip_route_result r{};
                REQUIRE_NOTHROW(r = fretting::gsl::slip_route(z, xi, {0.0, 1e-10, 1000}));
                const double g = fretting::slip(z, xi);
                CHECK(std::fabs(r.value - g) <= 1e-9 * std::fabs(g) + 1e-15);
            }
        }
    }
}

TEST_CASE("slip gradient route next to a tiny near-side gap", "[slip_route][regression]") {
    // A stick zone whose gap g to the near edge is tiny (|tau| just above the validity limit):
    // the gradient ~ sqrt(D) at a distance D from the zone's end. Both forms take D from the
    // exact gap and the exact distance to the edge; from the rounded eps and alpha it carried
    // their rounding (lambda = 1.356, tau = -0.97215, g = 2.3e-10: route and closed form 1.5e-8
    // apart 1e-11 from the end, each ~7e-8 from the exact gradient of the load). What is left
    // (up to 1.2e-10 at g = 1e-13, 1e-15 from the end) is the rounding of the zone's geometry in
    // each form, within the conditioning of the gradient in tau and lambda there, and the
    // quadrature's error.
    const double pi = fretting::numbers::pi<double>();
    double worst = 0;
    for (const double lam : {1.356, -0.8, 0.3}) {
        for (const double gap : {1e-6, 1e-10, 1e-13}) {
            for (const double sg : {1.0, -1.0}) {
                const double L = std::tanh(pi * std::fabs(lam) / 2);
                const double tau = sg * (L + std::sqrt(2 * gap * (1 - L) * (1 + L)));
                const auto s = fretting::solve_stick_zone(tau, lam);
                // the end next to an edge
                const bool upper_near = 1 - s.upper() < 1 + s.lower();
                const double end = upper_near ? s.upper() : s.lower();
                const double room = upper_near ? 1 - end : 1 + end;
                for (double d = 1e-15; d < room; d *= 10) {
                    const double xi = upper_near ? end + d : end - d;
                    if (std::fabs(xi) >= 1) continue;
                    const double c = fretting::slip_gradient(s, xi);
                    const auto r = fretting::gsl::slip_gradient_route(s, xi);
                    INFO("lambda = " << lam << ", tau = " << tau << ", xi = " << xi << ": closed "
                                     << c << ", route " << r.value);
                    const double e = std::fabs(r.value - c) / (1 + std::fabs(c));
                    CHECK(e <= 5e-10);
                    worst = std::max(worst, e);
                }
            }
        }
    }
    std::printf("slip gradient next to tiny gaps: route - closed form %.3g (1 + |gradient|)\n",
                worst);
}
