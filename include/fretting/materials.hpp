// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
//
// Material constants of the contact: Kolosov's kappa, the compliance A (eqn 2a) and Dundurs'
// beta (eqn 2b). Body 1 is the pad, body 2 the specimen (the body the coordinates are fixed to,
// the paper's Fig. 2). Swapping the bodies flips the sign of beta.
#ifndef FRETTING_MATERIALS_HPP
#define FRETTING_MATERIALS_HPP

#include <fretting/error.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace fretting {

/// Plane state of both bodies.
enum class plane_state {
    plane_strain,  ///< kappa = 3 - 4 nu,          -1 < nu <= 0.5
    plane_stress   ///< kappa = (3 - nu)/(1 + nu), -1 < nu <= 0.5
};

/// An isotropic linear elastic material: Young's modulus E (Pa) and Poisson's ratio nu.
template <class Real = double>
struct material {
    Real E;   ///< Young's modulus, Pa, E > 0 and finite
    Real nu;  ///< Poisson's ratio, in the range of the plane state (see kappa)

    /// The material with shear modulus mu (Pa) and Poisson's ratio nu: E = 2 mu (1 + nu).
    static material from_shear_modulus(Real mu, Real nu) {
        detail::require(detail::is_finite(mu) && mu > Real(0),
                        "fretting::material::from_shear_modulus", "mu", mu,
                        "0 < mu < infinity (Pa)");
        detail::require(detail::is_finite(nu) && nu > Real(-1) && nu <= Real(0.5),
                        "fretting::material::from_shear_modulus", "nu", nu, "-1 < nu <= 0.5");
        const Real E = Real(2) * mu * (Real(1) + nu);
        if (!(detail::is_finite(E) && E > Real(0)))
            throw input_error(
                "fretting::material::from_shear_modulus", "mu", detail::format_value(mu),
                "0 < 2 mu (1 + nu) < infinity in this precision (nu = " + detail::format_value(nu) +
                    ")",
                E > Real(0) ? "the combination E = 2 mu (1 + nu) overflows"
                            : "the combination E = 2 mu (1 + nu) underflows to 0");
        return material{E, nu};
    }
};

namespace detail {
template <class Real>
void check_nu(const char* function, const char* parameter, const Real& nu, plane_state state) {
    // Positive-definite strain energy: -1 < nu <= 1/2 (nu = 1/2 incompressible). The same
    // interval keeps kappa >= 1 in plane strain (3 - 4 nu) and finite in plane stress.
    require(is_finite(nu) && nu > Real(-1) && nu <= Real(0.5), function, parameter, nu,
            state == plane_state::plane_strain ? "-1 < nu <= 0.5 (plane strain)"
                                               : "-1 < nu <= 0.5 (plane stress)");
}
template <class Real>
void check_modulus(const char* function, const char* parameter, const Real& m) {
    require(is_finite(m) && m > Real(0), function, parameter, m, "0 < modulus < infinity (Pa)");
}
template <class Real>
void check_material(const char* function, const char* which, const material<Real>& m,
                    plane_state state) {
    const std::string e = std::string(which) + ".E", n = std::string(which) + ".nu";
    check_modulus(function, e.c_str(), m.E);
    check_nu(function, n.c_str(), m.nu, state);
}
/// (kappa + 1)/(4 mu) = (kappa + 1)(1 + nu)/(2 E) of one body, without forming mu (which
/// overflows for a huge E with nu -> -1). May overflow for a denormal E (checked by the caller).
template <class Real>
Real compliance_part(const material<Real>& m, const Real& k) {
    return (k + Real(1)) * (Real(1) + m.nu) / Real(2) / m.E;
}

/// mu1/mu2 = (E1/E2) (1 + nu2)/(1 + nu1), formed on the mantissas and exponents of E1, E2 so that
/// E1/E2 cannot overflow or underflow on the way (only the final ratio can, correctly rounded).
template <class Real>
Real shear_modulus_ratio(const material<Real>& m1, const material<Real>& m2) {
    using std::frexp;
    using std::ldexp;
    int e1 = 0, e2 = 0;
    const Real f1 = frexp(m1.E, &e1), f2 = frexp(m2.E, &e2);
    return ldexp((f1 / f2) * ((Real(1) + m2.nu) / (Real(1) + m1.nu)), e1 - e2);
}

/// |beta| < 1 holds exactly, but near nu -> -1 in plane stress (|beta| -> 1 - (1 + nu)/2) the
/// quotient can round to +-1: return the nearest value inside, within an ulp of the true one.
template <class Real>
Real inside_unit_interval(const Real& b) {
    const Real edge = Real(1) - std::numeric_limits<Real>::epsilon() / Real(2);
    if (b >= Real(1)) return edge;
    if (b <= Real(-1)) return -edge;
    return b;
}

/// Refuses a compliance A that overflows (a denormal modulus) or underflows to 0.
template <class Real>
void check_compliance(const char* function, const Real& c1, const Real& c2, const Real& A,
                      const material<Real>& pad, const material<Real>& specimen) {
    if (is_finite(A) && A > Real(0)) return;
    const char* allowed =
        "0 < (kappa1 + 1)/(4 mu1) + (kappa2 + 1)/(4 mu2) < infinity in this precision";
    if (!is_finite(c1))
        throw_input_error(function, "pad.E", pad.E, allowed,
                          "the compliance A = (kappa + 1)/(4 mu) of the pad overflows");
    if (!is_finite(c2))
        throw_input_error(function, "specimen.E", specimen.E, allowed,
                          "the compliance A = (kappa + 1)/(4 mu) of the specimen overflows");
    throw input_error(function, "pad.E, specimen.E",
                      format_value(pad.E) + ", " + format_value(specimen.E), allowed,
                      A > Real(0) ? "the combination pad.E, specimen.E overflows A"
                                  : "the combination pad.E, specimen.E underflows A to 0");
}
}  // namespace detail

/// Kolosov's constant: 3 - 4 nu (plane strain) or (3 - nu)/(1 + nu) (plane stress).
template <class Real>
Real kappa(Real nu, plane_state state) {
    detail::check_nu("fretting::kappa", "nu", nu, state);
    if (state == plane_state::plane_strain) return Real(3) - Real(4) * nu;
    return (Real(3) - nu) / (Real(1) + nu);
}

/// Shear modulus mu = E / (2 (1 + nu)), Pa.
template <class Real>
Real shear_modulus(const material<Real>& m) {
    detail::check_modulus("fretting::shear_modulus", "E", m.E);
    detail::require(detail::is_finite(m.nu) && m.nu > Real(-1) && m.nu <= Real(0.5),
                    "fretting::shear_modulus", "nu", m.nu, "-1 < nu <= 0.5");
    const Real mu = m.E / (Real(2) * (Real(1) + m.nu));
    if (!(detail::is_finite(mu) && mu > Real(0)))
        throw input_error(
            "fretting::shear_modulus", "E", detail::format_value(m.E),
            "0 < E/(2 (1 + nu)) < infinity in this precision (nu = " + detail::format_value(m.nu) +
                ")",
            mu > Real(0) ? "the combination mu = E/(2 (1 + nu)) of E and nu overflows"
                         : "the combination mu = E/(2 (1 + nu)) of E and nu underflows to 0");
    return mu;
}

/// Compliance A of eqn (2a), 1/Pa: (kappa1 + 1)/(4 mu1) + (kappa2 + 1)/(4 mu2).
template <class Real>
Real compliance_A(const material<Real>& pad, const material<Real>& specimen, plane_state state) {
    detail::check_material("fretting::compliance_A", "pad", pad, state);
    detail::check_material("fretting::compliance_A", "specimen", specimen, state);
    const Real k1 = kappa(pad.nu, state), k2 = kappa(specimen.nu, state);
    const Real c1 = detail::compliance_part(pad, k1), c2 = detail::compliance_part(specimen, k2);
    const Real A = c1 + c2;
    detail::check_compliance("fretting::compliance_A", c1, c2, A, pad, specimen);
    return A;
}

/// Dundurs' beta of eqn (2b):
/// [mu2 (kappa1 - 1) - mu1 (kappa2 - 1)] / [mu2 (kappa1 + 1) + mu1 (kappa2 + 1)].
template <class Real>
Real dundurs_beta(const material<Real>& pad, const material<Real>& specimen, plane_state state) {
    detail::check_material("fretting::dundurs_beta", "pad", pad, state);
    detail::check_material("fretting::dundurs_beta", "specimen", specimen, state);
    const Real k1 = kappa(pad.nu, state), k2 = kappa(specimen.nu, state);
    // Divided by the larger shear modulus, so that neither the moduli nor the products overflow:
    // the ratio r <= 1 (an underflow to 0 is the rigid-body limit, right to rounding).
    const Real r = detail::shear_modulus_ratio(pad, specimen);  // mu1/mu2
    if (r <= Real(1))
        return detail::inside_unit_interval(((k1 - Real(1)) - r * (k2 - Real(1))) /
                                            ((k1 + Real(1)) + r * (k2 + Real(1))));
    const Real s = detail::shear_modulus_ratio(specimen, pad);  // mu2/mu1 < 1
    return detail::inside_unit_interval((s * (k1 - Real(1)) - (k2 - Real(1))) /
                                        (s * (k1 + Real(1)) + (k2 + Real(1))));
}

/// Compliance A for a rigid pad (mu1 -> infinity): (kappa2 + 1)/(4 mu2).
template <class Real>
Real compliance_A_rigid_pad(const material<Real>& specimen, plane_state state) {
    constexpr const char* fn = "fretting::compliance_A_rigid_pad";
    detail::check_material(fn, "specimen", specimen, state);
    const Real A = detail::compliance_part(specimen, kappa(specimen.nu, state));
    if (!(detail::is_finite(A) && A > Real(0)))
        detail::throw_input_error(fn, "specimen.E", specimen.E,
                                  "0 < (kappa2 + 1)/(4 mu2) < infinity in this precision",
                                  "the compliance A of the specimen overflows or underflows");
    return A;
}

/// Dundurs' beta for a rigid pad (mu1 -> infinity): -(kappa2 - 1)/(kappa2 + 1).
template <class Real>
Real dundurs_beta_rigid_pad(const material<Real>& specimen, plane_state state) {
    detail::check_material("fretting::dundurs_beta_rigid_pad", "specimen", specimen, state);
    const Real k2 = kappa(specimen.nu, state);
    return detail::inside_unit_interval(-(k2 - Real(1)) / (k2 + Real(1)));
}

}  // namespace fretting

#endif
