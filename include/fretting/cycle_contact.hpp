// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
//
// The fretting cycle of a dimensional contact in SI units (docs/fatigue.md): the zero-mean cycle
// +-Q0 of a fretting::contact built at +Q0 (its Q > 0 is the amplitude, its bulk stress the
// in-phase amplitude: +sigma at +Q0, -sigma at -Q0) after the proportional first loading: the
// steady cycle and the first unloading (stick zones in m, edge slips in m, energies in J/m) and
// the fatigue quantities of fretting/fatigue.hpp in Pa, Pa sqrt(m), m.
//
// contact_cycle<Real> (zero_residual) is closed form and refuses beta/f != 0 (except full slip,
// tau0 = 1); fretting::gsl::make_contact_cycle (fretting/gsl/fatigue.hpp) takes the residual
// traction from the numerical route and accepts any beta/f. Positions x are pad-centred (m), as
// in contact.hpp; depths y and crack depths c in m.
#ifndef FRETTING_CYCLE_CONTACT_HPP
#define FRETTING_CYCLE_CONTACT_HPP

#include <fretting/contact.hpp>
#include <fretting/crack.hpp>
#include <fretting/cycle.hpp>
#include <fretting/edge.hpp>
#include <fretting/error.hpp>
#include <fretting/fatigue.hpp>
#include <fretting/materials.hpp>
#include <fretting/specimen_stress.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

namespace fretting {

/// The fretting cycle +-Q0 of a contact in SI units. Built from a contact at +Q0 (Q > 0):
/// throws input_error (function "fretting::contact_cycle") for Q <= 0, for a cycle outside the
/// closed-form steady regime (classify_cycle: tau0 = Q/(fP) >= pi |S|/2, S the bulk term), for a
/// bulk strain without the specimen's E (from_constants), and (zero_residual) for beta/f != 0.
template <class Real = double, class Residual = zero_residual<Real>>
class contact_cycle {
public:
    /// The residual built from the steady cycle (Residual(cycle)).
    explicit contact_cycle(const contact<Real>& c)
        : contact_cycle(c, [](const steady_cycle<Real>& s) { return Residual(s); }) {}

    /// The residual built by make_residual(const steady_cycle<Real>&).
    template <class MakeResidual>
    contact_cycle(const contact<Real>& c, MakeResidual&& make_residual)
        : contact_(c),
          fatigue_(make(c, std::forward<MakeResidual>(make_residual))),
          a_(c.half_width()),
          p0_(c.p0()) {
        using std::sqrt;
        k_unit_ = p0_ * sqrt(a_);
        energy_unit_ = c.shear_unit() * c.slip_unit() * a_;
        if (c.specimen()) {
            specimen_ = elastic_specimen<Real>{c.specimen()->nu, *c.state()};
            strain_unit_ = p0_ / c.specimen()->E;
        }
    }

    // ---- the cycle ---------------------------------------------------------------------------
    /// The contact at +Q0 after the proportional first loading (the paper's solution).
    const contact<Real>& first_loading() const { return contact_; }
    /// The normalised fatigue quantities (fatigue.hpp units).
    const cycle_fatigue<Real, Residual>& normalised() const { return fatigue_; }
    /// The amplitude Q0 (N/m).
    Real amplitude() const { return contact_.tangential_force(); }
    /// Steady stick zone (pad-centred, m): the points that never slip again; lower end.
    Real stick_lower() const { return a_ * fatigue_.cycle().lower(); }
    /// Upper end of the steady stick zone (m).
    Real stick_upper() const { return a_ * fatigue_.cycle().upper(); }
    /// Peak-to-peak edge slips over the steady cycle (m, >= 0).
    edge_slips<Real> edge_slip_range() const {
        const edge_slips<Real> r = cyclic_edge_slip_range(fatigue_.cycle());
        const Real u = contact_.slip_unit();
        return {u * r.leading, u * r.trailing};
    }
    /// Local cyclic slip range (m) at the pad-centred x, |x| <= a.
    Real slip_range(Real x) const {
        return contact_.slip_unit() *
               fatigue_.slip_range(in_contact("fretting::contact_cycle::slip_range", x));
    }
    /// Energy dissipated per steady cycle and unit length of contact (J/m).
    Real energy_per_cycle() const { return energy_unit_ * cycle_energy(fatigue_.cycle()); }
    /// The first unloading: stick zone (m), signed edge-slip increments (m), energy (J/m).
    cycle_half<Real> first_unloading() const {
        const cycle_half<Real> u = fatigue_.first_unloading();
        const Real s = contact_.slip_unit();
        return {a_ * u.lower,
                a_ * u.upper,
                {s * u.edge_slip.leading, s * u.edge_slip.trailing},
                energy_unit_ * u.energy};
    }

    // ---- tractions and stresses (Pa) ----------------------------------------------------------
    /// The pad's shear q (Pa) at a state, |x| <= a.
    Real shear(cycle_state state, Real x) const {
        return contact_.shear_unit() *
               fatigue_.shear(state, in_contact("fretting::contact_cycle::shear", x));
    }
    /// The specimen's stress (Pa) at (x, y), y >= 0 (m); on the surface x != -+a.
    stress_state<Real> stress(cycle_state state, Real x, Real y) const {
        Real yn(0);
        const Real xi = field_point("fretting::contact_cycle::stress", x, y, yn);
        return scaled(fatigue_.stress(state, xi, yn));
    }
    /// Mean over the steady cycle (Pa).
    stress_state<Real> stress_mean(Real x, Real y) const {
        Real yn(0);
        const Real xi = field_point("fretting::contact_cycle::stress_mean", x, y, yn);
        return scaled(fatigue_.stress_mean(xi, yn));
    }
    /// Range over the steady cycle, sigma(steady_max) - sigma(steady_min) (Pa; closed form).
    stress_state<Real> stress_range(Real x, Real y) const {
        Real yn(0);
        const Real xi = field_point("fretting::contact_cycle::stress_range", x, y, yn);
        return scaled(fatigue_.stress_range(xi, yn));
    }
    /// Surface sigma_xx (Pa) at a state, x != -+a.
    Real surface_stress_xx(cycle_state state, Real x) const {
        Real yn(0);
        const Real xi = field_point("fretting::contact_cycle::surface_stress_xx", x, Real(0), yn);
        return p0_ * fatigue_.surface_stress_xx(state, xi);
    }
    /// Range of the surface sigma_xx over the steady cycle (Pa), x != -+a.
    Real surface_stress_xx_range(Real x) const {
        Real yn(0);
        const Real xi =
            field_point("fretting::contact_cycle::surface_stress_xx_range", x, Real(0), yn);
        return p0_ * fatigue_.surface_stress_xx_range(xi);
    }
    /// sigma_xx next to an edge at a state: sigma_xx = log_coefficient ln(a/d) + inside/outside
    /// (Pa) at the distance d from the edge.
    edge_asymptote<Real> edge_stress_xx(cycle_state state, contact_edge edge) const {
        const edge_asymptote<Real> e = fatigue_.edge_stress_xx(state, edge);
        return {p0_ * e.log_coefficient, p0_ * e.inside, p0_ * e.outside};
    }
    /// The same for the range over the steady cycle.
    edge_asymptote<Real> edge_stress_xx_range(contact_edge edge) const {
        const edge_asymptote<Real> e = fatigue_.edge_stress_xx_range(edge);
        return {p0_ * e.log_coefficient, p0_ * e.inside, p0_ * e.outside};
    }
    /// Largest surface sigma_xx (Pa) at a state over |x| <= 2a, at least edge_distance (m) from
    /// the edges; position in m.
    surface_peak<Real> largest_tensile_stress(cycle_state state, Real edge_distance) const {
        return peak_si(
            fatigue_.largest_tensile_stress(
                state, distance("fretting::contact_cycle::largest_tensile_stress", edge_distance)),
            p0_);
    }
    /// Largest |range| of the surface sigma_xx (Pa) over |x| <= 2a, at least edge_distance (m)
    /// from the edges.
    surface_peak<Real> largest_stress_range(Real edge_distance) const {
        return peak_si(fatigue_.largest_stress_range(distance(
                           "fretting::contact_cycle::largest_stress_range", edge_distance)),
                       p0_);
    }

    // ---- the edge crack (Pa sqrt(m)) ------------------------------------------------------------
    /// K over the cycle of an edge crack of depth c (m) at the edge (cycle_fatigue::crack):
    /// 0 < c <= a N^2/200.
    template <std::size_t N>
    cycle_crack<Real> crack(const cycle_crack_rules<N, Real>& rules, contact_edge edge,
                            Real c) const {
        constexpr const char* fn = "fretting::contact_cycle::crack";
        detail::check_crack_depth_si<N>(fn, c, a_);
        cycle_crack<Real> k = fatigue_.crack(rules, edge, c / a_);
        k.depth = c;
        for (sif_estimate<Real>* s :
             {&k.first_max, &k.steady_max, &k.steady_min, &k.cycle_max, &k.cycle_min}) {
            s->K_I *= k_unit_;
            s->K_II *= k_unit_;
            s->K_I_error *= k_unit_;
            s->K_II_error *= k_unit_;
        }
        k.delta_K_I *= k_unit_;
        k.delta_K_I_error *= k_unit_;
        k.delta_K_II *= k_unit_;
        k.delta_K_II_error *= k_unit_;
        k.open_delta_K_I *= k_unit_;
        return k;
    }
    /// The same at the trailing edge x = +a, the specimen's tensile edge at +Q0.
    template <std::size_t N>
    cycle_crack<Real> crack(const cycle_crack_rules<N, Real>& rules, Real c) const {
        return crack(rules, contact_edge::trailing, c);
    }

    // ---- damage parameters --------------------------------------------------------------------
    /// The Ruiz parameters at |x| < a (sigma, shear in Pa, slip range in m; products in Pa^2,
    /// Pa m and Pa^2 m).
    ruiz_values<Real> ruiz(Real x) const {
        return ruiz_si(fatigue_.ruiz(in_contact("fretting::contact_cycle::ruiz", x)));
    }
    /// Their maxima along the contact, at least edge_distance (m) from the edges.
    ruiz_maxima<Real> ruiz_max(Real edge_distance) const {
        const ruiz_maxima<Real> m =
            fatigue_.ruiz_max(distance("fretting::contact_cycle::ruiz_max", edge_distance));
        const Real s = p0_ * contact_.shear_unit(),
                   w = contact_.shear_unit() * contact_.slip_unit();
        return {peak_si(m.sigma_shear, s), peak_si(m.shear_slip, w),
                peak_si(m.sigma_shear_slip, s * contact_.slip_unit())};
    }
    /// SWT on the critical plane at (x, y) (Pa = J/m^3), Hooke's law of the specimen in the
    /// contact's plane state. Needs a contact built from materials.
    critical_plane<Real> swt(Real x, Real y) const {
        Real yn(0);
        const Real xi = field_point("fretting::contact_cycle::swt", x, y, yn);
        return plane_si(fatigue_.swt(elastic("fretting::contact_cycle::swt"), xi, yn),
                        p0_ * strain_unit_);
    }
    /// The largest SWT on the surface |x| <= 2a, at least edge_distance (m) from the edges.
    surface_critical_plane<Real> swt_surface_max(Real edge_distance) const {
        const surface_critical_plane<Real> m = fatigue_.swt_surface_max(
            elastic("fretting::contact_cycle::swt_surface_max"),
            distance("fretting::contact_cycle::swt_surface_max", edge_distance));
        return {plane_si(m.plane, p0_ * strain_unit_), a_ * m.position, m.at_edge_distance};
    }
    /// Fatemi-Socie on the critical plane at (x, y) (dimensionless), k and sigma_y (Pa) given.
    critical_plane<Real> fatemi_socie(const fatemi_socie_constants<Real>& constants, Real x,
                                      Real y) const {
        constexpr const char* fn = "fretting::contact_cycle::fatemi_socie";
        Real yn(0);
        const Real xi = field_point(fn, x, y, yn);
        detail::require(
            detail::is_finite(constants.yield_stress) && constants.yield_stress > Real(0), fn,
            "yield_stress", constants.yield_stress, "0 < yield_stress < infinity (Pa)");
        const fatemi_socie_constants<Real> n{constants.k, constants.yield_stress / p0_};
        if (!(detail::is_finite(n.yield_stress) && n.yield_stress > Real(0)))
            throw input_error(fn, "yield_stress", detail::format_value(constants.yield_stress),
                              "0 < yield_stress/p0 < infinity in this precision, p0 = " +
                                  detail::format_value(p0_) + " Pa",
                              "the yield stress in units of the pressure p0");
        const elastic_specimen<Real>& m = elastic(fn);
        try {
            return plane_si(fatigue_.fatemi_socie(m, n, xi, yn), strain_unit_);
        } catch (const input_error& e) {  // k (its range, the overflow): under this name
            throw input_error(fn, e.parameter(), e.value(), e.allowed(), e.meaning());
        }
    }

private:
    template <class MakeResidual>
    static cycle_fatigue<Real, Residual> make(const contact<Real>& c, MakeResidual&& mk) {
        constexpr const char* fn = "fretting::contact_cycle";
        const Real Q = c.tangential_force();
        detail::require(Q > Real(0), fn, "Q", Q, "0 < Q <= f P (N/m)",
                        "the contact at +Q0: Q is the amplitude of the cycle +-Q0 (a cycle that "
                        "starts towards -Q0 is the mirror image)");
        const cycle_check<Real> check = classify_cycle(c.tau(), c.beta_over_f(), c.bulk_term());
        if (!check.ok()) detail::throw_cycle_refusal(fn, check);
        Real b(0);
        if (c.bulk_stress()) {
            b = *c.bulk_stress() / c.p0();
        } else {
            detail::require(c.bulk_strain() == Real(0), fn, "bulk_strain", c.bulk_strain(),
                            "0 for a contact built from constants (build it from materials)",
                            "without the specimen's E the bulk strain has no stress");
        }
        detail::check_fatigue_magnitudes(fn, c.friction(), b, "bulk_stress",
                                         c.bulk_stress() ? *c.bulk_stress() : b);
        const steady_cycle<Real> s = solve_steady_cycle(c.tau(), c.beta_over_f(), c.bulk_term());
        return cycle_fatigue<Real, Residual>(s, c.friction(), bulk_stress_over_p0<Real>{b}, mk(s));
    }

    Real in_contact(const char* fn, const Real& x) const {
        using std::abs;
        detail::require(detail::is_finite(x) && abs(x) <= a_, fn, "x", x,
                        "-a <= x <= a (m, pad-centred)", "the point must lie in the contact");
        return x / a_;
    }
    // x (any finite) and y >= 0 (m) of a point of the specimen as xi = x/a and yn = y/a: where
    // they overflow (a finite point far from a small contact) the far field, the value at the
    // largest finite coordinate, as the facade contact takes it; the surface points at the
    // edges are refused (singular), also those that round onto an edge in units of a
    Real field_point(const char* fn, const Real& x, const Real& y, Real& yn) const {
        using std::abs;
        detail::require_finite(fn, "x", x);
        detail::require(detail::is_finite(y) && y >= Real(0), fn, "y", y, "0 <= y < infinity (m)",
                        "the depth below the specimen surface");
        detail::require(y > Real(0) || abs(x) != a_, fn, "x", x,
                        "x != -a and x != a on the surface y = 0 (m)",
                        "the stresses are singular at the contact edges");
        const Real xi = far_field(x / a_);
        yn = far_field(y / a_);
        // (as contact: x/a is -+1 only for x = -+a, the quotient being correctly rounded)
        if (!(yn > Real(0) || abs(xi) != Real(1)))
            throw input_error(fn, "x", detail::format_value(x),
                              "x/a != -1 and x/a != 1 in this precision where y/a = 0 (m), a = " +
                                  detail::format_value(a_),
                              "the point is within the rounding of a contact edge, where the "
                              "surface stresses are singular");
        return xi;
    }
    static Real far_field(const Real& v) {
        const Real big = (std::numeric_limits<Real>::max)();
        if (detail::is_finite(v)) return v;
        return v > Real(0) ? big : -big;
    }
    // the edge distance (m) in units of a: epsilon <= d/a <= 1/4 (cycle_fatigue's range, here
    // refused under the facade's name)
    Real distance(const char* fn, const Real& d) const {
        detail::require(detail::is_finite(d) && d > Real(0) && d <= a_ / Real(4), fn,
                        "edge_distance", d, "0 < edge_distance <= a/4 (m)",
                        "the distance from the contact edges at which the log-singular surface "
                        "quantities are evaluated");
        const Real dn = d / a_;
        if (!(dn >= std::numeric_limits<Real>::epsilon()))
            throw input_error(
                fn, "edge_distance", detail::format_value(d),
                "a epsilon = " + detail::format_value(a_ * std::numeric_limits<Real>::epsilon()) +
                    " <= edge_distance <= a/4 (m)",
                "below a epsilon the scan's ends a (1 -+ d/a) round towards the "
                "edges");
        return dn;
    }
    const elastic_specimen<Real>& elastic(const char* fn) const {
        if (!specimen_) {
            throw input_error(fn, "specimen", "(none)", "a contact built from materials",
                              "Hooke's law needs the specimen's E and nu (from_constants has "
                              "neither)");
        }
        return *specimen_;
    }
    stress_state<Real> scaled(const stress_state<Real>& s) const {
        return {p0_ * s.xx, p0_ * s.yy, p0_ * s.xy};
    }
    surface_peak<Real> peak_si(const surface_peak<Real>& p, const Real& unit) const {
        return {unit * p.value, a_ * p.position, p.at_edge_distance};
    }
    critical_plane<Real> plane_si(const critical_plane<Real>& p, const Real& unit) const {
        return {unit * p.value, p.angle, p0_ * p.normal_stress_max,
                strain_unit_ * p.strain_amplitude};
    }
    ruiz_values<Real> ruiz_si(const ruiz_values<Real>& r) const {
        const Real s = contact_.shear_unit(), g = contact_.slip_unit();
        return {p0_ * r.sigma,           s * r.shear,          g * r.slip_range,
                p0_ * s * r.sigma_shear, s * g * r.shear_slip, p0_ * s * g * r.sigma_shear_slip};
    }

    contact<Real> contact_;
    cycle_fatigue<Real, Residual> fatigue_;
    Real a_, p0_;
    Real k_unit_{}, energy_unit_{}, strain_unit_{};
    std::optional<elastic_specimen<Real>> specimen_;
};

}  // namespace fretting

#endif
