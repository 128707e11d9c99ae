// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
//
// The dimensional facade: one worn flat contact in SI units (forces per unit length, N/m;
// lengths in m; stresses in Pa), built on the normalised closed forms. docs/contact.md.
//
// Coordinates. Every x taken or returned by a member is the library's pad-centred coordinate:
// origin at the centre of the pad, the contact is [-a, a], the leading edge is x = -a, the
// trailing edge x = +a (xi = x/a is the normalised pad-centred coordinate of the other headers).
// The paper measures its x from the centre of the stick zone instead: x_paper = x + e, where
// e = eccentricity() = eps a, so its contact is [-a + e, a + e] and its stick zone |x_paper| <= b.
// paper_x() and pad_x() convert; the eccentricity is signed (negative for beta/f < 0, Q > 0).
//
// The constructor validates every input and solves the stick zone (solve_stick_zone, a handful
// of transcendental calls), so a contact outside the model cannot be constructed. Everything
// else is computed when asked and not cached: a contact is a small copyable value, its const
// members are safe to call concurrently, and none of them allocates (except to build the
// message of an input_error it throws).
#ifndef FRETTING_CONTACT_HPP
#define FRETTING_CONTACT_HPP

#include <fretting/constants.hpp>
#include <fretting/error.hpp>
#include <fretting/materials.hpp>
#include <fretting/shear.hpp>
#include <fretting/slip.hpp>
#include <fretting/stick_zone.hpp>
#include <fretting/worn_profile.hpp>

#include <cmath>
#include <initializer_list>
#include <string>

namespace fretting {

namespace detail {
/// prod(num) / prod(den) of finite numbers, formed on separate mantissas and binary exponents
/// (frexp/ldexp) so that no intermediate product overflows or underflows: only the final
/// result can, and it is then the correctly scaled inf or (sub)normal/zero.
template <class Real>
Real scaled_product(std::initializer_list<Real> num, std::initializer_list<Real> den = {}) {
    using std::frexp;
    using std::ldexp;
    Real m(1);
    long e = 0;
    int k = 0;
    for (const Real& x : num) {
        m *= frexp(x, &k);
        e += k;
        m = frexp(m, &k);
        e += k;
    }
    for (const Real& x : den) {
        m /= frexp(x, &k);
        e -= k;
        m = frexp(m, &k);
        e += k;
    }
    if (m == Real(0)) return m;
    const long lim = 1L << 30;  // far beyond every exponent range: inf or 0 either way
    if (e > lim) e = lim;
    if (e < -lim) e = -lim;
    return ldexp(m, static_cast<int>(e));
}
}  // namespace detail

/// A worn flat fretting contact (uniform pressure p0 = P/(2a), Faanes 1996) in SI units.
///
///   p0 = P / (2a),  tau = Q / (f P),  beta/f,  bulk term = eps2 / (f p0 A)   [modified eqn (10a)]
///
/// Body 1 is the pad, body 2 the specimen (the body the coordinates are fixed to; eqn 2).
template <class Real = double>
class contact {
public:
    /// Pad and specimen materials in the given plane state (A from eqn 2a, beta from eqn 2b),
    /// normal force P > 0 and tangential force Q (signed, |Q| <= f P) per unit length (N/m),
    /// half-width a > 0 (m), friction coefficient f > 0, optional bulk strain eps2 of the
    /// specimen parallel to the surface. Throws input_error (function "fretting::contact",
    /// naming the parameter) for bad input and for loads outside the model:
    /// |Q| < f P validity_limit (the stick zone would reach a contact edge).
    contact(material<Real> pad, material<Real> specimen, plane_state state, Real P, Real Q, Real a,
            Real f, Real bulk_strain = Real(0))
        : contact(checked_A(pad, specimen, state), checked_beta(pad, specimen, state), P, Q, a, f,
                  bulk_strain) {}

    /// The same contact from the composite constants directly: compliance A > 0 (1/Pa, eqn 2a)
    /// and Dundurs' beta, -1 < beta < 1 (eqn 2b).
    static contact from_constants(Real A, Real beta, Real P, Real Q, Real a, Real f,
                                  Real bulk_strain = Real(0)) {
        detail::require(detail::is_finite(A) && A > Real(0), fn_name, "A", A,
                        "0 < A < infinity (1/Pa)", "compliance of eqn (2a)");
        detail::require(detail::is_finite(beta) && beta > Real(-1) && beta < Real(1), fn_name,
                        "beta", beta, "-1 < beta < 1", "Dundurs' beta of eqn (2b)");
        return contact(A, beta, P, Q, a, f, bulk_strain);
    }

    // ---- inputs and derived constants -------------------------------------------------------
    Real A() const { return A_; }                    ///< compliance, 1/Pa (eqn 2a)
    Real beta() const { return beta_; }              ///< Dundurs' beta (eqn 2b)
    Real normal_force() const { return P_; }         ///< P, N/m
    Real tangential_force() const { return Q_; }     ///< Q, N/m, signed
    Real half_width() const { return a_; }           ///< a, m
    Real friction() const { return f_; }             ///< f
    Real bulk_strain() const { return eps2_; }       ///< eps2 of the specimen
    Real p0() const { return P_ / (Real(2) * a_); }  ///< uniform pressure P/(2a), Pa
    Real tau() const { return stick_.tau; }          ///< Q/(f P), signed
    Real beta_over_f() const { return beta_ / f_; }  ///< beta/f
    Real bulk_term() const { return bulk_term_; }    ///< eps2/(f p0 A)
    Real lambda() const { return stick_.lambda; }    ///< beta/f + eps2/(f p0 A)

    // ---- stick zone --------------------------------------------------------------------------
    /// Partial slip (|Q| < fP) or full slip (|Q| = fP).
    fretting::regime kind() const { return stick_.kind(); }
    /// The normalised solution (alpha = b/a, eps = e/a, ...).
    const stick_zone<Real>& stick() const { return stick_; }
    /// Pad-centred lower end of the stick zone, -b - e (m).
    Real stick_lower() const { return a_ * stick_.lower(); }
    /// Pad-centred upper end of the stick zone, b - e (m).
    Real stick_upper() const { return a_ * stick_.upper(); }
    /// Half-size b of the stick zone (m).
    Real stick_half_size() const { return a_ * stick_.alpha; }
    /// Eccentricity e (m), signed: the stick-zone centre is at pad-centred x = -e, the paper's
    /// origin.
    Real eccentricity() const { return a_ * stick_.eps; }
    /// Paper's coordinate (origin at the stick-zone centre) of the pad-centred x: x + e.
    Real paper_x(Real x) const { return x + eccentricity(); }
    /// Pad-centred coordinate of the paper's x_paper: x_paper - e.
    Real pad_x(Real x_paper) const { return x_paper - eccentricity(); }
    /// Residual of eqn (10a) for the solved stick zone (of the positive problem): 0 up to
    /// rounding.
    Real consistency_residual() const {
        return fretting::consistency_residual(stick_.alpha, stick_.eps_pos, beta_ / f_, bulk_term_);
    }

    // ---- tractions and slip -----------------------------------------------------------------
    /// Shear traction q (Pa, signed like Q) at the pad-centred x (m): eqn (9) in the stick zone,
    /// +-f p0 (eqn 4) in the slip zones, 0 outside the contact |x| > a.
    Real shear(Real x) const {
        detail::require_finite("fretting::contact::shear", "x", x);
        using std::abs;
        if (abs(x) > a_) return Real(0);
        return shear_unit_ * fretting::shear(stick_, x / a_);
    }
    /// Slip g (m, relative tangential displacement, signed like Q) at the pad-centred x,
    /// |x| <= a: 0 in the stick zone (eqn 15 integrated from the stick-zone ends).
    Real slip(Real x) const {
        const Real xi = checked_xi("fretting::contact::slip", x);
        return slip_unit_ * fretting::slip(stick_, xi);
    }
    /// Slips at the leading (x = -a) and trailing (x = +a) edges (m).
    edge_slips<Real> edge_slip() const {
        const edge_slips<Real> g = fretting::edge_slip(stick_);
        return edge_slips<Real>{slip_unit_ * g.leading, slip_unit_ * g.trailing};
    }
    /// Tip-to-tip slip amplitude delta of eqn (19) at this f (m): the edge-slip sum on the verge
    /// of full slip, (2/pi) A f p0 a ln(4/(1 - eps0^2)).
    Real full_slip_amplitude() const {
        return slip_unit_ * fretting::full_slip_amplitude(beta_ / f_, bulk_term_);
    }
    /// Delta of eqn (20): edge-slip sum over delta at the same f (1 at full slip).
    Real slip_ratio() const { return fretting::slip_ratio(stick_); }

    // ---- worn profile ------------------------------------------------------------------------
    /// Worn profile h (m) at the pad-centred x, |x| <= a: eqn (3) derived from eqn (1a), worn
    /// under the full-slip shear in the direction of this contact's Q (beta_f = beta f sign(Q)),
    /// gap convention of eqn (1a), h(0) = 0 (docs/worn_profile.md). Independent of eps2.
    Real worn_profile(Real x) const {
        const Real xi = checked_xi("fretting::contact::worn_profile", x);
        return worn_unit_ * fretting::worn_profile(xi, worn_beta_f());
    }
    /// Exact scar depth h_max - h_min (m): (2/pi) A p0 a ln(1 + exp(pi |beta f|)).
    Real worn_scar_depth() const { return worn_unit_ * fretting::worn_scar_depth(worn_beta_f()); }
    /// Pad-centred location of the extremum of the worn profile (m): a tanh(pi beta_f / 2).
    Real worn_profile_extremum() const {
        return a_ * fretting::worn_profile_extremum(worn_beta_f());
    }

private:
    static constexpr const char* fn_name = "fretting::contact";

    static void check_materials(const material<Real>& pad, const material<Real>& specimen,
                                plane_state state) {
        detail::check_modulus(fn_name, "pad.E", pad.E);
        detail::check_nu(fn_name, "pad.nu", pad.nu, state);
        detail::check_modulus(fn_name, "specimen.E", specimen.E);
        detail::check_nu(fn_name, "specimen.nu", specimen.nu, state);
    }
    // Both run the checks first: the order of evaluation of the delegating constructor's
    // arguments is unspecified, and the refusal must name fretting::contact either way.
    static Real checked_A(const material<Real>& pad, const material<Real>& specimen,
                          plane_state state) {
        check_materials(pad, specimen, state);
        return compliance_A(pad, specimen, state);
    }
    static Real checked_beta(const material<Real>& pad, const material<Real>& specimen,
                             plane_state state) {
        check_materials(pad, specimen, state);
        return dundurs_beta(pad, specimen, state);
    }

    [[noreturn]] static void refuse(const char* parameter, const Real& value,
                                    const std::string& allowed, const char* meaning) {
        throw input_error(fn_name, parameter, detail::format_value(value), allowed, meaning);
    }

    // The common constructor: A and beta already valid.
    contact(Real A, Real beta, Real P, Real Q, Real a, Real f, Real bulk_strain)
        : A_(A), beta_(beta), P_(P), Q_(Q), a_(a), f_(f), eps2_(bulk_strain) {
        using std::abs;
        using std::exp;
        using std::log1p;
        using std::tanh;
        detail::require(detail::is_finite(P) && P > Real(0), fn_name, "P", P,
                        "0 < P < infinity (N/m)",
                        "normal force per unit length: the pad must press on the specimen");
        detail::require(detail::is_finite(a) && a > Real(0), fn_name, "a", a,
                        "0 < a < infinity (m)", "half-width of the contact");
        detail::require(detail::is_finite(f) && f > Real(0), fn_name, "f", f, "0 < f < infinity",
                        "coefficient of friction");
        detail::require_finite(fn_name, "Q", Q);
        detail::require_finite(fn_name, "bulk_strain", bulk_strain);
        const Real fP = f * P;
        detail::require(detail::is_finite(fP), fn_name, "f", f, "f P finite");
        const Real p = P / (Real(2) * a);
        detail::require(detail::is_finite(p) && p > Real(0), fn_name, "a", a,
                        "0 < P/(2a) < infinity in this precision", "the pressure p0 = P/(2a)");
        if (!(abs(Q) <= fP))
            refuse("Q", Q, "-f P <= Q <= f P = " + detail::format_value(fP) + " (N/m)",
                   "the pad slides: |Q| cannot exceed fP");
        const Real tau = Q / fP;
        // The units of the results, each formed as one scaled product: A f = 3e-328 would
        // underflow on the way to A f p0 a = 1.5e-268, and f p0 may overflow although f P
        // and p0 do not. A unit that is not representable is refused here.
        const Real half = Real(1) / Real(2);
        shear_unit_ = detail::scaled_product({f, P, half}, {a});
        slip_unit_ = detail::scaled_product({A, f, P, half});
        worn_unit_ = detail::scaled_product({A, P, half});
        if (!(detail::is_finite(shear_unit_) && shear_unit_ > Real(0)))
            refuse_combination("f, P, a", {f, P, a}, "0 < f P/(2a) < infinity in this precision",
                               shear_unit_ > Real(0)
                                   ? "the combination overflows the shear unit f p0 (Pa)"
                                   : "the combination underflows the shear unit f p0 (Pa) to 0");
        if (!(detail::is_finite(slip_unit_) && slip_unit_ > Real(0)))
            refuse_combination("A, f, P", {A, f, P}, "0 < A f P/2 < infinity in this precision",
                               slip_unit_ > Real(0)
                                   ? "the combination overflows the slip unit A f p0 a (m)"
                                   : "the combination underflows the slip unit A f p0 a (m) to 0");
        if (!(detail::is_finite(worn_unit_) && worn_unit_ > Real(0)))
            refuse_combination("A, P", {A, P}, "0 < A P/2 < infinity in this precision",
                               worn_unit_ > Real(0)
                                   ? "the combination overflows the worn-profile unit A p0 a (m)"
                                   : "the combination underflows the worn-profile unit A p0 a "
                                     "(m) to 0");
        // eps2/(f p0 A) = 2 a eps2/(f P A); exactly 0 without a bulk strain
        bulk_term_ = bulk_strain == Real(0)
                         ? Real(0)
                         : detail::scaled_product({bulk_strain, a, Real(2)}, {f, P, A});
        const Real lambda = beta / f + bulk_term_;
        const Real pi = fretting::pi<Real>();
        const Real limit = tanh(pi * abs(lambda) / Real(2));
        if (!(detail::is_finite(bulk_term_) && detail::is_finite(lambda) && limit < Real(1))) {
            if (bulk_strain == Real(0))
                refuse("f", f,
                       "tanh(pi |beta/f| / 2) < 1 in this precision (beta = " +
                           detail::format_value(beta) + ")",
                       "f too small for this dissimilarity: the full-slip stick point would lie on "
                       "a contact edge");
            refuse("bulk_strain", bulk_strain,
                   "tanh(pi |beta/f + eps2/(f p0 A)| / 2) < 1 in this precision",
                   "the full-slip stick point would lie on a contact edge");
        }
        if (!(abs(tau) >= limit))
            refuse("Q", Q,
                   "|Q| >= f P tanh(pi |beta/f + eps2/(f p0 A)| / 2) = " +
                       detail::format_value(fP * limit) + " (N/m)",
                   "the stick zone would reach a contact edge: outside this model");
        stick_ = solve_stick_zone(tau, beta / f, bulk_term_);
        // The largest results: |g| <= delta (eqn 19) and |h| <= the scar depth; their products
        // with the units must be finite too.
        const Real delta = fretting::full_slip_amplitude(beta / f, bulk_term_);
        if (!detail::is_finite(slip_unit_ * delta))
            refuse_combination("A, f, P", {A, f, P},
                               "A f P/2 delta/(A f p0 a) < infinity in this precision",
                               "the combination overflows the slip amplitude delta of eqn (19)");
        const Real bf = abs(worn_beta_f());
        const Real depth = Real(2) * bf + Real(2) / pi * log1p(exp(-(pi * bf)));
        if (!(detail::is_finite(depth) && detail::is_finite(worn_unit_ * depth)))
            refuse_combination("A, P, beta, f", {A, P, beta, f},
                               "A P/2 (scar depth)/(A p0 a) < infinity in this precision",
                               "the combination overflows the worn scar depth");
    }

    [[noreturn]] static void refuse_combination(const char* parameters,
                                                std::initializer_list<Real> values,
                                                const char* allowed, const char* meaning) {
        std::string text;
        for (const Real& v : values) text += (text.empty() ? "" : ", ") + detail::format_value(v);
        throw input_error(fn_name, parameters, text, allowed, meaning);
    }

    Real checked_xi(const char* function, const Real& x) const {
        using std::abs;
        detail::require(detail::is_finite(x) && abs(x) <= a_, function, "x", x,
                        "-a <= x <= a (m, pad-centred)", "the point must lie in the contact");
        const Real xi = x / a_;  // |x| <= a gives |xi| <= 1 exactly (monotone rounding)
        return xi;
    }
    Real worn_beta_f() const { return beta_ * f_ * stick_.sign; }

    Real A_, beta_, P_, Q_, a_, f_, eps2_;
    Real bulk_term_{};
    Real shear_unit_{};  // f p0 = f P/(2a), Pa
    Real slip_unit_{};   // A f p0 a = A f P/2, m
    Real worn_unit_{};   // A p0 a = A P/2, m
    stick_zone<Real> stick_{};
};

}  // namespace fretting

#endif
