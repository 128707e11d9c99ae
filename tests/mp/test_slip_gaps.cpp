// The slip next to a stick zone that nearly touches an edge (near-side gap g = 1 - |eps| - alpha
// from 1e-6 down to 1e-15), in double and long double, against the exact slip of the same load
// (tau, lambda): the closed form in cpp_bin_float_50 from the zone solved in 50 digits, at points
// between the stick-zone end and the edges, 1e-15 .. 1e-3 from the end; the scalar slip and the
// batch slip (fretting::slip on arrays, every kernel the machine runs; long double: the scalar
// function point by point).
//
// The bound is a few ulps of the slip plus its conditioning with respect to the inputs tau and
// lambda (their rounding to the type, measured by central differences in 50 digits); xi is exact
// in both. Next to a tiny gap that conditioning is small (the near end is pinned to the edge:
// d(end)/d tau ~ sqrt(g)), and the slip ~ D^(3/2) at a distance D from the end. It formerly took
// D as |u| - alpha from the rounded eps and alpha, whose rounding (~DBL_EPSILON) was its whole
// error there: up to 1.8e7 (double) and 4.4e6 (long double) times the bound; lambda = 1.356,
// tau = -0.97215 (g = 2.3e-10) gave a relative error of 1.6e-6 1e-11 from the end.
#include "catch.hpp"

#include "accuracy.hpp"

#include <fretting/batch.hpp>
#include <fretting/slip.hpp>

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>
#include <vector>

namespace {
using mp = boost::multiprecision::cpp_bin_float_50;

mp exact_slip(const mp& tau, const mp& lambda, const mp& xi) {
    return fretting::slip(fretting::solve_stick_zone(tau, lambda), xi);
}

// eps_type (|tau dg/dtau| + |lambda dg/dlambda|) of g at fixed xi: the change of the slip under
// the rounding of its load to the type (central differences in 50 digits).
mp load_condition(const mp& tau, const mp& lambda, const mp& xi, const mp& eps_type) {
    const mp h("1e-24");
    const mp dt =
        (exact_slip(tau * (1 + h), lambda, xi) - exact_slip(tau * (1 - h), lambda, xi)) / (2 * h);
    const mp dl =
        (exact_slip(tau, lambda * (1 + h), xi) - exact_slip(tau, lambda * (1 - h), xi)) / (2 * h);
    return eps_type * (abs(dt) + abs(dl));
}

struct worst_case {
    double scalar = 0, batch = 0;  // |error| / (eps |g| + load condition)
};

// Loads of the type with a near-side gap ~ g: |tau| = L + sqrt(2 g (1 - L^2)) (L = tanh(pi
// |lambda|/2)), both signs of tau; the points on both sides of the stick zone at distances
// 1e-15 .. 1e-3 from its ends (within the gap on the near side).
template <class Real>
worst_case check_type() {
    const mp pi = boost::math::constants::pi<mp>();
    const mp eps_type = std::numeric_limits<Real>::epsilon();
    using fretting::batch_kernel;
    const std::vector<batch_kernel> kernels =
        std::is_same<Real, double>::value
            ? std::vector<batch_kernel>{batch_kernel::vector128, batch_kernel::avx2,
                                        batch_kernel::avx512}
            : std::vector<batch_kernel>{batch_kernel::automatic};
    worst_case worst;
    for (const double lam : {0.3, 1.356, -0.8}) {
        for (const double gap : {1e-6, 1e-8, 1e-10, 1e-12, 1e-15}) {
            for (const double sg : {1.0, -1.0}) {
                const Real lambda = static_cast<Real>(lam);
                const mp L = tanh(pi * abs(mp(lambda)) / 2);
                const Real tau = static_cast<Real>(sg * (L + sqrt(2 * mp(gap) * (1 - L * L))));
                const auto s = fretting::solve_stick_zone(tau, lambda);
                const auto sm = fretting::solve_stick_zone(mp(tau), mp(lambda));
                const mp gap_lower = 1 + sm.lower(), gap_upper = 1 - sm.upper();
                REQUIRE(std::min(gap_lower, gap_upper) < 2 * gap);
                std::vector<Real> xs;
                std::vector<mp> refs, bounds;
                for (int side = 0; side < 2; ++side) {
                    const bool lower = side == 0;
                    const mp end = lower ? sm.lower() : sm.upper();
                    const mp room = lower ? gap_lower : gap_upper;
                    std::vector<mp> distances;
                    for (double d = 1e-15; d <= 1.001e-3 && d < room; d *= 10)
                        distances.push_back(mp(d));
                    if (room < 1) distances.push_back(room / 2);  // mid-way to the near edge
                    for (const mp& d : distances) {
                        const Real xi = static_cast<Real>(lower ? end - d : end + d);
                        if (std::fabs(xi) == Real(1)) continue;  // the point rounds to the edge
                        const mp x(xi);
                        const mp ref = exact_slip(mp(tau), mp(lambda), x);
                        REQUIRE(ref != 0);
                        const mp bound =
                            eps_type * abs(ref) + load_condition(mp(tau), mp(lambda), x, eps_type);
                        const Real g = fretting::slip(s, xi);
                        const double e = static_cast<double>(abs(mp(g) - ref) / bound);
                        INFO("lambda = " << lam << ", tau = " << static_cast<double>(tau)
                                         << ", gap = " << static_cast<double>(room) << ", distance "
                                         << d << " from the " << (lower ? "lower" : "upper")
                                         << " end: slip " << static_cast<double>(g) << ", exact "
                                         << static_cast<double>(ref) << ", error " << e
                                         << " x (1 ulp + load condition)");
                        CHECK(e <= 16);
                        worst.scalar = std::max(worst.scalar, e);
                        xs.push_back(xi);
                        refs.push_back(ref);
                        bounds.push_back(bound);
                    }
                }
                // the same points through the batch slip, every kernel this machine runs
                for (const fretting::batch_kernel kernel : kernels) {
                    if (!fretting::batch_kernel_available(kernel)) continue;
                    std::vector<Real> gb(xs.size());
                    fretting::slip(s, xs.data(), gb.data(), xs.size(), kernel);
                    for (std::size_t i = 0; i < xs.size(); ++i) {
                        const double e = static_cast<double>(abs(mp(gb[i]) - refs[i]) / bounds[i]);
                        INFO("lambda = " << lam << ", tau = " << static_cast<double>(tau)
                                         << ", xi = " << static_cast<double>(xs[i]) << ": "
                                         << fretting::batch_kernel_name(kernel) << " slip "
                                         << static_cast<double>(gb[i]) << ", exact "
                                         << static_cast<double>(refs[i]) << ", error " << e
                                         << " x (1 ulp + load condition)");
                        CHECK(e <= 16);
                        worst.batch = std::max(worst.batch, e);
                    }
                }
            }
        }
    }
    return worst;
}
}  // namespace

TEST_CASE("slip next to a tiny gap against the exact slip of the load", "[slip][mp]") {
    const worst_case d = check_type<double>();
    const worst_case ld = check_type<long double>();
    std::printf(
        "slip next to tiny gaps vs cpp_bin_float_50, worst error / (1 ulp + load condition): "
        "double %.3g (batch %.3g), long double %.3g (batch %.3g)\n",
        d.scalar, d.batch, ld.scalar, ld.batch);
}
