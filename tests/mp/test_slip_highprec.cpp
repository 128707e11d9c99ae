// Slip closed forms in double against the same closed forms in cpp_bin_float_50 (the reference:
// 50 digits, from the same double inputs tau and beta/f), at the hard cases: near full slip
// (1 - tau down to 1e-14), near complete stick, the stick zone next to a contact edge, large
// beta/f. Edge slips and Delta within 1e-12 relative; the slip at points across both zones.
#include "catch.hpp"

#include <fretting/slip.hpp>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {
using mp = boost::multiprecision::cpp_bin_float_50;

double rel(double x, const mp& ref) {
    const mp d = abs(mp(x) - ref);
    return ref == 0 ? d.convert_to<double>() : (d / abs(ref)).convert_to<double>();
}

struct hard_case {
    double tau, lam;
};

std::vector<hard_case> hard_cases() {
    std::vector<hard_case> c;
    for (double d : {1e-14, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4})
        for (double lam : {-0.22, 0.0, 0.3}) c.push_back({1 - d, lam});
    for (double t : {1e-6, 1e-4, 1e-3, 1e-2}) c.push_back({t, 0.0});
    for (double lam : {-0.3, 0.1, 0.3, 1.0})
        for (double d : {1e-3, 1e-2, 0.1})
            if (fretting::validity_limit(lam) + d <= 1)
                c.push_back({fretting::validity_limit(lam) + d, lam});
    c.push_back({0.999, 2.0});
    c.push_back({-0.9, -0.11 / 0.555});
    c.push_back({1.0, 0.5});
    return c;
}
}  // namespace

TEST_CASE("Edge slips and Delta against cpp_bin_float_50", "[slip][mp]") {
    double worst_edge = 0, worst_delta = 0;
    for (const hard_case& h : hard_cases()) {
        const auto sd = fretting::solve_stick_zone(h.tau, h.lam);
        const auto sm = fretting::solve_stick_zone(mp(h.tau), mp(h.lam));
        const auto ed = fretting::edge_slip(sd);
        const auto em = fretting::edge_slip(sm);
        INFO("tau = " << h.tau << ", beta/f = " << h.lam);
        const double el = rel(ed.leading, em.leading), et = rel(ed.trailing, em.trailing);
        const double dr = rel(fretting::slip_ratio(sd), fretting::slip_ratio(sm));
        CHECK(el < 1e-12);
        CHECK(et < 1e-12);
        CHECK(dr < 1e-12);
        worst_edge = std::max({worst_edge, el, et});
        worst_delta = std::max(worst_delta, dr);
        CHECK(rel(fretting::full_slip_amplitude(h.lam), fretting::full_slip_amplitude(mp(h.lam))) <
              1e-14);
    }
    std::printf("vs cpp_bin_float_50: edge slips max rel error %.3g, Delta %.3g\n", worst_edge,
                worst_delta);
}

TEST_CASE("Slip along the contact against cpp_bin_float_50", "[slip][mp]") {
    double worst = 0;
    for (const hard_case& h : hard_cases()) {
        const auto sd = fretting::solve_stick_zone(h.tau, h.lam);
        const auto sm = fretting::solve_stick_zone(mp(h.tau), mp(h.lam));
        const double lo = sd.lower(), hi = sd.upper();
        for (double r : {1e-3, 1e-2, 0.1, 0.5, 0.9, 0.999, 1.0}) {
            for (double xi : {hi + r * (1 - hi), lo - r * (lo + 1)}) {
                if (!(std::fabs(xi) <= 1) || (xi >= lo && xi <= hi)) continue;
                const double g = fretting::slip(sd, xi);
                const mp gm = fretting::slip(sm, mp(xi));
                if (gm == 0) continue;  // xi in the mp stick zone (rounding of its ends)
                // The double stick zone's ends differ from the 50-digit ones by ~1e-16; at a
                // distance D from the end the slip (~D^(3/2)) inherits 1.5e-16/D of it.
                const double D = std::fabs(xi > hi ? xi - hi : lo - xi);
                const double cond = 1.5 * 2.2e-16 * (1 + std::fabs(xi)) / D;
                INFO("tau = " << h.tau << ", beta/f = " << h.lam << ", xi = " << xi);
                const double e = rel(g, gm);
                CHECK(e < 1e-12 + 4 * cond);
                worst = std::max(worst, e / (1 + 1e12 * 4 * cond));
            }
        }
    }
    std::printf("vs cpp_bin_float_50: slip max rel error (conditioning removed) %.3g\n", worst);
}
