// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
//
// The per-contact constants the batch kernels (batch_kernels.inc) work from: plain structs,
// filled once per batch call, so that the kernels do not depend on how stick_zone stores its
// values. batch_zone_of() is the one function that reads a stick zone for them.
#ifndef FRETTING_DETAIL_BATCH_SETUP_HPP
#define FRETTING_DETAIL_BATCH_SETUP_HPP

#include <fretting/constants.hpp>
#include <fretting/slip.hpp>
#include <fretting/stick_zone.hpp>

#include <cmath>

namespace fretting {
namespace detail {

/// What the kernels need of a solved stick zone (positive problem, see stick_zone.hpp).
template <class Real>
struct batch_zone {
    Real sign;     ///< +1 for tau >= 0, -1 for tau < 0
    Real alpha;    ///< b/a
    Real eps_pos;  ///< eccentricity of the positive problem
    Real mu;       ///< the margin of the cancellation-free eqn (9) (stick_zone.hpp)
    Real eps0;     ///< tanh(gamma/2), signed like lambda
};

/// The one place where the batch kernels read a stick zone.
template <class Real>
batch_zone<Real> batch_zone_of(const stick_zone<Real>& s) noexcept {
    using access = stick_zone_access;
    return {access::sign(s), s.alpha(), access::eps_pos(s), access::mu(s), access::eps0(s)};
}

/// Eqn (9) in the stick zone of the positive problem, eqn (4) outside (shear.hpp):
/// q = sign (2/pi) atan2(mu + e0 d_near, sqrt(d_lower d_upper)), d_lower = xp - lo,
/// d_upper = hi - xp, d_near = d_lower if lower_near else d_upper.
template <class Real>
struct shear_setup {
    Real sign, lo, hi, mu, e0, two_over_pi;
    bool lower_near;
    bool has_stick_zone;  ///< alpha > 0 (else q = sign everywhere)
};

template <class Real>
shear_setup<Real> make_shear_setup(const batch_zone<Real>& z) noexcept {
    shear_setup<Real> k{};
    k.sign = z.sign;
    k.lo = -z.alpha - z.eps_pos;
    k.hi = z.alpha - z.eps_pos;
    k.mu = z.mu;
    k.e0 = z.eps0 < Real(0) ? -z.eps0 : z.eps0;
    k.two_over_pi = Real(2) / fretting::numbers::pi<Real>();
    k.lower_near = z.eps0 > Real(0);
    k.has_stick_zone = z.alpha > Real(0);
    return k;
}

/// The constants of one slip zone of the positive problem in zone_slip() (slip.hpp), with
/// the per-zone terms of its half-angle form computed once, by the same expressions.
template <class Real>
struct slip_side {
    Real xP, xQ, cQ, sP, sQ;  ///< as in zone_slip()
    Real tP, tQ, k;           ///< tanh(p/2), tanh(q/2) and k of the half-angle form
    Real one_minus_tP, one_minus_tQ, cQ_plus_alpha;
    Real gQ;        ///< the exact gap cQ - alpha to the near edge (slip_frame gp, gm)
    bool nonempty;  ///< sQ > 0: the zone exists
};

template <class Real>
slip_side<Real> make_slip_side(const Real& alpha, const Real& xP, const Real& xQ, const Real& cQ,
                               const Real& sP, const Real& sQ, const Real& gQ) noexcept {
    const Real two(2);
    slip_side<Real> z{};
    z.xP = xP;
    z.xQ = xQ;
    z.cQ = cQ;
    z.sP = sP;
    z.sQ = sQ;
    z.gQ = gQ;
    z.nonempty = sQ > Real(0) && alpha > Real(0);
    if (z.nonempty) {
        z.tP = two * xP * sP / ((xP + alpha) * (xP + alpha));
        z.tQ = two * xQ * sQ / ((xQ + alpha) * (xQ + alpha));
        z.k = alpha * (xP + xQ) * (xQ + alpha) / ((xP + alpha) * xQ * sQ);
        z.one_minus_tP = two * alpha / (xP + alpha);
        z.one_minus_tQ = two * alpha / (xQ + alpha);
        z.cQ_plus_alpha = gQ + two * alpha;  // as zone_slip() forms it
    }
    return z;
}

/// The slip of the positive problem (positive_slip() in slip.hpp) for the kernels:
/// side[0] the zone towards the trailing edge (u > alpha), side[1] the leading one.
template <class Real>
struct slip_setup {
    Real sign, pi;
    slip_frame<Real> frame;
    slip_side<Real> side[2];
    bool full_slip;  ///< alpha = 0: eqn (17), evaluated by the scalar function
};

template <class Real>
slip_setup<Real> make_slip_setup(const batch_zone<Real>& z, const slip_frame<Real>& fr) noexcept {
    slip_setup<Real> k{};
    k.sign = z.sign;
    k.pi = fretting::numbers::pi<Real>();
    k.frame = fr;
    k.full_slip = !(fr.alpha > Real(0));
    const Real one(1);
    k.side[0] = make_slip_side(fr.alpha, fr.xm, fr.xp, one + fr.eps, fr.sm, fr.sp, fr.gp);
    k.side[1] = make_slip_side(fr.alpha, fr.xp, fr.xm, one - fr.eps, fr.sp, fr.sm, fr.gm);
    return k;
}

}  // namespace detail
}  // namespace fretting

#endif
