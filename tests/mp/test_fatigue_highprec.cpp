// Fatigue over the fretting cycle (fretting/fatigue.hpp) at 50 digits:
//  - the stress range over the steady cycle against tanh-sinh quadrature of the Flamant kernels
//    over the increment problem's shear, in cpp_bin_float_50 (an independent route);
//  - the surface range against eqn (15) through eqn (1b), written out, in cpp_bin_float_50;
//  - the double evaluation of the closed forms (stresses at the extremes, ranges, the edge
//    asymptote, SWT, K) against cpp_bin_float_50 from the same double inputs (relative error in
//    units of DBL_EPSILON);
//  - the extremes over the cycle (SWT, Fatemi-Socie, the surface sigma_xx extremes, Ruiz's
//    sigma+) at surface points that start to slip during the half-cycle (the stress history has
//    a cusp at that instant), in double against cpp_bin_float_50;
//  - the edge asymptotes near complete stick (alpha rounding to 1 in double) against the
//    50-digit surface stress at 2^-130 from the edges.
#include "catch.hpp"

#include <fretting/fatigue.hpp>

#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using fretting::contact_edge;
using fretting::cycle_state;

namespace {
using mp = boost::multiprecision::cpp_bin_float_50;
const double eps = std::numeric_limits<double>::epsilon();

double rel(double x, const mp& ref, const mp& scale) {
    return (abs(mp(x) - ref) / scale).convert_to<double>();
}

struct fatigue_case {
    double tau0, S, f, b;
};
const fatigue_case cases[] = {{0.6, 0.0, 0.8, 0.0}, {0.3, 0.1, 0.7, 0.4}, {0.9, -0.2, 0.6, -0.3}};
}  // namespace

TEST_CASE("stress range: tanh-sinh quadrature of the Flamant kernels in 50 digits",
          "[fatigue][mp]") {
    boost::math::quadrature::tanh_sinh<mp> integrator;
    const mp pi = boost::math::constants::pi<mp>();
    double worst = 0;
    for (const auto& k : cases) {
        const auto c = fretting::solve_steady_cycle(mp(k.tau0), mp(0), mp(k.S));
        const fretting::cycle_fatigue<mp> fat(c, mp(k.f),
                                              fretting::bulk_stress_over_p0<mp>{mp(k.b)});
        const auto& inc = c.increment();
        for (double xid : {-0.9, 0.2, 0.97, 1.4})
            for (double yd : {0.05, 0.5}) {
                const mp xi(xid), y(yd);
                // sigma[q~] per f p0: the specimen receives -q~, a tangential force -q~ ds
                // along +x: (2/pi) int q~(s) (X^3, X y^2, X^2 y)/r^4 ds, X = xi - s
                std::vector<mp> cuts{mp(-1), c.lower(), c.upper(), mp(1)};
                if (xi > -1 && xi < 1) cuts.push_back(xi);
                std::sort(cuts.begin(), cuts.end());
                mp out[3] = {0, 0, 0};
                for (int comp = 0; comp < 3; ++comp) {
                    auto g = [&](const mp& s) {
                        const mp X = xi - s, r2 = X * X + y * y;
                        const mp kern = comp == 0 ? X * X * X : (comp == 1 ? X * y * y : X * X * y);
                        return fretting::shear(inc, s) * kern / (r2 * r2);
                    };
                    for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
                        if (cuts[i + 1] > cuts[i])
                            out[comp] += integrator.integrate(g, cuts[i], cuts[i + 1]);
                    out[comp] *= 2 / pi;
                }
                const auto r = fat.stress_range(xi, y);
                const mp want[3] = {2 * (mp(k.f) * out[0] + mp(k.b)), 2 * mp(k.f) * out[1],
                                    2 * mp(k.f) * out[2]};
                const mp got[3] = {r.xx, r.yy, r.xy};
                for (int comp = 0; comp < 3; ++comp)
                    worst = std::max(worst, abs(got[comp] - want[comp]).convert_to<double>());
            }
    }
    WARN("stress range against tanh-sinh quadrature of the Flamant kernels, 50 digits: " << worst
                                                                                         << " p0");
    CHECK(worst < 1e-35);
}

TEST_CASE("surface range: eqn (15) through eqn (1b) in 50 digits", "[fatigue][mp]") {
    // similar materials, no bulk term: Delta sigma_xx = 4 f g~' with pi g~' = ln((1 + t + w)/
    // (1 + t + w')) - ln((1 + t - w)/(1 + t - w')) in the slip zones, 0 in the stick zone
    double worst = 0;
    for (double tau0 : {0.2, 0.6, 0.95}) {
        const mp t(tau0), f(0.7);
        const auto c = fretting::solve_steady_cycle(t, mp(0));
        const fretting::cycle_fatigue<mp> fat(c, f);
        const mp alpha = sqrt(1 - t * t), pi = boost::math::constants::pi<mp>();
        for (int i = -30; i <= 30; ++i) {
            const mp u = mp(0.999) * i / 30;
            mp want = 0;
            if (abs(u) > alpha) {
                const mp w = u + (u > 0 ? 1 : -1) * sqrt(u * u - alpha * alpha),
                         wp = alpha * alpha / w;
                want = 4 * f * (log((1 + t + w) / (1 + t + wp)) - log((1 + t - w) / (1 + t - wp))) /
                       pi;
            }
            worst =
                std::max(worst, abs(fat.surface_stress_xx_range(u) - want).convert_to<double>());
        }
    }
    WARN("surface range against eqn (15) through eqn (1b), 50 digits: " << worst << " p0");
    CHECK(worst < 1e-40);
}

TEST_CASE("fatigue closed forms in double against cpp_bin_float_50", "[fatigue][mp]") {
    static const auto rules_d = fretting::make_cycle_crack_rules<64, double>();
    static const auto rules_m = fretting::make_cycle_crack_rules<64, mp>();
    const fretting::elastic_specimen<double> al{0.33};
    const fretting::elastic_specimen<mp> alm{mp(0.33)};
    double w_stress = 0, w_range = 0, w_edge = 0, w_swt = 0, w_k = 0;
    for (const auto& k : cases) {
        const auto cd = fretting::solve_steady_cycle(k.tau0, 0.0, k.S);
        const auto cm = fretting::solve_steady_cycle(mp(k.tau0), mp(0), mp(k.S));
        const auto fd =
            fretting::solve_cycle_fatigue(cd, k.f, fretting::bulk_stress_over_p0<>{k.b});
        const fretting::cycle_fatigue<mp> fm(cm, mp(k.f),
                                             fretting::bulk_stress_over_p0<mp>{mp(k.b)});
        for (double xi : {-1.2, -0.99, -0.5, 0.1, 0.7, 0.999, 1.0})
            for (double y : {0.0, 1e-3, 0.1, 1.0}) {
                if (y == 0 && std::fabs(xi) == 1) continue;
                for (auto st :
                     {cycle_state::first_max, cycle_state::steady_max, cycle_state::steady_min}) {
                    const auto a = fd.stress(st, xi, y);
                    const auto b = fm.stress(st, mp(xi), mp(y));
                    const mp scale = abs(b.xx) + abs(b.yy) + abs(b.xy);
                    w_stress = std::max({w_stress, rel(a.xx, b.xx, scale), rel(a.yy, b.yy, scale),
                                         rel(a.xy, b.xy, scale)});
                }
                const auto a = fd.stress_range(xi, y);
                const auto b = fm.stress_range(mp(xi), mp(y));
                const mp scale = abs(b.xx) + abs(b.yy) + abs(b.xy);
                w_range = std::max({w_range, rel(a.xx, b.xx, scale), rel(a.yy, b.yy, scale),
                                    rel(a.xy, b.xy, scale)});
            }
        for (auto edge : {contact_edge::leading, contact_edge::trailing})
            for (auto st : {cycle_state::first_max, cycle_state::steady_min}) {
                const auto a = fd.edge_stress_xx(st, edge);
                const auto b = fm.edge_stress_xx(st, edge);
                const mp scale = abs(b.log_coefficient) + abs(b.inside);
                w_edge = std::max({w_edge, rel(a.log_coefficient, b.log_coefficient, scale),
                                   rel(a.inside, b.inside, scale)});
            }
        for (double xi : {-0.95, 0.98, 1.05}) {
            const auto a = fd.swt(al, xi, 0.0);
            const auto b = fm.swt(alm, mp(xi), mp(0));
            if (b.value > 0) w_swt = std::max(w_swt, rel(a.value, b.value, b.value));
        }
        for (double c : {0.02, 0.5}) {
            const auto a = fd.crack(rules_d, c);
            const auto b = fm.crack(rules_m, mp(c));
            const mp scale = abs(b.steady_max.K_I) + abs(b.steady_min.K_I);
            w_k = std::max({w_k, rel(a.steady_max.K_I, b.steady_max.K_I, scale),
                            rel(a.steady_min.K_I, b.steady_min.K_I, scale),
                            rel(a.delta_K_I, b.delta_K_I, scale)});
        }
    }
    WARN("double against 50 digits, in eps: stresses at the extremes "
         << w_stress / eps << ", ranges " << w_range / eps << ", edge asymptotes " << w_edge / eps
         << ", SWT " << w_swt / eps << ", K " << w_k / eps);
    CHECK(w_stress < 64 * eps);
    CHECK(w_range < 64 * eps);
    CHECK(w_edge < 16 * eps);
    CHECK(w_k < 64 * eps);
    // SWT: the critical plane is located to a tolerance, but the value is stationary in the
    // angle (its error second order)
    CHECK(w_swt < 256 * eps);
}

TEST_CASE("extremes over the cycle at points that start to slip during the half-cycle",
          "[fatigue][mp]") {
    // Surface points between the steady stick zone and the edges: each sticks at the start of a
    // half-cycle and slips from the instant the increment's stick zone has shrunk past it; the
    // extremes over the cycle often sit at that instant, a cusp of the history (sqrt-shaped on
    // both sides). The value there is well conditioned in xi except near the edges, where the
    // onset instant moves like sqrt(1 - |xi|): the bound is (128 + 1/(1 - |xi|)) eps.
    const fretting::elastic_specimen<double> al{0.33};
    const fretting::elastic_specimen<mp> alm{mp(0.33)};
    const fretting::fatemi_socie_constants<double> kd{0.6, 1.5};
    const fretting::fatemi_socie_constants<mp> km{mp(0.6), mp(1.5)};
    const fatigue_case loads[] = {{0.6, 0.2, 0.8, 0.3},   {0.3, 0.1, 0.7, 0.4},
                                  {0.9, -0.2, 0.6, -0.3}, {0.6, 0.0, 0.8, 0.0},
                                  {0.5, 0.0, 1.0, 0.0},   {0.95, 0.0, 0.5263, 0.0}};
    double w_swt = 0, w_fs = 0, w_ext = 0, w_ruiz = 0;  // in units of the bound
    double m_swt = 0, m_fs = 0, m_ext = 0, m_ruiz = 0;  // in eps
    int onset_points = 0;
    for (const auto& k : loads) {
        const auto cd = fretting::solve_steady_cycle(k.tau0, 0.0, k.S);
        const auto cm = fretting::solve_steady_cycle(mp(k.tau0), mp(0), mp(k.S));
        const auto fd =
            fretting::solve_cycle_fatigue(cd, k.f, fretting::bulk_stress_over_p0<>{k.b});
        const fretting::cycle_fatigue<mp> fm(cm, mp(k.f),
                                             fretting::bulk_stress_over_p0<mp>{mp(k.b)});
        std::vector<double> xs{0.98, -0.98, 0.999, -0.999};
        for (int i = 1; i <= 4; ++i) {  // across both slip zones of the steady cycle
            xs.push_back(-1 + (cd.lower() + 1) * i / 5.0);
            xs.push_back(cd.upper() + (1 - cd.upper()) * i / 5.0);
        }
        for (double xi : xs) {
            const bool onset = xi < cd.lower() || xi > cd.upper();
            if (onset) ++onset_points;
            const double bound = (128 + 1 / (1 - std::fabs(xi))) * eps;
            const auto a = fd.swt(al, xi, 0.0);
            const auto b = fm.swt(alm, mp(xi), mp(0));
            if (b.value > 0) {
                const double e = rel(a.value, b.value, b.value);
                w_swt = std::max(w_swt, e / bound);
                m_swt = std::max(m_swt, e / eps);
            }
            const auto fa = fd.fatemi_socie(al, kd, xi, 0.0);
            const auto fb = fm.fatemi_socie(alm, km, mp(xi), mp(0));
            const double efs = rel(fa.value, fb.value, fb.value);
            w_fs = std::max(w_fs, efs / bound);
            m_fs = std::max(m_fs, efs / eps);
            // the extremes relative to their spread (either may be near zero)
            const auto sa = fd.surface_stress_xx_extremes(xi);
            const auto sb = fm.surface_stress_xx_extremes(mp(xi));
            const mp scale = abs(sb.max) + abs(sb.min);
            const double ex = std::max(rel(sa.max, sb.max, scale), rel(sa.min, sb.min, scale));
            w_ext = std::max(w_ext, ex / bound);
            m_ext = std::max(m_ext, ex / eps);
            const auto ra = fd.ruiz(xi);
            const auto rb = fm.ruiz(mp(xi));
            const double er =
                std::max(rel(ra.sigma, rb.sigma, scale), rel(ra.shear, rb.shear, abs(rb.shear)));
            w_ruiz = std::max(w_ruiz, er / bound);
            m_ruiz = std::max(m_ruiz, er / eps);
        }
    }
    WARN("extremes over the cycle at " << onset_points
                                       << " points that start to slip during the half-cycle, "
                                          "double against 50 digits, in eps: SWT "
                                       << m_swt << ", Fatemi-Socie " << m_fs
                                       << ", surface sigma_xx extremes " << m_ext << ", Ruiz "
                                       << m_ruiz);
    CHECK(onset_points > 40);
    CHECK(w_swt < 1);
    CHECK(w_fs < 1);
    CHECK(w_ext < 1);
    CHECK(w_ruiz < 1);
}

TEST_CASE("edge asymptotes near complete stick: double against the surface stress in 50 digits",
          "[fatigue][mp]") {
    // alpha rounds to 1 in double here; the reference is the 50-digit surface stress at the
    // distance d = 2^-130 = 7.3e-40 from the edge (far below the zones' gaps, ~tau0^2; a power of
    // two, so that 1 -+ d and the distance back are exact in 166 bits) less c ln(1/d): an
    // independent route to the constant C of the asymptote (error O(d/gap))
    struct near_case {
        double tau0, S;
    };
    const near_case near_cases[] = {{1e-9, 0.0},  {1e-9, 3e-10},  {1e-9, -6e-10},
                                    {1e-6, 5e-7}, {3e-12, 1e-12}, {2e-8, -1.2e-8}};
    const double f = 0.7, b = 0.2;
    const mp d = ldexp(mp(1), -130);
    double worst = 0;  // ulps
    for (const auto& k : near_cases) {
        const auto cd = fretting::solve_steady_cycle(k.tau0, 0.0, k.S);
        const auto cm = fretting::solve_steady_cycle(mp(k.tau0), mp(0), mp(k.S));
        const auto fd = fretting::solve_cycle_fatigue(cd, f, fretting::bulk_stress_over_p0<>{b});
        const fretting::cycle_fatigue<mp> fm(cm, mp(f), fretting::bulk_stress_over_p0<mp>{mp(b)});
        REQUIRE(cd.alpha() > 1 - 1e-11);
        for (auto edge : {contact_edge::leading, contact_edge::trailing}) {
            const mp xe = edge == contact_edge::trailing ? mp(1) : mp(-1);
            const mp inside = xe * (1 - d), outside = xe * (1 + d);
            for (auto st : {cycle_state::first_max, cycle_state::steady_min}) {
                const auto a = fd.edge_stress_xx(st, edge);
                const mp c = fm.edge_stress_xx(st, edge).log_coefficient;
                const mp log_term = c * log(1 / d);
                const mp want_in = fm.surface_stress_xx(st, inside) - log_term;
                const mp want_out = fm.surface_stress_xx(st, outside) - log_term;
                CAPTURE(k.tau0, k.S, static_cast<int>(edge), static_cast<int>(st));
                REQUIRE(std::isfinite(a.inside));
                const double ulp_in = std::fabs(std::nextafter(a.inside, 1e300) - a.inside),
                             ulp_out = std::fabs(std::nextafter(a.outside, 1e300) - a.outside);
                const double e_in = (abs(mp(a.inside) - want_in) / ulp_in).convert_to<double>();
                const double e_out = (abs(mp(a.outside) - want_out) / ulp_out).convert_to<double>();
                CHECK(e_in < 16);
                CHECK(e_out < 16);
                worst = std::max({worst, e_in, e_out});
            }
            const auto r = fd.edge_stress_xx_range(edge);
            const mp c = fm.edge_stress_xx_range(edge).log_coefficient;
            const mp want = fm.surface_stress_xx_range(inside) - c * log(1 / d);
            const double ulp = std::fabs(std::nextafter(r.inside, 1e300) - r.inside);
            const double e = (abs(mp(r.inside) - want) / ulp).convert_to<double>();
            CHECK(e < 16);
            worst = std::max(worst, e);
        }
    }
    WARN("edge asymptotes near complete stick, double against 50 digits: " << worst << " ulps");
    CHECK(worst < 16);
}
