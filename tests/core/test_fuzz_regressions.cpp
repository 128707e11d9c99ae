// Regression checks of the inputs the fuzzer (tests/fuzz, docs/robustness.md "Findings") found in
// the core headers: each case failed before its fix (a NaN, an infinity, a refusal of valid input
// or under another function's name, a wrong rule) and is checked here against the documented
// behaviour.
#include "catch.hpp"

#include <fretting/fretting.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace fr = fretting;

namespace {
const double dmin = std::numeric_limits<double>::denorm_min();

template <class F>
std::string refusal_function(F&& f) {
    try {
        f();
    } catch (const fr::input_error& e) {
        return e.function() + " / " + e.parameter();
    }
    return "accepted";
}
}  // namespace

TEST_CASE("fuzz regression: csqrt of a subnormal purely imaginary number", "[fuzz]") {
    // (m + |re|)/2 rounded to 0 at |a| = denorm_min: the imaginary part was +inf
    const auto r = fr::detail::csqrt(fr::detail::cplx<double>{0.0, dmin});
    const double expected = std::sqrt(dmin) / std::sqrt(2.0);  // sqrt(i d) = sqrt(d/2) (1 + i)
    CHECK(std::abs(r.re - expected) <= 4 * std::numeric_limits<double>::epsilon() * expected);
    CHECK(std::abs(r.im - expected) <= 4 * std::numeric_limits<double>::epsilon() * expected);
    const auto n = fr::detail::csqrt(fr::detail::cplx<double>{-dmin, 0.0});
    CHECK(n.re == 0.0);
    CHECK(n.im == std::sqrt(dmin));
}

TEST_CASE("fuzz regression: tau = Q/(f P) with a subnormal f P", "[fuzz]") {
    // f P = 1.2e-310 is subnormal: Q/(f P) carried its rounding (3.2e-15 relative)
    const double f = 1e-150, P = 1.2345678e-160, Q = 0.3 * 1.2345678e-310;
    const auto c = fr::contact<double>::from_constants(1e-11, 0.0, P, Q, 1e-3, f);
    const long double ref =
        static_cast<long double>(Q) / (static_cast<long double>(f) * static_cast<long double>(P));
    CHECK(std::abs(static_cast<long double>(c.tau()) - ref) <=
          2 * static_cast<long double>(std::numeric_limits<double>::epsilon()) * ref);
    CHECK(fr::detail::force_ratio(Q, f, P) == c.tau());
}

TEST_CASE("fuzz regression: contact members far from a small contact", "[fuzz]") {
    // x/a overflows (1e305/1e-9): the stress there is the far field, not a refusal of xi = inf
    const auto c = fr::contact<double>::from_constants(1e-11, 0.0, 1e3, 500.0, 1e-9, 1.0);
    const auto sx = c.specimen_stress(1e305, 1.0);
    CHECK(std::isfinite(sx.xx));
    CHECK(std::isfinite(sx.yy));
    CHECK(std::isfinite(sx.xy));
    CHECK(std::abs(sx.xx) < 1e-290);
    const auto sy = c.specimen_stress(0.0, 1e305);
    CHECK(std::isfinite(sy.yy));
    CHECK(std::abs(sy.yy) < 1e-290);
}

TEST_CASE("fuzz regression: the tensile edge of a tiny Q whose tau underflows", "[fuzz]") {
    // Q = 1e-320, f P = 1e10: tau = 0 in double, but Q > 0 has a tensile edge (trailing);
    // fretting::tensile_edge(stick) refused tau = 0 under its own name
    const auto c = fr::contact<double>::from_constants(1e-11, 0.0, 1e10, 1e-320, 1e-3, 1.0);
    CHECK(c.tau() == 0.0);
    CHECK(c.tensile_edge() == fr::contact_edge::trailing);
    const auto k = c.crack_sif<16>(1e-4);
    CHECK(std::isfinite(k.K_I));
    CHECK(std::isfinite(k.K_II));
    const auto z = fr::contact<double>::from_constants(1e-11, 0.0, 1e10, 0.0, 1e-3, 1.0);
    CHECK(refusal_function([&] { (void)z.crack_sif<16>(1e-4); }) ==
          "fretting::contact::crack_sif / Q");
}

TEST_CASE("fuzz regression: the inverse problems refuse what the contact refuses", "[fuzz]") {
    // P/(2a) = 5e309 overflows: the contact refuses a; the ranges were computed regardless
    const fr::contact_loads<double> l{1e-11, 0.1, 1e300, 1e299, 1e-10, 0.0};
    CHECK(refusal_function([&] { (void)fr::stick_width_range(l); }) ==
          "fretting::stick_width_range / a");
    CHECK(refusal_function([&] {
              (void)fr::contact<double>::from_constants(1e-11, 0.1, 1e300, 1e299, 1e-10, 0.2);
          }) == "fretting::contact / a");
    // the full-slip amplitude (A |Q|/2)(g(-1) + g(+1)) overflows at A = 1e300: it was +inf
    const fr::contact_loads<double> big{1e300, 0.1, 1e10, 5e9, 1e-3, 0.0};
    CHECK(refusal_function([&] { (void)fr::slip_amplitude_range(big); }) ==
          "fretting::slip_amplitude_range / A, Q");
    CHECK(refusal_function([&] { (void)fr::edge_slip_amplitude(big, 0.6); }) ==
          "fretting::edge_slip_amplitude / A, Q");
    // a subnormal |Q|/P: outside what the searches in 1/f resolve, refused naming Q
    const fr::contact_loads<double> tiny{1e-11, 0.1, 1e10, 1e-300, 1e-3, 0.0};
    CHECK(refusal_function([&] { (void)fr::slip_amplitude_range(tiny); }) ==
          "fretting::slip_amplitude_range / Q");
}

TEST_CASE("fuzz regression: f_max is the largest f the contact accepts", "[fuzz]") {
    // the search stepped down from the root only: in 14 of the 21 loads here with a
    // bounded range the next f up was accepted by the contact too
    int not_largest = 0, cases = 0;
    for (int i = 1; i < 200; ++i) {
        const double beta = -0.45 + 0.9 * i / 200.0;
        const fr::contact_loads<double> l{1e-11, beta, 1e5, 3e4 * (1 + i % 7), 1e-3, 0.0};
        const auto r = fr::stick_width_range(l);
        if (std::isinf(r.f_max)) continue;
        ++cases;
        CHECK_NOTHROW(fr::contact<double>::from_constants(1e-11, beta, 1e5, l.Q, 1e-3, r.f_max));
        const double up = std::nextafter(r.f_max, 10.0);
        if (refusal_function([&] {
                (void)fr::contact<double>::from_constants(1e-11, beta, 1e5, l.Q, 1e-3, up);
            }) == "accepted")
            ++not_largest;
    }
    CHECK(cases >= 20);
    CHECK(not_largest == 0);
}

TEST_CASE("fuzz regression: steady_shear names itself in its refusals", "[fuzz]") {
    const auto c = fr::solve_steady_cycle(0.5, 0.0, 0.0);
    CHECK(refusal_function([&] {
              (void)fr::steady_shear(c, 0.2, fr::cycle_branch::loading, 0.0, 2.0);
          }) == "fretting::steady_shear / xi");
    CHECK(refusal_function([&] {
              (void)fr::steady_shear(c, 0.7, fr::cycle_branch::loading, 0.0, 0.0);
          }) == "fretting::steady_shear / tau");
}

TEST_CASE("fuzz regression: the cycle at the bulk limit tau0 = pi |S| / 2", "[fuzz]") {
    // the increment zones are nudged inside the validity limit by classify_load's own rule
    for (const double S : {0.3, -0.3, 0.1, 0.5}) {
        const double t0 = fr::classify_cycle(1.0, 0.0, S).bulk_limit;
        const auto c = fr::solve_steady_cycle(t0, 0.0, S);
        for (int i = 0; i <= 64; ++i) {
            const double tau = -t0 + 2 * t0 * i / 64.0;
            for (const double xi : {-1.0, -0.3, 0.0, 0.7, 1.0}) {
                double q = 0;
                CHECK_NOTHROW(
                    q = fr::steady_shear_increment(c, tau, fr::cycle_branch::loading, xi));
                CHECK(std::isfinite(q));
                CHECK(q >= 0.0);
                CHECK(q <= 2.0);
            }
        }
    }
}

TEST_CASE("fuzz regression: a stick width below the zone at f = |Q|/P gives f = |Q|/P", "[fuzz]") {
    // f_min = |Q|/P is rounded up to the first f the contact accepts, where alpha is not 0 but
    // of the order of sqrt(eps); a width just under that zone had no sign change to bracket, and
    // the root finder's unconverged midpoint (about 2 f_min) was returned. Float loads of the
    // finding: Q = k P subnormal (9e-44).
    const float P = 2.06177766208562652687e-19f, k = -4.37096487707450089334e-25f;
    const fr::contact_loads<float> lf{0.28125003f, -3.2721375e-35f, P, k * P, 0.18653971f, 0.0f};
    const float f0 = fr::stick_width_range(lf).f_min;
    const float w0 =
        2.0f * lf.a *
        fr::contact<float>::from_constants(lf.A, lf.beta, lf.P, lf.Q, lf.a, f0).stick().alpha();
    CHECK(w0 > 0.0f);
    for (const float w : {w0, std::nextafter(w0, 0.0f), w0 * 0.5f, 0.0f})
        CHECK(fr::friction_from_stick_width(lf, w) == f0);
    // double: every load with a nonzero zone at f_min, a width a little under it
    int nonzero = 0;
    for (int i = 1; i <= 1200; ++i) {
        const double Pd = i % 3 == 0 ? 1e5 : i % 3 == 1 ? 3.7e5 : 1.234567e6;
        const double Q = Pd * (0.05 + (i / 3) / 1000.0) * (1 + 1e-3 / 7);
        const fr::contact_loads<double> l{1e-11, 0.2, Pd, Q, 1e-3, 0.0};
        const double f_min = fr::stick_width_range(l).f_min;
        const double alpha =
            fr::contact<double>::from_constants(l.A, l.beta, l.P, l.Q, l.a, f_min).stick().alpha();
        if (alpha == 0.0) continue;
        ++nonzero;
        CHECK(fr::friction_from_stick_width(l, 2 * l.a * alpha * (1 - 1e-9)) == f_min);
        // above the zone at f_min the root is a genuine one, within a few ulps of f_min (alpha
        // rises as sqrt(f - |Q|/P) there: the next f may already give more than twice the zone)
        const double f1 = fr::friction_from_stick_width(l, 2 * l.a * alpha * 2);
        CHECK(f1 >= f_min);
        CHECK(f1 < f_min * (1 + 1e-12));
    }
    CHECK(nonzero > 100);  // (150 of these 1200 loads)
}

TEST_CASE("fuzz regression: a measurement at a bounded range's end gives that end", "[fuzz]") {
    // 1/(1/f_max) is an ulp under f_max, where alpha is steep (the zone reaches an edge at
    // f_max): the widest zone 2a alpha(f_max), rounded, had no sign change left between the
    // bracket's ends and the unconverged midpoint (f = 0.21580 for f_max = 0.21595) came back.
    // Loads of the finding (a subnormal A), then a sweep of bounded ranges.
    const double k = -0.215653486818195183616, P = 4.26449784297971072546e+227;
    const fr::contact_loads<double> found{5.57028870984499926577e-311, -0.5, P, k * P,
                                          0.408020033253070124601,     0.0};
    const auto rf = fr::stick_width_range(found);
    REQUIRE(std::isfinite(rf.f_max));
    CHECK(fr::friction_from_stick_width(found, rf.upper) == rf.f_max);
    int bounded = 0;
    for (int i = 0; i < 200; ++i) {
        const double beta = -0.49 + 0.98 * i / 199.0;
        const fr::contact_loads<double> l{1e-11, beta, 1e5, 1e5 * (0.05 + 0.3 * (i % 11) / 10.0),
                                          1e-3,  0.0};
        const auto w = fr::stick_width_range(l);
        if (!std::isfinite(w.f_max)) continue;
        ++bounded;
        const auto r = fr::slip_amplitude_range(l);
        for (const double u : {1.0, 1 - 1e-15, 1 - 1e-13}) {
            const double fw = fr::friction_from_stick_width(l, w.upper * u);
            CHECK(fw <= w.f_max);
            CHECK(fw >= w.f_max * (1 - 1e-9));
            if (r.lower / u > r.upper) continue;  // (a range of f a few ulps wide)
            const double fa = fr::friction_from_slip_amplitude(l, r.lower / u);
            CHECK(fa <= r.f_max);
            CHECK(fa >= r.f_max * (1 - 1e-9));
        }
    }
    CHECK(bounded >= 50);
}

TEST_CASE("fuzz regression: a zone within an ulp of complete stick gives its own f", "[fuzz]") {
    // an unbounded range: the search in 1/f ends on a y whose zone is the measured one itself
    // (alpha = 1 - 2^-53 is flat over f ~ 1e8 .. 1e300); that end was taken for f_min
    const double P = 950856649.687690019608, e2 = -2.23777072919469640338e-289;
    const fr::contact_loads<double> l{2.9908801991692647616e-10,   0.429494216375588377943, P,
                                      0.896437446761410683393 * P, 0.773512522720569584145, e2};
    for (const double f : {2.2145491426359065e+90, 1e12, 1e30}) {
        const auto c = fr::contact<double>::from_constants(l.A, l.beta, l.P, l.Q, l.a, f, {e2});
        const double width = 2 * l.a * c.stick().alpha();
        const double fw = fr::friction_from_stick_width(l, width);
        const auto cw = fr::contact<double>::from_constants(l.A, l.beta, l.P, l.Q, l.a, fw, {e2});
        CHECK(2 * l.a * cw.stick().alpha() == width);
    }
}

namespace {
// steady_shear_increment over the whole branch of a cycle at the bulk limit with a tiny S:
// counts the refusals
template <class T>
int increment_refusals() {
    int refused = 0;
    for (int k = 1; k <= 24; ++k) {
        const T S = -T(k) * std::numeric_limits<T>::min() * T(1.6);
        const T t0 = fr::classify_cycle(T(1), T(0), S).bulk_limit;
        const auto c = fr::solve_steady_cycle(t0, T(0), S);
        for (int i = 0; i <= 40; ++i) {
            // increments from 0 through the subnormal range up to tau0
            const T tau = i == 40 ? t0 : -t0 + std::ldexp(t0, -i);
            for (const auto br : {fr::cycle_branch::loading, fr::cycle_branch::unloading}) {
                try {
                    (void)fr::steady_shear_increment(c, tau, br, T(0.25));
                } catch (const fr::input_error&) {
                    ++refused;
                }
            }
        }
    }
    return refused;
}
}  // namespace

TEST_CASE("fuzz regression: cycle increments with a subnormal bulk term", "[fuzz]") {
    // the increment zone at tt with lambda = S tt/tau0 is nudged inside the validity limit by a
    // relative step; a subnormal lambda kept its value under it, and solve_stick_zone refused
    // the zone (long double: tt = 4e-4951 against the limit 7e-4951)
    CHECK(increment_refusals<double>() == 0);
    CHECK(increment_refusals<long double>() == 0);
    CHECK(increment_refusals<float>() == 0);
}

namespace {
// tangential_force_for_stick_width at width 0 (full slip) for subnormal f P: counts the forces
// the contact refuses for Q
template <class T>
int full_slip_forces_refused() {
    int refused = 0;
    for (int i = 1; i <= 200; ++i) {
        const T P = std::numeric_limits<T>::min() * T(i) / T(7);  // subnormal
        const T f = T(0.05) + T(i % 13) / T(17);
        const fr::contact_loads<T> l{T(1e-11), T(0), P, P / 2, T(1e-3), T(0)};
        const T Q = fr::tangential_force_for_stick_width(l, f, T(0));
        try {
            (void)fr::contact<T>::from_constants(l.A, l.beta, P, Q, l.a, f);
        } catch (const fr::input_error& e) {
            // (other refusals, e.g. the slip unit A f p0 a underflowing in float, are not this)
            if (e.parameter() == "Q") ++refused;
        }
    }
    return refused;
}
}  // namespace

TEST_CASE("fuzz regression: the full-slip force for a subnormal f P is one the contact accepts",
          "[fuzz]") {
    // f P rounded in the subnormal range may exceed the contact's exact |Q| <= f P (long double
    // P = 2.5e-4932, a = 2.7e-4944: Q = f P = 1.67297e-4933 refused, "the pad slides")
    CHECK(full_slip_forces_refused<double>() == 0);
    CHECK(full_slip_forces_refused<long double>() == 0);
    CHECK(full_slip_forces_refused<float>() == 0);
}

TEST_CASE("fuzz regression: a surface point whose depth y/a underflows next to an edge", "[fuzz]") {
    // a = 5.96e180 m, y = 8.9e-304 m: y > 0 passed the facade's edge check, y/a underflowed to 0
    // and the normalised function refused xi = 1 on the surface under its own name
    const double a = 5.96493248243742737306e+180, y = 8.88605496133435944351e-304;
    const auto c = fr::contact<double>::from_constants(0.5, 0.5, 1e9, -0.05 * 1e9, a, 0.05);
    for (const double x : {a, -a}) {
        CHECK(refusal_function([&] { c.specimen_stress(x, y); }) ==
              "fretting::contact::specimen_stress / x");
        CHECK(refusal_function([&] { c.specimen_stress(x, 0.0); }) ==
              "fretting::contact::specimen_stress / x");
    }
    // points off the edge at that depth are the surface values; deeper ones are computed
    const auto s0 = c.specimen_stress(0.5 * a, y);
    const auto s1 = c.specimen_stress(0.5 * a, 0.0);
    CHECK(s0.xx == s1.xx);
    CHECK(s0.yy == s1.yy);
    CHECK(s0.xy == s1.xy);
    CHECK(std::isfinite(c.specimen_stress(a, 1e-3 * a).xx));
}

TEST_CASE("fuzz regression: an f of the range where tanh(pi |lambda|/2) rounds to 1", "[fuzz]") {
    // long double (64-bit significand), A = 1e-3926: lambda = beta/f = -14.56 gives
    // tanh(pi |lambda|/2) = 1 - 2.8e-20, which rounds to 1 at some f between f_min and f_max
    // (the rounding is not monotone in f) although both ends are accepted; the amplitude there
    // was refused as solve_stick_zone: tau = nan
    if constexpr (std::numeric_limits<long double>::digits == 64 &&
                  std::numeric_limits<long double>::min_exponent10 < -4900) {
        using T = long double;
        const T A = 1.02085177886218139807e-3926L, beta = -0.449019607843137254905L,
                P = 50980392.1578117647041L, a = 0.0470741431097886029362L,
                k = -0.0308489738726148418407L;
        const fr::contact_loads<T> l{A, beta, P, k * P, a, 0};
        const auto r = fr::slip_amplitude_range(l);
        REQUIRE(r.f_max > r.f_min);
        int refused_inside = 0;
        for (T f = r.f_min; f <= r.f_max; f = std::nextafter(f, T(1))) {
            T tau, bulk;
            fr::detail::gamma_exponential<T> g;
            if (fr::detail::load_at(l, f, tau, bulk, g).status == fr::load_status::lambda_too_large)
                ++refused_inside;
            const T amp = fr::edge_slip_amplitude(l, f);
            CHECK(std::isfinite(amp));
            CHECK(amp >= r.lower * (1 - 8 * std::numeric_limits<T>::epsilon()));
            CHECK(amp <= r.upper * (1 + 8 * std::numeric_limits<T>::epsilon()));
        }
        CHECK(refused_inside > 0);  // the case this checks is there
        // an ulp below f_min (where the root finder of friction_from_stick_width looks: 1/(1/f)
        // rounding) the rule refuses tanh = 1 before |Q| > f P: the zone was solved at NaN
        const T beta2 = -0.449020028114315113827L, k2 = -0.0308517049760649017314L;
        const fr::contact_loads<T> l2{A, beta2, P, k2 * P, a, 0};
        const auto w = fr::stick_width_range(l2);
        REQUIRE(w.upper > 0);
        for (int i = 0; i <= 16; ++i) {
            const T width = w.upper * T(i) / T(16);
            const T f = fr::friction_from_stick_width(l2, width);
            CHECK(f >= w.f_min);
            CHECK(f <= w.f_max);
        }
    }
}

TEST_CASE("fuzz regression: an unloaded dissimilar contact whose f P validity_limit underflows",
          "[fuzz]") {
    // long double: Q = tau f P underflows to -0, the bulk term eps2/(f p0 A) = 8e-4393 is
    // representable (f p0 A alone overflows): no stick zone inside the contact. The refusal read
    // "Q = -0 is outside |Q| >= f P validity_limit = ... = 0 (N/m)"; it now names the cause.
    if constexpr (std::numeric_limits<long double>::digits == 64 &&
                  std::numeric_limits<long double>::max_exponent10 > 4900) {
        using T = long double;
        const T A = 6.98480935445371475517e+3169L, beta = -1.82259976594123730126e-4950L,
                P = 1.05247691362701713711e-4933L, a = 6.07677449523815838362e-4932L,
                f = 1.06662415502054413856e+4128L, tau = -9.8716623283309416932e-4181L,
                eps2 = 5.21932561246103018913e+2903L;
        const T Q = tau * f * P;
        REQUIRE(Q == 0);
        std::string what;
        try {
            (void)fr::contact<T>::from_constants(A, beta, P, Q, a, f, {eps2});
        } catch (const fr::input_error& e) {
            CHECK(e.parameter() == "Q");
            what = e.what();
        }
        CHECK(what.find("Q != 0 (N/m) when beta/f + eps2/(f p0 A) = ") != std::string::npos);
        // without the bulk strain the pair is unloaded with lambda = beta/f = -0: complete stick
        CHECK(fr::contact<T>::from_constants(A, beta, P, Q, a, f).tau() == 0);
    }
    // the ordinary case keeps the limit in N/m
    const auto w = refusal_function(
        [] { (void)fr::contact<double>::from_constants(1e-11, -0.2, 1e4, 0.0, 1e-3, 0.5); });
    CHECK(w == "fretting::contact / Q");
}

TEST_CASE("fuzz regression: the friction from a measurement stays within its range", "[fuzz]") {
    // long double, A = 1e-3926, a range of a few ulps of f: 1/y of the solver's root y rounded
    // an ulp above f_max (friction_from_stick_width returned f_max + 1 ulp)
    if constexpr (std::numeric_limits<long double>::digits == 64 &&
                  std::numeric_limits<long double>::min_exponent10 < -4900) {
        using T = long double;
        const T A = 1.02087738823735180473e-3926L, beta = -0.449019607843137254905L,
                P = 50965133.3687492799618L, a = 0.0470741431307069810567L,
                k = -0.0308517049942547957669L;
        const fr::contact_loads<T> l{A, beta, P, k * P, a, 0};
        const auto w = fr::stick_width_range(l);
        const auto r = fr::slip_amplitude_range(l);
        for (int i = 0; i <= 64; ++i) {
            const T fw = fr::friction_from_stick_width(l, w.upper * T(i) / T(64));
            CHECK(fw >= w.f_min);
            CHECK(fw <= w.f_max);
            // (the amplitudes of so narrow a range are flat to their rounding: lower may exceed
            // upper by an ulp, and the amplitude problem accepts only the measurements between)
            const T amp = r.lower + (r.upper - r.lower) * T(i) / T(64);
            if (!(amp >= r.lower && amp <= r.upper)) continue;
            const T fa = fr::friction_from_slip_amplitude(l, amp);
            CHECK(fa >= r.f_min);
            CHECK(fa <= r.f_max);
        }
    }
}

TEST_CASE("fuzz regression: loads whose rounding leaves no friction coefficient", "[fuzz]") {
    // Q = 3.6e-311, P = 9.3e-310 (subnormal): tau = |Q|/(f P) steps from above 1 at f_min - ulp
    // to 1 - 2 ulp at f_min, below the validity limit 1 - 1 ulp: no f is a load of the model.
    // The ranges came back with f_max < f_min (and edge_slip_amplitude refused its own f_min).
    const fr::contact_loads<double> l{
        6.05007902388278384765e+275, 0.464880027054794697783,
        9.25735225382242832332e-310, 0.0390670865189794991323 * 9.25735225382242832332e-310,
        8.51927219947466292515e-312, -0.00100000000000000002082};
    CHECK(refusal_function([&] { (void)fr::slip_amplitude_range(l); }) ==
          "fretting::slip_amplitude_range / Q");
    CHECK(refusal_function([&] { (void)fr::stick_width_range(l); }) ==
          "fretting::stick_width_range / Q");
    CHECK(refusal_function([&] { (void)fr::friction_from_slip_amplitude(l, 1e-30); }) ==
          "fretting::friction_from_slip_amplitude / Q");
}
