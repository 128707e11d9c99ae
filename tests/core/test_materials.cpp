// Material constants: kappa, A (eqn 2a), Dundurs' beta (eqn 2b), rigid pad limits, bad input.
#include "catch.hpp"

#include <fretting/materials.hpp>

#include <cmath>
#include <limits>
#include <string>

using fretting::material;
using fretting::plane_state;

TEST_CASE("kappa for plane strain and plane stress", "[materials]") {
    CHECK(fretting::kappa(0.3, plane_state::plane_strain) == Approx(1.8).epsilon(1e-15));
    CHECK(fretting::kappa(0.3, plane_state::plane_stress) == Approx(2.7 / 1.3).epsilon(1e-15));
    CHECK(fretting::kappa(0.5, plane_state::plane_strain) == 1.0);  // incompressible
    CHECK(fretting::kappa(0.25f, plane_state::plane_strain) == 2.0f);
}

TEST_CASE("similar materials give beta = 0", "[materials]") {
    const material<> steel{210e9, 0.3};
    for (auto s : {plane_state::plane_strain, plane_state::plane_stress})
        CHECK(std::abs(fretting::dundurs_beta(steel, steel, s)) < 1e-16);
    // Two different incompressible bodies in plane strain are 'similar' too (kappa = 1).
    const material<> rubber_a{1e6, 0.5}, rubber_b{5e6, 0.5};
    CHECK(std::abs(fretting::dundurs_beta(rubber_a, rubber_b, plane_state::plane_strain)) < 1e-16);
}

TEST_CASE("swapping the bodies flips the sign of beta", "[materials]") {
    const material<> steel{210e9, 0.3}, dural{71e9, 0.33};
    for (auto s : {plane_state::plane_strain, plane_state::plane_stress}) {
        const double b12 = fretting::dundurs_beta(steel, dural, s);
        const double b21 = fretting::dundurs_beta(dural, steel, s);
        CHECK(b12 == Approx(-b21).epsilon(1e-15));
        CHECK(fretting::compliance_A(steel, dural, s) ==
              Approx(fretting::compliance_A(dural, steel, s)).epsilon(1e-15));
    }
}

TEST_CASE("steel on duralumin: the paper's beta = -0.11 and A by hand", "[materials]") {
    const material<> steel{210e9, 0.3};
    for (double E2 : {70e9, 71e9, 72e9}) {
        const material<> dural{E2, 0.33};
        const double beta = fretting::dundurs_beta(steel, dural, plane_state::plane_strain);
        INFO("E2 = " << E2 << ", beta = " << beta);
        CHECK(beta < -0.10);
        CHECK(beta > -0.12);
    }
    // Hand computation for E2 = 70 GPa, nu2 = 0.33, plane strain:
    // mu1 = 210e9/2.6 = 80.769e9, kappa1 = 1.8; mu2 = 70e9/2.66 = 26.316e9, kappa2 = 1.68.
    const double mu1 = 210e9 / 2.6, mu2 = 70e9 / 2.66;
    const double A_hand = 2.8 / (4 * mu1) + 2.68 / (4 * mu2);
    const double beta_hand = (mu2 * 0.8 - mu1 * 0.68) / (mu2 * 2.8 + mu1 * 2.68);
    const material<> dural{70e9, 0.33};
    CHECK(fretting::compliance_A(steel, dural, plane_state::plane_strain) ==
          Approx(A_hand).epsilon(1e-14));
    CHECK(fretting::dundurs_beta(steel, dural, plane_state::plane_strain) ==
          Approx(beta_hand).epsilon(1e-14));
    CHECK(beta_hand == Approx(-0.11674).margin(5e-5));
    CHECK(A_hand == Approx(3.4125e-11).epsilon(1e-4));
}

TEST_CASE("from_shear_modulus and the rigid pad limit", "[materials]") {
    const auto m = material<>::from_shear_modulus(80e9, 0.3);
    CHECK(m.E == Approx(208e9).epsilon(1e-15));
    CHECK(fretting::shear_modulus(m) == Approx(80e9).epsilon(1e-15));
    const material<> dural{70e9, 0.33};
    for (auto s : {plane_state::plane_strain, plane_state::plane_stress}) {
        const material<> stiff{1e30, 0.2};
        CHECK(fretting::compliance_A_rigid_pad(dural, s) ==
              Approx(fretting::compliance_A(stiff, dural, s)).epsilon(1e-15));
        CHECK(fretting::dundurs_beta_rigid_pad(dural, s) ==
              Approx(fretting::dundurs_beta(stiff, dural, s)).epsilon(1e-15));
    }
}

TEST_CASE("bad material input is refused with the parameter, value and range",
          "[materials][errors]") {
    const material<> good{70e9, 0.33};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    auto message = [](auto&& f) -> std::string {
        try {
            f();
        } catch (const fretting::input_error& e) {
            return e.what();
        }
        return "no exception";
    };
    using Catch::Matchers::Contains;
    CHECK_THAT(
        message([&] {
            (void)fretting::compliance_A(material<>{0.0, 0.3}, good, plane_state::plane_strain);
        }),
        Contains("pad.E") && Contains("= 0") && Contains("0 < modulus"));
    CHECK_THAT(
        message([&] {
            (void)fretting::dundurs_beta(good, material<>{-1.0, 0.3}, plane_state::plane_strain);
        }),
        Contains("specimen.E") && Contains("-1"));
    CHECK_THAT(
        message([&] {
            (void)fretting::dundurs_beta(good, material<>{70e9, 0.6}, plane_state::plane_strain);
        }),
        Contains("specimen.nu") && Contains("0.6") && Contains("plane strain"));
    CHECK_THAT(
        message([&] {
            (void)fretting::dundurs_beta(good, material<>{70e9, -1.0}, plane_state::plane_stress);
        }),
        Contains("specimen.nu") && Contains("plane stress"));
    CHECK_THAT(
        message([&] {
            (void)fretting::compliance_A(material<>{nan, 0.3}, good, plane_state::plane_strain);
        }),
        Contains("pad.E") && Contains("nan"));
    CHECK_THAT(
        message([&] {
            (void)fretting::compliance_A(material<>{inf, 0.3}, good, plane_state::plane_strain);
        }),
        Contains("pad.E") && Contains("inf"));
    CHECK_THAT(message([&] { (void)fretting::kappa(nan, plane_state::plane_stress); }),
               Contains("fretting::kappa") && Contains("nu"));
    CHECK_THROWS_AS(material<>::from_shear_modulus(-5.0, 0.3), fretting::input_error);
    CHECK_THROWS_AS(
        fretting::compliance_A(good, good, plane_state::plane_strain) * 0 +
            fretting::compliance_A_rigid_pad(material<>{70e9, 0.51}, plane_state::plane_strain),
        std::domain_error);
}

TEST_CASE("extreme but finite moduli: no overflow on the way, refusal when the result overflows",
          "[materials][robustness]") {
    const auto strain = plane_state::plane_strain;
    const material<> alu{70e9, 0.33};
    // A = (kappa + 1)/(4 mu) of a denormal modulus is not representable: refused, naming pad.E
    try {
        (void)fretting::compliance_A(material<>{1e-310, 0.3}, alu, strain);
        FAIL("accepted");
    } catch (const fretting::input_error& e) {
        CHECK(e.function() == "fretting::compliance_A");
        CHECK(e.parameter() == "pad.E");
        CHECK(std::string(e.what()).find("overflows") != std::string::npos);
    }
    // E = 2 mu (1 + nu) overflows: refused naming mu
    try {
        (void)material<>::from_shear_modulus(1e308, 0.3);
        FAIL("accepted");
    } catch (const fretting::input_error& e) {
        CHECK(e.function() == "fretting::material::from_shear_modulus");
        CHECK(e.parameter() == "mu");
        CHECK(e.value() == "1e+308");
    }
    // mu = E/(2 (1 + nu)) overflows for nu -> -1: refused naming E
    try {
        (void)fretting::shear_modulus(material<>{1.7e308, -0.99999999});
        FAIL("accepted");
    } catch (const fretting::input_error& e) {
        CHECK(e.function() == "fretting::shear_modulus");
        CHECK(e.parameter() == "E");
    }
    // ...but A and beta of that material are representable and computed without forming mu
    const material<> soft{1.7e308, -0.99999999};
    const double part = (3 + 4 * 0.99999999 + 1) * (1 - 0.99999999) / 2 / 1.7e308;
    CHECK(fretting::compliance_A(soft, soft, strain) == Approx(2 * part).epsilon(1e-14));
    CHECK(fretting::dundurs_beta(soft, soft, strain) == 0.0);
    // the denominator of eqn (2b) used to overflow: beta = -(kappa2 - 1)/(kappa2 + 1)
    const double k = 3 - 4 * 0.3, rigid = (k - 1) / (k + 1);
    CHECK(fretting::dundurs_beta(material<>{1.7e308, 0.3}, material<>{1.0, 0.3}, strain) ==
          Approx(-rigid).epsilon(1e-15));
    CHECK(fretting::dundurs_beta(material<>{1e-310, 0.3}, material<>{1e308, 0.3}, strain) ==
          Approx(rigid).epsilon(1e-15));
    CHECK(fretting::dundurs_beta(material<>{1.7e308, 0.3}, material<>{5e-324, 0.3}, strain) ==
          Approx(-rigid).epsilon(1e-15));
    CHECK(fretting::compliance_A(material<>{1.7e308, 0.3}, material<>{1.7e308, 0.3}, strain) > 0);
}

TEST_CASE("beta stays inside (-1, 1) where the quotient rounds to -+1", "[materials][robustness]") {
    // plane stress, nu = -1 + 2^-53: -(kappa - 1)/(kappa + 1) = -(1 - nu)/2 = -(1 - 2^-54)
    const material<> m{1e12, -0.99999999999999989};
    const double b = fretting::dundurs_beta_rigid_pad(m, plane_state::plane_stress);
    CHECK(b > -1.0);
    CHECK(b == Approx(-1.0).epsilon(1e-15));
    const double b2 = fretting::dundurs_beta(material<>{1e-300, m.nu}, material<>{1e12, 0.3},
                                             plane_state::plane_stress);
    CHECK(b2 < 1.0);
    CHECK(b2 == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("shear modulus underflowing to 0 is refused", "[materials][robustness]") {
    try {
        (void)fretting::shear_modulus(material<>{4.9406564584124654e-324, 0.0});
        FAIL("accepted");
    } catch (const fretting::input_error& e) {
        CHECK(e.function() == "fretting::shear_modulus");
        CHECK(e.parameter() == "E");
        CHECK(std::string(e.what()).find("underflows") != std::string::npos);
    }
    CHECK_THROWS_AS(material<>::from_shear_modulus(4.9406564584124654e-324, -0.9),
                    fretting::input_error);
}
