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
// The constructor validates every input (classify_load for the load) and solves the stick zone,
// so a contact outside the model cannot be constructed. It keeps the units and the full-slip
// amplitude it needs for its checks; everything else is computed when asked and not cached: a
// contact is a small copyable value, its const members are safe to call concurrently, and none
// of them allocates (except to build the message of an input_error it throws).
#ifndef FRETTING_CONTACT_HPP
#define FRETTING_CONTACT_HPP

#include <fretting/constants.hpp>
#include <fretting/crack.hpp>
#include <fretting/detail/scaled_product.hpp>
#include <fretting/edge.hpp>
#include <fretting/error.hpp>
#include <fretting/materials.hpp>
#include <fretting/shear.hpp>
#include <fretting/slip.hpp>
#include <fretting/specimen_stress.hpp>
#include <fretting/stick_zone.hpp>
#include <fretting/worn_profile.hpp>

#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>

namespace fretting {

/// A bulk load of the specimen parallel to the surface given as its stress sigma (Pa, tension
/// positive): the contact converts it to the strain eps2 with the specimen's Hooke's law in the
/// plane state (bulk_strain_from_stress). A tag type: a plain number in its place does not
/// compile, so a strain cannot be passed for a stress by mistake.
template <class Real = double>
struct specimen_bulk_stress {
    Real value;  ///< sigma, Pa
};
template <class Real>
specimen_bulk_stress(Real) -> specimen_bulk_stress<Real>;

/// A bulk load of the specimen given as its strain eps2 parallel to the surface (the paper's
/// epsilon_2, modified eqns 1b and 10a). A tag type like specimen_bulk_stress.
template <class Real = double>
struct specimen_bulk_strain {
    Real value;  ///< eps2, dimensionless
};
template <class Real>
specimen_bulk_strain(Real) -> specimen_bulk_strain<Real>;

/// A worn flat fretting contact (uniform pressure p0 = P/(2a), Faanes 1996) in SI units.
///
///   p0 = P / (2a),  tau = Q / (f P),  beta/f,  bulk term = eps2 / (f p0 A)   [modified eqn (10a)]
///
/// Body 1 is the pad, body 2 the specimen (the body the coordinates are fixed to; eqn 2).
/// shear() is the traction on the pad; the specimen receives -q (docs/theory.md, "Signs and
/// bodies").
///
/// Loading history: the contact returns the state of the proportional first loading, with P, Q
/// and the bulk load applied together from zero (the paper's solution); pressure first and Q
/// afterwards, or a contact worn in full slip and then brought into partial slip, give other
/// tractions (docs/theory.md). What happens after the first loading, over a fretting cycle, is
/// in cycle.hpp and gsl/cycle_route.hpp (docs/cycle.md).
template <class Real = double>
class contact {
public:
    /// Pad and specimen materials in the given plane state (A from eqn 2a, beta from eqn 2b),
    /// normal force P > 0 and tangential force Q (signed, |Q| <= f P) per unit length (N/m),
    /// half-width a > 0 (m), friction coefficient f > 0; no bulk load. Throws input_error
    /// (function "fretting::contact", naming the parameter) for bad input and for loads outside
    /// the model: |Q| < f P validity_limit (the stick zone would reach a contact edge).
    contact(const material<Real>& pad, const material<Real>& specimen, plane_state state, Real P,
            Real Q, Real a, Real f)
        : contact(elastic_of(pad, specimen, state, Real(0), false), P, Q, a, f) {}

    /// The same with a bulk stress sigma (Pa) of the specimen parallel to the surface, converted
    /// to the strain eps2 = (1 - nu^2) sigma/E (plane strain) or sigma/E (plane stress).
    contact(const material<Real>& pad, const material<Real>& specimen, plane_state state, Real P,
            Real Q, Real a, Real f, specimen_bulk_stress<Real> sigma)
        : contact(elastic_of(pad, specimen, state, sigma.value, true), P, Q, a, f) {}

    /// The same with the bulk strain eps2 of the specimen parallel to the surface.
    contact(const material<Real>& pad, const material<Real>& specimen, plane_state state, Real P,
            Real Q, Real a, Real f, specimen_bulk_strain<Real> eps2)
        : contact(elastic_of(pad, specimen, state, eps2.value, false), P, Q, a, f) {}

    /// The same contact from the composite constants directly: compliance A > 0 (1/Pa, eqn 2a)
    /// and Dundurs' beta, -1 < beta < 1 (eqn 2b), and the bulk strain eps2 (no E here, so no
    /// stress: bulk_stress() is empty).
    static contact from_constants(Real A, Real beta, Real P, Real Q, Real a, Real f,
                                  specimen_bulk_strain<Real> eps2 = {Real(0)}) {
        detail::require(detail::is_finite(A) && A > Real(0), fn_name, "A", A,
                        "0 < A < infinity (1/Pa)", "compliance of eqn (2a)");
        detail::check_beta(fn_name, beta);
        return contact(A, beta, P, Q, a, f, eps2.value);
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
    Real tau() const { return stick_.tau(); }        ///< Q/(f P), signed
    Real beta_over_f() const { return beta_ / f_; }  ///< beta/f
    Real bulk_term() const { return bulk_term_; }    ///< eps2/(f p0 A)
    Real lambda() const { return stick_.lambda(); }  ///< beta/f + eps2/(f p0 A)
    /// Bulk stress sigma of the specimen (Pa) when the contact was built from materials:
    /// E eps2/(1 - nu^2) (plane strain) or E eps2 (plane stress); empty for from_constants.
    std::optional<Real> bulk_stress() const {
        if (!has_materials_) return std::nullopt;
        return sigma_;
    }
    /// The pad's material (empty for from_constants).
    std::optional<material<Real>> pad() const {
        if (!has_materials_) return std::nullopt;
        return pad_;
    }
    /// The specimen's material (empty for from_constants).
    std::optional<material<Real>> specimen() const {
        if (!has_materials_) return std::nullopt;
        return specimen_;
    }
    /// The plane state of both bodies (empty for from_constants).
    std::optional<plane_state> state() const {
        if (!has_materials_) return std::nullopt;
        return state_;
    }
    /// Unit of the shear, f p0 = f P/(2a) (Pa), formed without intermediate overflow.
    Real shear_unit() const { return shear_unit_; }
    /// Unit of the slip, A f p0 a = A f P/2 (m), formed without intermediate overflow.
    Real slip_unit() const { return slip_unit_; }
    /// Unit of the worn profile, A p0 a = A P/2 (m), formed without intermediate overflow.
    Real worn_unit() const { return worn_unit_; }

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
    Real stick_half_size() const { return a_ * stick_.alpha(); }
    /// Eccentricity e (m), signed: the stick-zone centre is at pad-centred x = -e, the paper's
    /// origin.
    Real eccentricity() const { return a_ * stick_.eps(); }
    /// Paper's coordinate (origin at the stick-zone centre) of the pad-centred x: x + e.
    Real paper_x(Real x) const { return x + eccentricity(); }
    /// Pad-centred coordinate of the paper's x_paper: x_paper - e.
    Real pad_x(Real x_paper) const { return x_paper - eccentricity(); }
    /// Residual of eqn (10a) for the solved stick zone, in its own sign of Q: equal to
    /// fretting::consistency_residual(stick()). 0 up to rounding.
    Real consistency_residual() const { return fretting::consistency_residual(stick_); }

    // ---- tractions and slip -----------------------------------------------------------------
    /// Shear traction q (Pa, signed like Q) at the pad-centred x (m), |x| <= a (refused
    /// outside): eqn (9) in the stick zone, +-f p0 (eqn 4) in the slip zones.
    Real shear(Real x) const {
        const Real xi = checked_xi("fretting::contact::shear", x);
        return shear_unit_ * fretting::shear(stick_, xi);
    }
    /// Slip g (m, relative tangential displacement, signed like Q) at the pad-centred x,
    /// |x| <= a (refused outside): 0 in the stick zone (eqn 15 integrated from the stick-zone
    /// ends).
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
    /// of full slip, (2/pi) A f p0 a ln(4/(1 - eps0^2)). Computed by the constructor.
    Real full_slip_amplitude() const { return slip_unit_ * delta_; }
    /// Delta of eqn (20): edge-slip sum over delta at the same f (1 at full slip).
    Real slip_ratio() const {
        return detail::slip_ratio_of(detail::make_slip_frame(stick_), log_two_cosh_);
    }

    // ---- worn profile ------------------------------------------------------------------------
    /// Worn profile h (m) at the pad-centred x, |x| <= a: eqn (3) derived from eqn (1a), worn
    /// under the full-slip shear in the direction of this contact's Q (beta_times_f =
    /// beta f sign(Q)), gap convention of eqn (1a), h(0) = 0 (docs/worn_profile.md). Independent
    /// of eps2.
    Real worn_profile(Real x) const {
        const Real xi = checked_xi("fretting::contact::worn_profile", x);
        return worn_unit_ * fretting::worn_profile_at(worn_beta_times_f(), xi);
    }
    /// Exact scar depth h_max - h_min (m): (2/pi) A p0 a ln(1 + exp(pi |beta f|)).
    Real worn_scar_depth() const { return worn_unit_ * detail::scar_depth(worn_beta_times_f()); }
    /// Pad-centred location of the extremum of the worn profile (m): a tanh(pi beta f sign(Q)/2).
    Real worn_profile_extremum() const {
        return a_ * fretting::worn_profile_extremum(worn_beta_times_f());
    }

    // ---- the specimen: stresses and the fretting crack (Section 4) ---------------------------
    /// The specimen's tensile edge: contact_edge::trailing (x = +a) for Q > 0, leading (x = -a)
    /// for Q < 0 (the specimen receives -q, docs/theory.md "Signs and bodies"). Refused at Q = 0.
    contact_edge tensile_edge() const { return tensile_edge_of("fretting::contact::tensile_edge"); }
    /// Stress in the specimen (Pa, tension positive; x along the surface, y the depth) at the
    /// pad-centred x (m) and the depth y >= 0 (m): the uniform pressure p0, the specimen's share
    /// -q of the shear, and the bulk stress of the specimen (bulk_stress()). Every x is
    /// accepted (the field decays away from the contact); on the surface y = 0 the edges
    /// x = -+a are refused (singular), also at a depth y > 0 whose y/a underflows to 0 (the
    /// surface in this precision). A contact from from_constants with a bulk strain has no
    /// bulk stress (no E to convert it): refused (input_error naming bulk_strain).
    stress_state<Real> specimen_stress(Real x, Real y) const {
        constexpr const char* fn = "fretting::contact::specimen_stress";
        const Real xi = checked_field_point(fn, x, y);
        const Real bulk = bulk_over_p0(fn);
        const stress_state<Real> s = renamed(fn, [&] {
            return fretting::specimen_stress(stick_, f_, bulk_stress_over_p0<Real>{bulk}, xi,
                                             far_field(y / a_));
        });
        const Real p = p0();
        const stress_state<Real> out{p * s.xx, p * s.yy, p * s.xy};
        if (!(detail::is_finite(out.xx) && detail::is_finite(out.yy) && detail::is_finite(out.xy)))
            refuse_stress(fn, x, y);
        return out;
    }
    /// Surface direct stress sigma_xx of the specimen (Pa) at the pad-centred x (m), x != -+a:
    /// logarithmically singular at the edges (tension at tensile_edge()), docs/section4.md.
    Real surface_stress_xx(Real x) const {
        constexpr const char* fn = "fretting::contact::surface_stress_xx";
        const Real xi = checked_field_point(fn, x, Real(0));
        const Real bulk = bulk_over_p0(fn);
        const Real out =
            p0() * renamed(fn, [&] {
                return fretting::surface_stress_xx(stick_, f_, bulk_stress_over_p0<Real>{bulk}, xi);
            });
        if (!detail::is_finite(out)) refuse_stress(fn, x, Real(0));
        return out;
    }
    /// K_I and K_II (Pa sqrt(m)) of the fretting crack: an edge crack of depth c (m) perpendicular
    /// to the specimen surface at its tensile edge (refused at Q = 0), under the contact tractions
    /// and the bulk stress (N-point distributed-dislocation rule, crack.hpp; accepted depths
    /// 0 < c <= a N^2/200, within 1 % there: docs/section4.md). K_I < 0: the crack is closed.
    template <std::size_t N = 64>
    stress_intensity<Real> crack_sif(Real c) const {
        return crack_sif<N>(tensile_edge_of("fretting::contact::crack_sif"), c);
    }
    /// The same at the given edge.
    template <std::size_t N = 64>
    stress_intensity<Real> crack_sif(contact_edge edge, Real c) const {
        constexpr const char* fn = "fretting::contact::crack_sif";
        detail::check_crack_depth_si<N>(fn, c, a_);
        const Real bulk = bulk_over_p0(fn);
        const auto rule = make_edge_crack_rule<N, Real>();
        Real y_min = rule.y[0];
        for (const Real& y : rule.y) y_min = y < y_min ? y : y_min;
        // c <= a N^2/200 as checked above; c/a may round above N^2/200: the limit itself
        const Real limit = detail::fretting_crack_depth_limit<N, Real>();
        const Real cn = c / a_ <= limit ? c / a_ : limit;
        if (!(cn * y_min > Real(0)))
            throw input_error(fn, "c", detail::format_value(c),
                              "0 < c with (c/a) min_k y_k > 0 in this precision (m), a = " +
                                  detail::format_value(a_),
                              "the shallowest collocation depth underflows to the surface");
        const stress_intensity<Real> k = renamed(fn, [&] {
            return fretting::fretting_crack_sif<N>(rule, stick_, f_,
                                                   bulk_stress_over_p0<Real>{bulk}, edge, cn);
        });
        using std::sqrt;
        // K/(p0 sqrt(a)) -> Pa sqrt(m), without forming p0 sqrt(a) alone (it may overflow)
        const Real ra = sqrt(a_), p = p0();
        const stress_intensity<Real> out{(p * k.K_I) * ra, (p * k.K_II) * ra};
        if (!(detail::is_finite(out.K_I) && detail::is_finite(out.K_II)))
            throw input_error(fn, "c", detail::format_value(c),
                              "|K| < infinity in this precision (Pa sqrt(m))",
                              "the stress intensity factor overflows");
        return out;
    }

private:
    static constexpr const char* fn_name = "fretting::contact";

    // A normalised Section-4 function called by a member: its refusals (only the overflow of a
    // product with f or the bulk stress can reach here) named for the member.
    template <class F>
    static auto renamed(const char* function, F&& call) -> decltype(call()) {
        try {
            return call();
        } catch (const input_error& e) {
            throw input_error(function, e.parameter(), e.value(), e.allowed(), e.meaning());
        }
    }
    [[noreturn]] static void refuse_stress(const char* function, const Real& x, const Real& y) {
        throw input_error(function, "x, y",
                          detail::format_value(x) + ", " + detail::format_value(y),
                          "|sigma| < infinity in this precision (Pa)",
                          "the stress p0 sigma/p0 at the point overflows");
    }

    // The tensile edge from the sign of Q itself (tau = Q/(fP) may underflow to 0 for a tiny
    // Q), refused for Q = 0 with the name of the member asked.
    contact_edge tensile_edge_of(const char* function) const {
        detail::require(Q_ != Real(0), function, "Q", Q_, "Q != 0 (N/m)",
                        "without a tangential force neither edge is the tensile one");
        return Q_ > Real(0) ? contact_edge::trailing : contact_edge::leading;
    }

    // x (any finite) and y >= 0 (m) of a point of the specimen, as xi = x/a; the surface
    // points at the edges are refused (singular).
    Real checked_field_point(const char* function, const Real& x, const Real& y) const {
        using std::abs;
        detail::require_finite(function, "x", x);
        detail::require(detail::is_finite(y) && y >= Real(0), function, "y", y,
                        "0 <= y < infinity (m)", "the depth below the specimen surface");
        detail::require(y > Real(0) || abs(x) != a_, function, "x", x,
                        "x != -a and x != a on the surface y = 0 (m)",
                        "the stresses are singular at the contact edges");
        const Real xi = far_field(x / a_);
        // an edge at a depth y > 0 whose y/a underflows (x/a is -+1 only for x = -+a: the
        // quotient is correctly rounded and x, a differ by at least an ulp)
        if (!(y / a_ > Real(0) || abs(xi) != Real(1)))
            throw input_error(function, "x", detail::format_value(x),
                              "x/a != -1 and x/a != 1 in this precision where y/a = 0 (m), a = " +
                                  detail::format_value(a_),
                              "the point is within the rounding of a contact edge, where the "
                              "surface stresses are singular");
        return xi;
    }
    // A finite x or y far from a small contact may overflow x/a: the field there is the far
    // field, the value at the largest finite coordinate (to rounding).
    static Real far_field(const Real& v) {
        const Real big = (std::numeric_limits<Real>::max)();
        if (detail::is_finite(v)) return v;
        return v > Real(0) ? big : -big;
    }
    // The bulk stress in units of p0 for the Section-4 functions.
    Real bulk_over_p0(const char* function) const {
        if (!has_materials_) {
            detail::require(eps2_ == Real(0), function, "bulk_strain", eps2_,
                            "0 for a contact built from constants (build it from materials)",
                            "without the specimen's E the bulk strain has no stress");
            return Real(0);
        }
        const Real b = sigma_ / p0();
        detail::require(detail::is_finite(b), function, "bulk_stress", sigma_,
                        "|sigma/p0| < infinity in this precision (Pa)",
                        "the bulk stress in units of the pressure p0 overflows");
        return b;
    }

    // The elastic constants of a checked pair of materials, with the bulk strain.
    struct elastic {
        material<Real> pad, specimen;
        plane_state state;
        Real A, beta, eps2, sigma;
    };
    static elastic elastic_of(const material<Real>& pad, const material<Real>& specimen,
                              plane_state state, const Real& bulk, bool bulk_is_stress) {
        detail::check_material(fn_name, "pad.E", "pad.nu", pad, state);
        detail::check_material(fn_name, "specimen.E", "specimen.nu", specimen, state);
        const Real A = detail::compliance_of(fn_name, pad, specimen, state);
        const Real beta = detail::dundurs_beta_of(pad, specimen, state);
        Real eps2 = bulk, sigma = bulk;
        if (bulk_is_stress) {
            detail::require_finite(fn_name, "bulk_stress", bulk);
            eps2 = detail::bulk_strain_of(fn_name, "bulk_stress", specimen, state, bulk);
        } else {
            detail::require_finite(fn_name, "bulk_strain", bulk);
            // informative only: not refused here (a strain whose stress overflows is refused by
            // the load rules below, through the bulk term)
            const Real c = state == plane_state::plane_strain
                               ? (Real(1) - specimen.nu) * (Real(1) + specimen.nu)
                               : Real(1);
            sigma = bulk == Real(0) ? Real(0) : detail::scaled_product({bulk, specimen.E}, {c});
        }
        return {pad, specimen, state, A, beta, eps2, sigma};
    }

    contact(const elastic& e, Real P, Real Q, Real a, Real f)
        : contact(e.A, e.beta, P, Q, a, f, e.eps2) {
        pad_ = e.pad;
        specimen_ = e.specimen;
        state_ = e.state;
        sigma_ = e.sigma;
        has_materials_ = true;
    }

    [[noreturn]] static void refuse(const char* parameter, const Real& value,
                                    const std::string& allowed, const char* meaning) {
        throw input_error(fn_name, parameter, detail::format_value(value), allowed, meaning);
    }

    // The common constructor: A and beta already valid.
    contact(Real A, Real beta, Real P, Real Q, Real a, Real f, Real bulk_strain)
        : A_(A), beta_(beta), P_(P), Q_(Q), a_(a), f_(f), eps2_(bulk_strain) {
        using std::abs;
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
        detail::require(detail::is_finite(fP), fn_name, "f", f, "f P finite in this precision",
                        "the combination f P (the tangential force at full slip) overflows");
        const Real p = P / (Real(2) * a);
        detail::require(detail::is_finite(p) && p > Real(0), fn_name, "a", a,
                        "0 < P/(2a) < infinity in this precision", "the pressure p0 = P/(2a)");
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
        const Real tau = detail::force_ratio(Q, f, P);
        detail::gamma_exponential<Real> g;
        const load_check<Real> c = detail::classify(tau, beta / f, bulk_term_, g);
        switch (c.status) {
            case load_status::ok:
                break;
            case load_status::tau_not_finite:  // not reached: Q and f P > 0 are finite
            case load_status::pad_slides:
                refuse("Q", Q, "-f P <= Q <= f P = " + detail::format_value(fP) + " (N/m)",
                       "the pad slides: |Q| cannot exceed fP");
            case load_status::lambda_not_finite:
            case load_status::lambda_too_large:
                if (bulk_strain == Real(0))
                    refuse("f", f,
                           "tanh(pi |beta/f| / 2) < 1 in this precision (beta = " +
                               detail::format_value(beta) + ")",
                           "f too small for this dissimilarity: the full-slip stick point would "
                           "lie on "
                           "a contact edge");
                refuse(
                    "bulk_strain", bulk_strain,
                    "tanh(pi |beta/f + eps2/(f p0 A)| / 2) < 1 in this precision (beta/f + eps2/(f "
                    "p0 A) = " +
                        detail::format_value(c.lambda) + ")",
                    "the full-slip stick point would lie on a contact edge");
            case load_status::unloaded_dissimilar:
                // (f P times the limit may underflow to 0, which would read as |Q| >= 0)
                if (!(fP * c.validity_limit > Real(0)))
                    refuse("Q", Q,
                           "Q != 0 (N/m) when beta/f + eps2/(f p0 A) = " +
                               detail::format_value(c.lambda) + " != 0",
                           "without a tangential force a dissimilar pair has no stick zone inside "
                           "the contact: the complete-stick shear (5) is unbounded at the edges");
                [[fallthrough]];
            case load_status::stick_zone_reaches_edge:
                refuse("Q", Q,
                       "|Q| >= f P validity_limit = f P tanh(pi |beta/f + eps2/(f p0 A)| / 2) = " +
                           detail::format_value(fP * c.validity_limit) + " (N/m)",
                       "the stick zone would reach a contact edge: outside this model");
        }
        stick_ = detail::stick_zone_access::solve(tau, c.lambda, g);
        // The largest results: |g| <= delta (eqn 19) and |h| <= the scar depth; their products
        // with the units must be finite too.
        log_two_cosh_ = detail::log_two_cosh(c.lambda);
        delta_ = Real(4) / numbers::pi<Real>() * log_two_cosh_;
        if (!detail::is_finite(slip_unit_ * delta_))
            refuse_combination("A, f, P", {A, f, P},
                               "A f P/2 delta/(A f p0 a) < infinity in this precision",
                               "the combination overflows the slip amplitude delta of eqn (19)");
        // depth <= 2 |beta f| + 2 ln 2/pi < 2 |beta f| + 1: the exact depth only near overflow
        const Real bf = abs(worn_beta_times_f());
        if (!detail::is_finite(worn_unit_ * (Real(2) * bf + Real(1)))) {
            const Real depth = detail::scar_depth(bf);
            if (!(detail::is_finite(depth) && detail::is_finite(worn_unit_ * depth)))
                refuse_combination("A, P, beta, f", {A, P, beta, f},
                                   "A P/2 (scar depth)/(A p0 a) < infinity in this precision",
                                   "the combination overflows the worn scar depth");
        }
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
    Real worn_beta_times_f() const { return beta_ * f_ * detail::stick_zone_access::sign(stick_); }

    Real A_, beta_, P_, Q_, a_, f_, eps2_;
    Real bulk_term_{};
    Real shear_unit_{};    // f p0 = f P/(2a), Pa
    Real slip_unit_{};     // A f p0 a = A f P/2, m
    Real worn_unit_{};     // A p0 a = A P/2, m
    Real log_two_cosh_{};  // ln(2 cosh(gamma/2)), eqns (19), (20)
    Real delta_{};         // delta/(A f p0 a) of eqn (19)
    stick_zone<Real> stick_{};
    // the materials, when given
    material<Real> pad_{Real(0), Real(0)}, specimen_{Real(0), Real(0)};
    plane_state state_{plane_state::plane_strain};
    Real sigma_{};  // bulk stress, Pa
    bool has_materials_ = false;
};

}  // namespace fretting

#endif
