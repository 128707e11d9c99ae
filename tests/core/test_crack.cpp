// Section 4: K_I, K_II of an edge crack by the distributed dislocation technique (crack.hpp):
// classical edge-crack results, convergence in the quadrature order, the fretting crack of
// Fig. 7 and the paper's qualitative finding.
#include "catch.hpp"

#include <fretting/crack.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace {
const double pi = 3.141592653589793;

struct polynomial_load {  // sigma(y) = (y/c)^n on both modes
    double c;
    int n;
    fretting::stress_state<double> operator()(double y) const {
        const double v = std::pow(y / c, n);
        return {v, 0.0, v};
    }
};

template <std::size_t N>
double uniform_K(double c) {
    return fretting::edge_crack_sif<N>(c, polynomial_load{c, 0}).K_I / std::sqrt(pi * c);
}

double tau_of(double f) {
    return f * 2.0 > 1.0 ? 0.5 / f : 1.0;
}  // Q = P/2
}  // namespace

TEST_CASE("uniform crack-face pressure: K_I = 1.1215 sigma sqrt(pi c), convergence in N",
          "[crack]") {
    const double exact = 1.1215222;  // Koiter (1965); Tada, Paris & Irwin: 1.1215
    const double K[] = {uniform_K<8>(1.0),  uniform_K<16>(1.0),  uniform_K<32>(1.0),
                        uniform_K<64>(1.0), uniform_K<128>(1.0), uniform_K<256>(1.0)};
    const int Ns[] = {8, 16, 32, 64, 128, 256};
    std::printf("edge crack, uniform load: K_I/(sigma sqrt(pi c)) by N-point Gauss-Jacobi DDT\n");
    std::printf("   N   K_I/(sigma sqrt(pi c))   error vs 1.1215222   ratio\n");
    for (int i = 0; i < 6; ++i) {
        const double err = K[i] - exact;
        const double ratio = i > 0 ? (K[i - 1] - exact) / err : 0.0;
        std::printf(" %3d   %.10f           %+.3e           %.2f\n", Ns[i], K[i], err, ratio);
        INFO("N = " << Ns[i] << ": K = " << K[i]);
        if (i >= 3) {
            CHECK(std::abs(K[i] - 1.1215) < 1e-4);
            CHECK(ratio > 3.5);  // second order: error ~ N^-2
            CHECK(ratio < 4.5);
        }
    }
    const double rich =
        fretting::edge_crack_sif_extrapolated<256>(1.0, polynomial_load{1.0, 0}).K_I /
        std::sqrt(pi);
    std::printf(" Richardson (128, 256): %.10f  error %+.2e\n", rich, rich - exact);
    CHECK(std::abs(rich - exact) < 1e-6);
}

TEST_CASE("K scales with sqrt(c) and mode II uses the same kernel", "[crack]") {
    for (double c : {1e-3, 0.37, 1e3}) {
        const auto k = fretting::edge_crack_sif<64>(c, polynomial_load{c, 0});
        CHECK(k.K_I / std::sqrt(pi * c) == Approx(uniform_K<64>(1.0)).epsilon(1e-12));
        // uniform crack-face shear tau: K_II = 1.1215 tau sqrt(pi c) (Tada, Paris & Irwin)
        CHECK(k.K_II == Approx(k.K_I).epsilon(1e-14));
    }
}

TEST_CASE("linearly varying crack-face pressure (Tada, Paris & Irwin)", "[crack]") {
    // sigma = sigma0 y/c (zero at the mouth, sigma0 at the tip): 0.683 sigma0 sqrt(pi c);
    // sigma = sigma0 (1 - y/c) is the difference from the uniform case: 0.439.
    const auto rule = fretting::make_edge_crack_rule<64, double>();
    const double lin =
        fretting::edge_crack_sif<64>(rule, 1.0, polynomial_load{1.0, 1}).K_I / std::sqrt(pi);
    const double uni =
        fretting::edge_crack_sif<64>(rule, 1.0, polynomial_load{1.0, 0}).K_I / std::sqrt(pi);
    INFO("linear: " << lin);
    CHECK(std::abs(lin - 0.683) < 5e-4);  // to the three digits the handbook gives
    CHECK(std::abs((1.1215222 - lin) - 0.439) < 5e-4);
    CHECK(uni > lin);
    // The linear load converges much faster (it vanishes at the mouth): N = 32 already.
    CHECK(fretting::edge_crack_sif<32>(1.0, polynomial_load{1.0, 1}).K_I / std::sqrt(pi) ==
          Approx(lin).epsilon(1e-6));
}

TEST_CASE("point forces on the crack faces (Tada, Paris & Irwin, Hartranft-Sih)", "[crack]") {
    // Pair of forces P at depth b: K = (2P/sqrt(pi c)) (1.30 - 0.30 (b/c)^(3/2))/sqrt(1-(b/c)^2)
    // (the half-plane limit of the handbook's strip formula, an approximation). The point load
    // is represented by a narrow normalised Gaussian (width 0.01 c) on a 256-point rule.
    static const auto rule = fretting::make_edge_crack_rule<256, double>();
    for (double b : {0.1, 0.3, 0.5, 0.7, 0.8}) {
        const double w = 0.01;
        auto load = [&](double y) {
            const double v =
                std::exp(-0.5 * (y - b) * (y - b) / (w * w)) / (std::sqrt(2.0 * pi) * w);
            return fretting::stress_state<double>{v, 0.0, 0.0};
        };
        const double K = fretting::edge_crack_sif<256>(rule, 1.0, load).K_I;
        const double handbook =
            2.0 / std::sqrt(pi) * (1.30 - 0.30 * std::pow(b, 1.5)) / std::sqrt(1.0 - b * b);
        INFO("b/c = " << b << ": DDT " << K << ", handbook " << handbook);
        CHECK(std::abs(K / handbook - 1.0) < 0.02);
    }
}

TEST_CASE("fretting crack at the leading edge: Fig. 7, the paper's finding", "[crack][fig7]") {
    // Q = P/2 (tau = 1/(2f)), beta = -0.11, Table 1's friction coefficients. K_I in units of
    // p0 sqrt(pi c): P, Q and p0 are the same in every case, only f (and so the stick zone and
    // the slip amplitude) changes.
    const double fs[] = {0.5, 0.5556, 0.625, 0.7143, 0.8333, 1.0};
    static const auto rule = fretting::make_edge_crack_rule<128, double>();
    for (double c2a : {0.005, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5}) {
        const double c = 2.0 * c2a;
        double previous = -std::numeric_limits<double>::infinity();
        for (double f : fs) {
            const auto s = fretting::solve_stick_zone(tau_of(f), -0.11 / f);
            const double K =
                fretting::fretting_crack_sif<128>(rule, s, f, c).K_I / std::sqrt(pi * c);
            INFO("c/2a = " << c2a << ", f = " << f << ": K_I/(p0 sqrt(pi c)) = " << K);
            // shorter than half the contact width: the largest f (smallest slip amplitude,
            // largest stick zone) gives the highest K_I
            CHECK(K > previous);
            CHECK(K > 0.0);
            previous = K;
        }
    }
    // deep cracks close: the pressure wins (signed K_I < 0 is returned, not hidden)
    for (double f : fs) {
        const auto s = fretting::solve_stick_zone(tau_of(f), -0.11 / f);
        CHECK(fretting::fretting_crack_sif<128>(rule, s, f, 2.0).K_I < 0.0);
    }
}

TEST_CASE("full slip: uniform tractions, K independent of the slip amplitude", "[crack][fig7]") {
    // At tau = 1 the tractions are p0 and f p0 whatever beta/f or the bulk strain: those set the
    // stick-point position and the slip amplitude (eqn 19), not the stresses.
    static const auto rule = fretting::make_edge_crack_rule<64, double>();
    const double f = 0.5;
    for (double c : {0.01, 0.2, 1.0}) {
        const auto ref =
            fretting::fretting_crack_sif<64>(rule, fretting::solve_stick_zone(1.0, 0.0), f, c);
        for (double beta_f : {-0.3, -0.22, 0.1, 0.4})
            for (double bulk : {0.0, 0.2}) {
                const auto s = fretting::solve_stick_zone(1.0, beta_f, bulk);
                const auto k = fretting::fretting_crack_sif<64>(rule, s, f, c);
                CHECK(k.K_I == Approx(ref.K_I).epsilon(1e-13));
                CHECK(k.K_II == Approx(ref.K_II).epsilon(1e-13));
            }
    }
}

TEST_CASE("fretting crack: bulk stress adds 1.1215 sigma sqrt(pi c)", "[crack]") {
    static const auto rule = fretting::make_edge_crack_rule<64, double>();
    const auto s = fretting::solve_stick_zone(0.7, -0.15);
    const double c = 0.3;
    const auto k0 = fretting::fretting_crack_sif<64>(rule, s, 0.7, c);
    const auto k1 = fretting::fretting_crack_sif<64>(rule, s, 0.7, c, 0.8);
    CHECK((k1.K_I - k0.K_I) / (0.8 * std::sqrt(pi * c)) ==
          Approx(uniform_K<64>(1.0)).epsilon(1e-12));
    CHECK(k1.K_II == Approx(k0.K_II).epsilon(1e-14));
}

TEST_CASE("edge crack: bad input is refused", "[crack][errors]") {
    const auto s = fretting::solve_stick_zone(0.7, -0.15);
    auto unit = [](double) { return fretting::stress_state<double>{1.0, 0.0, 0.0}; };
    for (double c : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        CHECK_THROWS_AS(fretting::edge_crack_sif<8>(c, unit), fretting::input_error);
        CHECK_THROWS_AS(fretting::fretting_crack_sif<8>(s, 0.7, c), fretting::input_error);
    }
    CHECK_THROWS_AS(fretting::fretting_crack_sif<8>(s, 0.0, 0.1), fretting::input_error);
    CHECK_THROWS_AS(fretting::fretting_crack_sif<8>(s, std::nan(""), 0.1), fretting::input_error);
    try {
        fretting::edge_crack_sif<8>(-2.0, unit);
        FAIL("no throw");
    } catch (const fretting::input_error& e) {
        CHECK(e.function() == "fretting::edge_crack_sif");
        CHECK(e.parameter() == "c");
        CHECK(e.value() == "-2");
    }
}

TEST_CASE("float and long double instantiate", "[crack]") {
    const auto kf = fretting::edge_crack_sif<16, float>(1.0f, [](float) {
        return fretting::stress_state<float>{1.0f, 0.0f, 0.0f};
    });
    CHECK(kf.K_I / std::sqrt(3.14159265f) == Approx(uniform_K<16>(1.0)).epsilon(1e-5));
    const auto sl = fretting::solve_stick_zone(0.7L, -0.15L);
    const auto sd = fretting::solve_stick_zone(0.7, -0.15);
    const auto kl = fretting::fretting_crack_sif<32, long double>(sl, 0.7L, 0.25L);
    const auto kd = fretting::fretting_crack_sif<32>(sd, 0.7, 0.25);
    CHECK(static_cast<double>(kl.K_I) == Approx(kd.K_I).epsilon(1e-12));
}

TEST_CASE("fretting_crack_sif for extreme crack depths", "[crack][robustness]") {
    const auto zone = fretting::solve_stick_zone(0.9, -0.198);
    const auto rule = fretting::make_edge_crack_rule<16>();
    // a crack of depth 1e308 a: the contact stresses have decayed; only bulk_stress acts
    const auto uniform = [](double) { return fretting::stress_state<double>{1.0, 0.0, 0.0}; };
    const double unit = fretting::edge_crack_sif<16>(rule, 1.0, uniform).K_I;  // 1.12 sqrt(pi)
    const auto k = fretting::fretting_crack_sif<16>(rule, zone, 0.6, 1e308, 0.5);
    CHECK(k.K_I == Approx(0.5 * unit * std::sqrt(1e308)).epsilon(1e-6));
    CHECK(std::abs(k.K_II) < 1e-100);
    CHECK(std::isfinite(fretting::fretting_crack_sif<16>(zone, 0.6, 1.7e308).K_I));
    // c y_k underflows to the surface: refused by fretting_crack_sif itself, naming c
    for (double c : {5e-324, 1e-321}) {
        try {
            (void)fretting::fretting_crack_sif<16>(zone, 0.6, c);
            FAIL("accepted");
        } catch (const fretting::input_error& e) {
            CHECK(e.function() == "fretting::fretting_crack_sif");
            CHECK(e.parameter() == "c");
            CHECK(std::string(e.allowed()).find("c min_k y_k > 0") != std::string::npos);
        }
    }
    // the smallest accepted depth gives finite SIFs
    const auto tiny = fretting::fretting_crack_sif<16>(zone, 0.6, 1e-300);
    CHECK(std::isfinite(tiny.K_I));
    CHECK(std::isfinite(tiny.K_II));
    // huge bulk_stress times sqrt(pi c) overflows K: refused, naming c
    try {
        (void)fretting::fretting_crack_sif<16>(zone, 0.6, 1e300, 1e300);
        FAIL("accepted");
    } catch (const fretting::input_error& e) {
        CHECK(e.function() == "fretting::fretting_crack_sif");
        CHECK(e.parameter() == "c");
    }
    // an overflowing f is refused under fretting_crack_sif's own name
    try {
        (void)fretting::fretting_crack_sif<16>(zone, 1e308, 1e-3);
        FAIL("accepted");
    } catch (const fretting::input_error& e) {
        CHECK(e.function() == "fretting::fretting_crack_sif");
        CHECK(e.parameter() == "f");
    }
}
