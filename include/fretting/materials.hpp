// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
//
// Material constants of the contact: Kolosov's kappa, the compliance A (eqn 2a) and Dundurs'
// beta (eqn 2b). Body 1 is the pad, body 2 the specimen (the body the coordinates are fixed to,
// the paper's Fig. 2). Swapping the bodies flips the sign of beta.
#ifndef FRETTING_MATERIALS_HPP
#define FRETTING_MATERIALS_HPP

#include <fretting/error.hpp>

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
        return material{Real(2) * mu * (Real(1) + nu), nu};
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
    return m.E / (Real(2) * (Real(1) + m.nu));
}

/// Compliance A of eqn (2a), 1/Pa: (kappa1 + 1)/(4 mu1) + (kappa2 + 1)/(4 mu2).
template <class Real>
Real compliance_A(const material<Real>& pad, const material<Real>& specimen, plane_state state) {
    detail::check_material("fretting::compliance_A", "pad", pad, state);
    detail::check_material("fretting::compliance_A", "specimen", specimen, state);
    const Real mu1 = shear_modulus(pad), mu2 = shear_modulus(specimen);
    const Real k1 = kappa(pad.nu, state), k2 = kappa(specimen.nu, state);
    return (k1 + Real(1)) / (Real(4) * mu1) + (k2 + Real(1)) / (Real(4) * mu2);
}

/// Dundurs' beta of eqn (2b):
/// [mu2 (kappa1 - 1) - mu1 (kappa2 - 1)] / [mu2 (kappa1 + 1) + mu1 (kappa2 + 1)].
template <class Real>
Real dundurs_beta(const material<Real>& pad, const material<Real>& specimen, plane_state state) {
    detail::check_material("fretting::dundurs_beta", "pad", pad, state);
    detail::check_material("fretting::dundurs_beta", "specimen", specimen, state);
    const Real mu1 = shear_modulus(pad), mu2 = shear_modulus(specimen);
    const Real k1 = kappa(pad.nu, state), k2 = kappa(specimen.nu, state);
    return (mu2 * (k1 - Real(1)) - mu1 * (k2 - Real(1))) /
           (mu2 * (k1 + Real(1)) + mu1 * (k2 + Real(1)));
}

/// Compliance A for a rigid pad (mu1 -> infinity): (kappa2 + 1)/(4 mu2).
template <class Real>
Real compliance_A_rigid_pad(const material<Real>& specimen, plane_state state) {
    detail::check_material("fretting::compliance_A_rigid_pad", "specimen", specimen, state);
    return (kappa(specimen.nu, state) + Real(1)) / (Real(4) * shear_modulus(specimen));
}

/// Dundurs' beta for a rigid pad (mu1 -> infinity): -(kappa2 - 1)/(kappa2 + 1).
template <class Real>
Real dundurs_beta_rigid_pad(const material<Real>& specimen, plane_state state) {
    detail::check_material("fretting::dundurs_beta_rigid_pad", "specimen", specimen, state);
    const Real k2 = kappa(specimen.nu, state);
    return -(k2 - Real(1)) / (k2 + Real(1));
}

}  // namespace fretting

#endif
