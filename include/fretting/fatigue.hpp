// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
//
// Fatigue over the fretting cycle (docs/fatigue.md): the specimen's stresses at the extremes of
// the zero-mean cycle +-Q0 (cycle.hpp), their mean and range, the surface stress sigma_xx and its
// edge singularity, K_I and K_II of an edge crack at both extremes with Delta K_I and crack
// closure, and the damage parameters of Ruiz, Smith-Watson-Topper and Fatemi-Socie.
//
// The tractions over the cycle (docs/fatigue.md, section 2). With q~ the shear of the increment
// problem (steady_cycle::increment(): the paper's solution at tau0, beta/f -> 0, bulk term S) and
// q_1 the traction after the first unloading:
//   first_max  (+Q0, end of the proportional first loading): the paper's solution at
//              (tau0, beta/f, S), bulk stress +b;
//   first_min  (-Q0, end of the first unloading) = steady_min: q_1 = -q~ + q_m, bulk -b;
//   steady_max (+Q0 of every later cycle): q_1 + 2 q~ = q~ + q_m, bulk +b.
// q_m = q_1 + q~ is the residual traction locked in by the first unloading: zero outside the
// steady stick zone, and identically zero when beta/f = 0 or tau0 = 1 (then the first loading
// already has the steady slip zones, and everything here is closed form). For beta/f != 0 it
// comes from the numerical route (fretting/gsl/fatigue.hpp, gsl::route_residual); this header
// takes it as a template parameter `Residual` (zero_residual by default, which refuses
// beta/f != 0). The RANGE of every linear quantity (stress, K) over the steady cycle does not
// depend on q_m: it is closed form for every beta/f.
//
// Units (normalised, a = 1): stresses in p0, the pad's shear q in f p0, slip in A f p0 a, K in
// p0 sqrt(a), strains in p0/E (E the specimen's Young's modulus), SWT in p0^2/E, Fatemi-Socie in
// p0/E. Signs as in specimen_stress.hpp: q is the traction on the pad, the specimen receives -q
// and +p, tension positive, xi pad-centred, y the depth. For Q > 0 the specimen's tensile edge at
// +Q0 is the trailing edge xi = +1; at -Q0 it is the leading edge.
//
// The edge singularity. The shear jumps from +-f p0 to 0 at the contact edges, so the surface
// sigma_xx is logarithmically singular there (and the pressure jumps by p0):
//   sigma_xx(edge -+ d) = c ln(1/d) + C_inside/outside + O(d),   c = +-2 f/pi
// (edge_stress_xx: c and both C exactly). Every maximum along the surface is taken at least a
// stated distance d from the edges and says when it sits on that boundary (at_edge_distance):
// there it grows like c ln(1/d), never a silent infinity.
#ifndef FRETTING_FATIGUE_HPP
#define FRETTING_FATIGUE_HPP

#include <fretting/constants.hpp>
#include <fretting/crack.hpp>
#include <fretting/cycle.hpp>
#include <fretting/detail/functions.hpp>
#include <fretting/detail/type_traits.hpp>
#include <fretting/edge.hpp>
#include <fretting/error.hpp>
#include <fretting/materials.hpp>
#include <fretting/shear.hpp>
#include <fretting/slip.hpp>
#include <fretting/specimen_stress.hpp>
#include <fretting/stick_zone.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>

namespace fretting {

/// The turning points of the cycle +-Q0 at which the fatigue quantities are evaluated.
enum class cycle_state {
    first_max,   ///< +Q0 at the end of the proportional first loading (the paper's solution)
    first_min,   ///< -Q0 at the end of the first unloading (equal to steady_min)
    steady_max,  ///< +Q0 of the steady cycle (every cycle after the first unloading)
    steady_min   ///< -Q0 of the steady cycle
};

/// What a half-cycle did (normalised): the points that did not slip during it, the signed
/// edge-slip increments (A f p0 a) and the energy it dissipated (A (f p0)^2 a^2).
template <class Real = double>
struct cycle_half {
    Real lower;                  ///< pad-centred lower end of the points that did not slip
    Real upper;                  ///< pad-centred upper end of the points that did not slip
    edge_slips<Real> edge_slip;  ///< g(end) - g(start) at the edges
    Real energy;                 ///< dissipated per unit length of contact
};

/// The specimen's Poisson's ratio and the plane state for Hooke's law (strains in units of
/// p0/E in the normalised functions; E, nu of the specimen, not the pad).
template <class Real = double>
struct elastic_specimen {
    Real nu;                                        ///< Poisson's ratio of the specimen
    plane_state state = plane_state::plane_strain;  ///< plane strain or plane stress
};

/// The material constants of the Fatemi-Socie parameter: k (dimensionless, often 0.5 to 1) and
/// the yield stress sigma_y (in p0 in the normalised functions, Pa in contact_cycle).
template <class Real = double>
struct fatemi_socie_constants {
    Real k;             ///< the normal-stress sensitivity k (dimensionless)
    Real yield_stress;  ///< sigma_y (p0 normalised, Pa in contact_cycle)
};

/// sigma_xx on the surface next to a contact edge, at the distance d (units of a; ln(a/d) in SI):
///   sigma_xx(edge - d) = log_coefficient ln(1/d) + inside,   (inside the contact)
///   sigma_xx(edge + d) = log_coefficient ln(1/d) + outside,  (outside it; leading edge: mirrored)
/// with an error O(d). outside - inside is the pressure jump (p0 at an extreme, 0 in a range).
template <class Real = double>
struct edge_asymptote {
    Real log_coefficient;  ///< the coefficient of ln(1/d)
    Real inside;           ///< the constant term inside the contact
    Real outside;          ///< the constant term outside the contact
};

/// The largest value of a quantity along the surface, the place, and whether the place is the
/// stated distance d from a contact edge (where the quantity is log-singular: the value grows
/// like its coefficient times ln(1/d) as d shrinks).
template <class Real = double>
struct surface_peak {
    Real value;             ///< the largest value
    Real position;          ///< xi (normalised functions) or x in m (contact_cycle)
    bool at_edge_distance;  ///< the maximum lies at distance d from an edge (singular there)
};

/// A critical plane: the damage parameter maximised over planes perpendicular to the plane of
/// the model (normal n = (cos theta, sin theta), theta from the surface direction x towards the
/// depth y, in [0, pi)).
template <class Real = double>
struct critical_plane {
    Real value;              ///< SWT (p0^2/E) or Fatemi-Socie (p0/E) on the plane
    Real angle;              ///< theta of the plane's normal, radians in [0, pi)
    Real normal_stress_max;  ///< the larger normal stress of the two extremes on it (p0)
    Real strain_amplitude;   ///< Delta eps_n / 2 (SWT) or Delta gamma / 2 (Fatemi-Socie), p0/E
};

/// A critical plane at a point of the surface (the surface maximum of SWT).
template <class Real = double>
struct surface_critical_plane {
    critical_plane<Real> plane;  ///< the critical plane at the place of the maximum
    Real position;               ///< xi (normalised) or x in m (contact_cycle)
    bool at_edge_distance;       ///< as in surface_peak
};

/// The Ruiz parameters at a point of the contact (Ruiz, Boddington & Chen 1984; docs/fatigue.md):
/// with sigma+ = max(0, the larger surface sigma_xx of the two steady extremes), q_peak the
/// larger |q| of the two and delta the local cyclic slip range (peak to peak):
///   sigma_shear = sigma+ q_peak,  shear_slip = q_peak delta (frictional work, Ruiz's wear
///   parameter),  sigma_shear_slip = sigma+ q_peak delta (Ruiz's fretting-fatigue parameter).
/// Normalised: sigma in p0, q in f p0, delta in A f p0 a.
template <class Real = double>
struct ruiz_values {
    Real sigma;             ///< sigma+
    Real shear;             ///< q_peak
    Real slip_range;        ///< delta, the local cyclic slip range
    Real sigma_shear;       ///< sigma+ q_peak
    Real shear_slip;        ///< q_peak delta
    Real sigma_shear_slip;  ///< sigma+ q_peak delta
};

/// The maxima of the three Ruiz products along the contact (edge neighbourhoods of width d
/// excluded: sigma+ is log-singular at the edges, and with it two of the products).
template <class Real = double>
struct ruiz_maxima {
    surface_peak<Real> sigma_shear;       ///< the maximum of sigma+ q_peak
    surface_peak<Real> shear_slip;        ///< the maximum of q_peak delta
    surface_peak<Real> sigma_shear_slip;  ///< the maximum of sigma+ q_peak delta
};

/// K at one state with the estimated error of each value: the crack solver (crack.hpp) converges
/// like N^-2; the value is the Richardson extrapolation of the N- and N/2-point rules, the error
/// its difference from the extrapolation of the N/2- and N/4-point rules (docs/fatigue.md: about
/// 3 x the actual error of the value).
template <class Real = double>
struct sif_estimate {
    Real K_I;         ///< mode I stress intensity factor
    Real K_II;        ///< mode II stress intensity factor
    Real K_I_error;   ///< estimated error of K_I
    Real K_II_error;  ///< estimated error of K_II
    /// K_I < 0: the open-crack solution would make the faces overlap, i.e. the crack is closed
    /// (wholly or near the mouth) at this state.
    bool closed() const { return K_I < Real(0); }
};

/// An edge crack over the cycle: K at the three distinct states, the extremes over the whole
/// steady cycle and the ranges. Normalised: depth c/a, K in p0 sqrt(a); contact_cycle: m and
/// Pa sqrt(m).
template <class Real = double>
struct cycle_crack {
    Real depth;                     ///< the crack depth c (c/a or m)
    contact_edge edge;              ///< the edge the crack starts from
    sif_estimate<Real> first_max;   ///< end of the first loading
    sif_estimate<Real> steady_max;  ///< +Q0 of the steady cycle
    sif_estimate<Real> steady_min;  ///< -Q0 of the steady cycle (= end of the first unloading)
    /// The highest K_I and the highest K_II over the whole steady cycle (each at its own
    /// instant; equal to the turning points' when turning_points_extreme).
    sif_estimate<Real> cycle_max;
    /// The lowest K_I and K_II over the whole steady cycle.
    sif_estimate<Real> cycle_min;
    /// max(K_I, 0) over the cycle minus min over the cycle of max(K_I, 0): the range of the
    /// opening, a closed crack counting as K_I = 0.
    Real delta_K_I;
    Real delta_K_I_error;  ///< estimated error of delta_K_I
    /// K_II highest minus lowest over the cycle, of the open-crack solution (friction between
    /// closed faces is not modelled).
    Real delta_K_II;
    Real delta_K_II_error;  ///< estimated error of delta_K_II
    /// K_I(steady_max) - K_I(steady_min), the range if the crack stayed open and K_I varied
    /// monotonically between the turning points (closed form: independent of the residual).
    Real open_delta_K_I;
    /// K_I and K_II vary monotonically along both branches (checked on 48 samples per branch):
    /// the turning points are the extremes.
    bool turning_points_extreme;
    /// The crack is closed at some instant of the steady cycle (K_I < 0 there).
    bool closes() const { return cycle_min.K_I < Real(0); }
};

/// The lowest and highest value of a quantity over the whole steady cycle.
template <class Real = double>
struct cycle_range {
    Real min;  ///< the lowest value
    Real max;  ///< the highest value
};

/// The three crack rules behind every cycle_crack: N, N/2 and N/4 points (N a multiple of 4,
/// N >= 64). Build once (make_cycle_crack_rules), use for every depth.
template <std::size_t N, class Real = double>
struct cycle_crack_rules {
    static_assert(N % 4 == 0 && N >= 64,
                  "fretting::cycle_crack_rules: N a multiple of 4, N >= 64 (the coarsest rule, "
                  "N/4, needs 16 points)");
    edge_crack_rule<N, Real> fine;        ///< N points
    edge_crack_rule<N / 2, Real> middle;  ///< N/2 points
    edge_crack_rule<N / 4, Real> coarse;  ///< N/4 points
};

/// Builds the three rules (three dense solves; N^2 Reals on the stack while building).
template <std::size_t N, class Real = double>
cycle_crack_rules<N, Real> make_cycle_crack_rules() {
    return {make_edge_crack_rule<N, Real>(), make_edge_crack_rule<N / 2, Real>(),
            make_edge_crack_rule<N / 4, Real>()};
}

/// The residual traction of a cycle with beta/f = 0 (or tau0 = 1): identically zero, and the
/// first unloading is a steady half-cycle. Refuses any other cycle (input_error naming
/// beta_over_f): there the first unloading locks a residual traction into the stick zone, which
/// only the numerical route gives (fretting::gsl::route_residual, <fretting/gsl/fatigue.hpp>).
///
/// The interface of a Residual (what cycle_fatigue calls), normalised: q_m in f p0, stresses in
/// f p0 of the specimen under -q_m, K in f p0 sqrt(a).
template <class Real = double>
class zero_residual {
public:
    /// The zero residual of the cycle c (refused unless beta/f = 0 or tau0 = 1).
    explicit zero_residual(const steady_cycle<Real>& c)
        : tau0_(c.tau0()), beta_over_f_(c.beta_over_f()), bulk_term_(c.bulk_term()) {
        detail::require(c.beta_over_f() == Real(0) || c.tau0() == Real(1),
                        "fretting::zero_residual", "beta_over_f", c.beta_over_f(),
                        "0 (or tau0 = 1, full slip)",
                        "with beta/f != 0 the first unloading locks a residual traction into the "
                        "stick zone that only the numerical route gives: use "
                        "fretting::gsl::route_residual (<fretting/gsl/fatigue.hpp>)");
        const edge_slips<Real> r = cyclic_edge_slip_range(c);
        first_ = {c.lower(), c.upper(), {-r.leading, -r.trailing}, cycle_energy(c) / Real(2)};
    }
    /// The cycle's load amplitude tau0 = Q0/(f P).
    Real tau0() const { return tau0_; }
    /// The cycle's beta/f (0 unless tau0 = 1).
    Real beta_over_f() const { return beta_over_f_; }
    /// The cycle's bulk term S.
    Real bulk_term() const { return bulk_term_; }
    /// q_m(xi) in f p0.
    Real shear(const Real&) const { return Real(0); }
    /// Stress of the specimen under -q_m, per f p0, at (xi, y >= 0) (any xi on the surface).
    stress_state<Real> stress(const Real&, const Real&) const {
        return {Real(0), Real(0), Real(0)};
    }
    /// K/(f p0 sqrt(a)) of -q_m for an edge crack of depth c at the edge.
    template <std::size_t M>
    stress_intensity<Real> crack_sif(const edge_crack_rule<M, Real>&, contact_edge,
                                     const Real&) const {
        return {Real(0), Real(0)};
    }
    /// The first unloading: here a steady half-cycle.
    cycle_half<Real> first_unloading() const { return first_; }

private:
    Real tau0_, beta_over_f_, bulk_term_;
    cycle_half<Real> first_{};
};

namespace detail {

/// sigma_xx/(f p0) on the surface near the edge `edge` from the specimen's share -q of the shear
/// of a solved stick zone: log_coefficient ln(1/d) + regular (the same regular part on both sides
/// of the edge). Exact: the uniform part's (2/pi) ln|(x+1)/(x-1)| contributes +-(2/pi) ln 2, the
/// stick-zone reduction its value at the edge (finite, the reduction vanishes near the edges).
///
/// The reduction at an edge in closed form (docs/fatigue.md, "The edge singularity"): at the
/// trailing edge of the positive problem 1/zeta = alpha/x+ = r2, at the leading one -r1, so
///   trailing: regular = (2/pi) [ln 2 - 2 ln(1 + r1 r2) + 2 ln(1 - r2^2)],
///   leading:  regular = -(2/pi) [ln 2 - 2 ln(1 + r1 r2) + 2 ln(1 - r1^2)],
/// with 1 - r^2 = (1 - r)(1 + r) and 1 - r formed without cancellation (stress_zone_of): near
/// complete stick r -> 1 and alpha rounds to 1 for |tau| below sqrt(eps), where the reduction
/// evaluated at the rounded zone was infinite. On the validity limit in the working precision
/// (the zone touches the near edge, where the shear no longer jumps) the near regular part is
/// -+infinity.
template <class Real>
void zone_edge_xx(const stick_zone<Real>& s, contact_edge edge, Real& coefficient, Real& regular) {
    using std::log;
    using std::log1p;
    const stress_zone<Real> z = stress_zone_of(s);
    const Real xp = z.sign * edge_position<Real>(edge);  // the edge in the positive problem
    const Real two_over_pi = Real(2) / numbers::pi<Real>();
    const Real side = xp > Real(0) ? Real(1) : Real(-1);
    coefficient = side * two_over_pi;
    regular = side * two_over_pi * log(Real(2));
    if (!(z.alpha > Real(0))) return;  // full slip: the uniform shear alone
    const Real one(1);
    // 1 - r^2 of this edge's r: r2 at the trailing edge, r1 at the leading one
    const Real one_minus_rr =
        xp > Real(0) ? z.one_minus_r2 * (one + z.r2) : z.one_minus_r1 * (one + z.r1);
    regular += side * two_over_pi * Real(2) * (log(one_minus_rr) - log1p(z.r1 * z.r2));
}

/// sigma/(f p0) of the specimen under -q of the stick zone s at the surface point xi at the
/// instant its end reaches xi (the slip onset there): the uniform part at xi, the stick-zone
/// reduction at the zone's own end, W = +-1 exactly (sqrt(W - 1) sqrt(W + 1) = 0). The surface
/// stress varies like sqrt|xi - end| across the end, so that a rounding error of the end's
/// position (order eps) would cost order sqrt(eps) at xi itself; at the end it is smooth in the
/// zone's parameters, so that the error of the onset instant costs order eps.
template <class Real>
stress_state<Real> shear_stress_at_zone_end(const stick_zone<Real>& s, const Real& xi) {
    const stress_zone<Real> z = stress_zone_of(s);
    const Real xp = z.sign * xi;  // positive problem
    const cplx<Real> w{xp, Real(0)}, zero{Real(0), Real(0)};
    cplx<Real> L{}, yL2{};
    uniform_strip(w, L, yL2);
    stress_state<Real> st = flamant_combine(L, yL2, zero, zero);
    if (z.alpha > Real(0)) {
        stress_zone<Real> end = z;
        end.eps_pos = Real(0);  // centred: the end is at xs = +-alpha exactly
        // the distances from the ends formed from these gaps are 0 exactly there
        end.gap_lower = Real(1) - z.alpha;
        end.gap_upper = Real(1) - z.alpha;
        const Real xs = xp + z.eps_pos > Real(0) ? z.alpha : -z.alpha;
        const stress_state<Real> r = stick_reduction_stress(end, xs, Real(0));
        st.xx += r.xx;
        st.yy += r.yy;
        st.xy += r.xy;
    }
    return {-st.xx, -st.yy, -z.sign * st.xy};  // as shear_stress
}

/// Golden-section search for the maximum of fn on [a, b] (fn continuous, one maximum in the
/// bracket); returns the best abscissa found (its value in best_value).
template <class Real, class F>
Real golden_maximum(F&& fn, Real a, Real b, Real& best_value) {
    using std::abs;
    using std::pow;
    using std::sqrt;
    const Real g = (sqrt(Real(5)) - Real(1)) / Real(2);
    const Real tol = pow(std::numeric_limits<Real>::epsilon(), Real(3) / Real(5));
    Real c = b - g * (b - a), d = a + g * (b - a);
    Real fc = fn(c), fd = fn(d);
    for (int it = 0; it < 200 && (b - a) > tol * (Real(1) + abs(c)); ++it) {
        if (fc >= fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = fn(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = fn(d);
        }
    }
    if (fc >= fd) {
        best_value = fc;
        return c;
    }
    best_value = fd;
    return d;
}

/// Samples of an interval of the surface: uniform, plus geometric towards the ends that lie at
/// the distance d from a contact edge (where a log singularity lives), plus the given interior
/// breakpoints (stick-zone ends); sorted. Returns the number of samples.
constexpr std::size_t surface_samples = 96 + 2 * 40 + 8;

template <class Real>
std::size_t surface_grid(std::array<Real, surface_samples>& x, const Real& lo, const Real& hi,
                         bool lo_edge, bool hi_edge, const Real& d, const Real* breaks,
                         std::size_t nbreaks) {
    using std::exp;
    using std::log;
    std::size_t n = 0;
    const std::size_t nu = 96, ng = 40;
    // (the last one hi itself: the rounded lo + (hi - lo) i/(nu - 1) can pass hi, onto an edge
    // when d is a few ulps of 1)
    for (std::size_t i = 0; i + 1 < nu; ++i) {
        const Real v =
            lo + (hi - lo) * (Real(static_cast<long>(i)) / Real(static_cast<long>(nu - 1)));
        x[n++] = v < hi ? v : hi;
    }
    x[n++] = hi;
    const Real span = hi - lo + d;  // distance from the edge to the far end
    const Real lr = log(span / d);
    for (int side = 0; side < 2; ++side) {
        if (!(side == 0 ? lo_edge : hi_edge)) continue;
        for (std::size_t i = 1; i < ng; ++i) {
            const Real dist =
                d * exp(lr * Real(static_cast<long>(i)) / Real(static_cast<long>(ng)));
            const Real v = side == 0 ? lo + (dist - d) : hi - (dist - d);
            if (v > lo && v < hi) x[n++] = v;
        }
    }
    for (std::size_t i = 0; i < nbreaks && n < x.size(); ++i)
        if (breaks[i] > lo && breaks[i] < hi) x[n++] = breaks[i];
    std::sort(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n));
    return n;
}

/// Maxima of the K components of fn (x -> std::array<Real, K>) over the union of up to three
/// intervals of the surface [lo_k, hi_k]: one evaluation of fn per sample for all components,
/// then a golden-section refinement of each component around its best sample. Each end that
/// is the distance d from a contact edge is flagged.
template <std::size_t K, class Real, class F>
std::array<surface_peak<Real>, K> surface_maxima(F&& fn, const std::array<Real, 3>& lo,
                                                 const std::array<Real, 3>& hi,
                                                 const std::array<bool, 3>& lo_edge,
                                                 const std::array<bool, 3>& hi_edge,
                                                 std::size_t intervals, const Real& d,
                                                 const Real* breaks, std::size_t nbreaks) {
    std::array<surface_peak<Real>, K> best{};
    for (surface_peak<Real>& b : best) b = {-std::numeric_limits<Real>::infinity(), Real(0), false};
    std::array<Real, surface_samples> x{};
    std::array<std::array<Real, K>, surface_samples> v{};
    for (std::size_t k = 0; k < intervals; ++k) {
        const std::size_t n =
            surface_grid(x, lo[k], hi[k], lo_edge[k], hi_edge[k], d, breaks, nbreaks);
        for (std::size_t i = 0; i < n; ++i) v[i] = fn(x[i]);
        for (std::size_t m = 0; m < K; ++m) {
            std::size_t imax = 0;
            for (std::size_t i = 1; i < n; ++i)
                if (v[i][m] > v[imax][m]) imax = i;
            Real value = v[imax][m], where = x[imax];
            const bool edge = (imax == 0 && lo_edge[k]) || (imax + 1 == n && hi_edge[k]);
            if (imax > 0 && imax + 1 < n) {  // refine inside (x[imax - 1], x[imax + 1])
                Real refined_value(0);
                const Real r = golden_maximum([&](const Real& t) { return fn(t)[m]; }, x[imax - 1],
                                              x[imax + 1], refined_value);
                if (refined_value > value) {
                    value = refined_value;
                    where = r;
                }
            }
            if (value > best[m].value) best[m] = {value, where, edge};
        }
    }
    return best;
}

/// The steady cycle at a point, sampled: the value at steady_min (`base`, a stress in p0 or a
/// strain in p0/E) and the increment I(tt) of a steady half-cycle at the half-increments
/// tt[0] = 0 < ... < tt[n - 1] = tau0 (I(0) = 0, I(tau0) = (sigma(steady_max) -
/// sigma(steady_min))/2): path_samples uniform intervals plus, for a point that starts to slip
/// during the half-cycle, that instant, tt[onset] (on the surface the stress history has a cusp
/// there, I(tt) - I(onset) ~ sqrt|tt - tt[onset]| on both sides: an extreme there is evaluated
/// at the instant, not searched for). The cycle is base + 2 I(tt) on the loading branch and
/// base + 2 I(tau0) - 2 I(tt) on the unloading one.
constexpr std::size_t path_samples = 48;
constexpr std::size_t path_size = path_samples + 2;

template <class Real>
struct cycle_path {
    Real tau0;
    stress_state<Real> base;
    std::size_t n;
    std::array<Real, path_size> tt;
    std::array<stress_state<Real>, path_size> inc;
    std::size_t onset;  ///< the sample index of the slip onset, or path_size (none inside)
};

/// The half-increments of a path: uniform, and the onset instant if it lies strictly inside
/// (0, tau0); returns the number of samples, the onset's sample index in onset_index
/// (path_size if none).
template <class Real>
std::size_t path_points(const Real& tau0, const Real& onset, std::array<Real, path_size>& tt,
                        std::size_t& onset_index) {
    std::size_t n = 0;
    onset_index = path_size;
    const Real h = tau0 / Real(static_cast<long>(path_samples));
    for (std::size_t k = 0; k <= path_samples; ++k) {
        const Real t = k == path_samples ? tau0 : h * Real(static_cast<long>(k));
        if (n > 0 && onset > tt[n - 1] && onset < t) {
            onset_index = n;
            tt[n++] = onset;
        } else if (k > 0 && k < path_samples && onset == t) {
            onset_index = n;  // on a uniform sample
        }
        tt[n++] = t;
    }
    return n;
}

/// Extremes of g(tt) = l(I(tt)) over tt in [0, tau0] (m <= 0 <= M since g(0) = 0), g(tau0) = e,
/// and the sample indices and half-increments of the extremes.
template <class Real>
struct path_extremes {
    Real m, M, e;
    std::size_t km, kM;  ///< sample indices of the extremes
    Real tm, tM;         ///< their half-increments tt (refined by refine_path)
};

template <class Real, class L>
path_extremes<Real> sample_path(const cycle_path<Real>& p, L&& l) {
    path_extremes<Real> r{Real(0), Real(0), Real(0), 0, 0, Real(0), Real(0)};
    for (std::size_t k = 1; k < p.n; ++k) {
        const Real g = l(p.inc[k]);
        if (g < r.m) {
            r.m = g;
            r.km = k;
        }
        if (g > r.M) {
            r.M = g;
            r.kM = k;
        }
        if (k + 1 == p.n) r.e = g;
    }
    r.tm = p.tt[r.km];
    r.tM = p.tt[r.kM];
    return r;
}

/// Refines the sampled extremes whose sample is interior by golden-section search in tt on the
/// two neighbouring intervals (inc(tt) gives I(tt)). The search stays on the smooth pieces of
/// the history: at the onset sample (a cusp) each neighbouring interval is searched on its own,
/// and the sample's value, exact at the cusp, stands unless a search beats it.
template <class Real, class Inc, class L>
void refine_path(const cycle_path<Real>& p, Inc&& inc, L&& l, path_extremes<Real>& r) {
    // the largest of sign * l(inc(tt)) around the sample k, into (best, at)
    auto refine = [&](std::size_t k, const Real& sign, Real& best, Real& at) {
        if (!(k > 0 && k + 1 < p.n)) return;
        auto g = [&](const Real& u) { return sign * l(inc(u)); };
        auto piece = [&](const Real& a, const Real& b) {
            Real v(0);
            const Real t = golden_maximum(g, a, b, v);
            if (v > sign * best) {
                best = sign * v;
                at = t;
            }
        };
        if (k == p.onset) {
            piece(p.tt[k - 1], p.tt[k]);
            piece(p.tt[k], p.tt[k + 1]);
        } else {
            piece(p.tt[k - 1], p.tt[k + 1]);
        }
    };
    refine(r.kM, Real(1), r.M, r.tM);
    refine(r.km, -Real(1), r.m, r.tm);
}

/// Lowest and highest value over the steady cycle of a linear functional whose value at
/// steady_min is L0 and whose increment has the extremes r:
///   highest = L0 + 2 max(M, e - m),   lowest = L0 + 2 min(m, e - M).
template <class Real>
void over_cycle(const Real& L0, const path_extremes<Real>& r, Real& lowest, Real& highest) {
    const Real two(2);
    highest = L0 + two * (std::max)(r.M, r.e - r.m);
    lowest = L0 + two * (std::min)(r.m, r.e - r.M);
}

/// Strains (tensor components, units p0/E) of a stress (p0) by Hooke's law of the specimen.
template <class Real>
stress_state<Real> hooke_strain(const stress_state<Real>& s, const elastic_specimen<Real>& m) {
    const Real one(1);
    if (m.state == plane_state::plane_strain) {
        const Real a = (one - m.nu) * (one + m.nu), b = m.nu * (one + m.nu);
        return {a * s.xx - b * s.yy, a * s.yy - b * s.xx, (one + m.nu) * s.xy};
    }
    return {s.xx - m.nu * s.yy, s.yy - m.nu * s.xx, (one + m.nu) * s.xy};
}

/// Normal component of a symmetric tensor on the plane with normal (c, s).
template <class Real>
Real normal_component(const stress_state<Real>& t, const Real& c, const Real& s) {
    return t.xx * c * c + t.yy * s * s + Real(2) * t.xy * c * s;
}
/// Shear component (tensor) on the plane with normal (c, s), along the tangent (-s, c).
template <class Real>
Real shear_component(const stress_state<Real>& t, const Real& c, const Real& s) {
    return (t.yy - t.xx) * c * s + t.xy * (c * c - s * s);
}

/// Which damage parameter a critical-plane search maximises.
enum class plane_parameter { swt, fatemi_socie };

/// The parameter on the plane with normal angle theta over the steady cycle, from the sampled
/// stress path ps and strain path pe; with refine, the extremes in tt are refined through
/// inc(tt) (the stress increment) and the Hooke law m.
///   SWT = max(0, sigma_n,max) (eps_n,max - eps_n,min)/2,
///   FS  = (gamma_max - gamma_min)/2 (1 + k sigma_n,max / sigma_y),  gamma = 2 eps_nt.
template <class Real, class Inc>
critical_plane<Real> plane_value(plane_parameter kind, const cycle_path<Real>& ps,
                                 const cycle_path<Real>& pe, const fatemi_socie_constants<Real>& k,
                                 const elastic_specimen<Real>& m, Inc&& inc, bool refine,
                                 const Real& theta) {
    using std::cos;
    using std::sin;
    const Real c = cos(theta), s = sin(theta);
    auto sn = [&](const stress_state<Real>& t) { return normal_component(t, c, s); };
    auto en = [&](const stress_state<Real>& t) {
        return kind == plane_parameter::swt ? normal_component(t, c, s) : shear_component(t, c, s);
    };
    path_extremes<Real> rs = sample_path(ps, sn), re = sample_path(pe, en);
    if (refine) {
        refine_path(ps, inc, sn, rs);
        refine_path(
            pe, [&](const Real& t) { return hooke_strain(inc(t), m); }, en, re);
    }
    Real slo(0), shi(0), elo(0), ehi(0);
    over_cycle(sn(ps.base), rs, slo, shi);
    over_cycle(en(pe.base), re, elo, ehi);
    if (kind == plane_parameter::swt) {
        const Real amp = (ehi - elo) / Real(2);
        return {(shi > Real(0) ? shi : Real(0)) * amp, theta, shi, amp};
    }
    const Real amp = ehi - elo;  // (Delta gamma)/2 = Delta eps_nt
    // k sigma_n,max / sigma_y in the order that does not overflow where the quotient is finite
    const Real ratio = k.k * (shi / k.yield_stress);
    const Real term = is_finite(ratio) ? ratio : (k.k / k.yield_stress) * shi;
    return {amp * (Real(1) + term), theta, shi, amp};
}

/// Maximum over theta in [0, pi) of on(theta, refine): 180 samples of the sampled-path value,
/// golden-section refinement around the best one (its neighbours bracket it; the parameter is
/// continuous and periodic in theta), then the value with the refined path at that plane.
template <class Real, class F>
critical_plane<Real> plane_maximum(F&& on) {
    const Real pi = numbers::pi<Real>();
    constexpr int n = 180;
    int best = 0;
    Real top = on(Real(0), false).value;
    for (int i = 1; i < n; ++i) {
        const Real v = on(pi * Real(i) / Real(n), false).value;
        if (v > top) {
            top = v;
            best = i;
        }
    }
    const Real h = pi / Real(n);
    const Real theta0 = pi * Real(best) / Real(n);
    Real v(0);
    Real t = golden_maximum([&](const Real& th) { return on(th, false).value; }, theta0 - h,
                            theta0 + h, v);
    if (!(v > top)) t = theta0;
    while (t < Real(0)) t += pi;
    while (t >= pi) t -= pi;
    return on(t, true);
}

/// The edge distance d of the surface scans: eps <= d <= 1/4 (eps the machine epsilon of the
/// type). Below eps the scan's ends 1 -+ d would round towards the edges themselves (float
/// d = 6.9e-38: -1 + d = -1, the singular point), and no end would lie at the distance asked.
template <class Real>
void check_edge_distance(const char* fn, const Real& d) {
    const Real e = std::numeric_limits<Real>::epsilon();
    if (is_finite(d) && d >= e && d <= Real(1) / Real(4)) return;
    throw input_error(fn, "edge_distance", format_value(d),
                      "epsilon = " + format_value(e) + " <= edge_distance <= 0.25",
                      "the distance from the contact edges (units of a) at which the log-singular "
                      "surface quantities are evaluated; below the machine epsilon 1 -+ "
                      "edge_distance rounds towards the edges");
}

}  // namespace detail

namespace detail {
/// The bound of cycle_fatigue on f and |b| = |bulk stress|/p0: sqrt(max)/1e4 of the type
/// (1.3e150 in double, 1.8e15 in float, 1.1e2462 in long double). The stresses are linear in f
/// and b, the Ruiz products and SWT quadratic: below it every member is finite. The refusal
/// names `bulk_name` with `bulk_value` (the facade's bulk stress in Pa).
template <class Real>
void check_fatigue_magnitudes(const char* fn, const Real& f, const Real& b, const char* bulk_name,
                              const Real& bulk_value) {
    using std::abs;
    using std::sqrt;
    const Real big = sqrt(std::numeric_limits<Real>::max()) / Real(1e4);
    if (f <= big && abs(b) <= big) return;
    const std::string bound = " <= sqrt(max)/1e4 = " + format_value(big) + " in this precision";
    const char* meaning =
        "the Ruiz and SWT parameters multiply two stresses of order f p0 + |bulk stress|: beyond "
        "this they would overflow";
    if (!(f <= big)) throw_input_error(fn, "f", f, ("f" + bound).c_str(), meaning);
    throw_input_error(fn, bulk_name, bulk_value, ("|bulk stress|/p0" + bound).c_str(), meaning);
}
}  // namespace detail

/// The fatigue quantities of a zero-mean cycle +-Q0 (normalised units; header comment).
/// Built from the steady cycle (solve_steady_cycle: the closed-form regime, tau0 >= pi |S|/2),
/// the friction coefficient f and the specimen's in-phase bulk stress amplitude b p0 (+b at +Q0,
/// -b at -Q0; pass the matching bulk term S = eps2/(f p0 A) to solve_steady_cycle). The
/// Residual supplies the locked-in traction q_m (zero_residual: beta/f = 0 or tau0 = 1 only;
/// fretting::gsl::route_residual for any beta/f). A small copyable value; its const members are
/// safe to call concurrently when the Residual's are.
template <class Real = double, class Residual = zero_residual<Real>>
class cycle_fatigue {
public:
    /// With the residual built from the cycle (Residual(cycle)).
    cycle_fatigue(const steady_cycle<Real>& cycle, detail::identity_t<Real> f,
                  bulk_stress_over_p0<detail::identity_t<Real>> bulk_stress = {Real(0)})
        : cycle_fatigue(cycle, f, bulk_stress, Residual(cycle)) {}

    /// With a residual built for the same cycle (refused otherwise, input_error naming residual).
    cycle_fatigue(const steady_cycle<Real>& cycle, detail::identity_t<Real> f,
                  bulk_stress_over_p0<detail::identity_t<Real>> bulk_stress, Residual residual)
        : cycle_(cycle),
          first_(solve_stick_zone(cycle.tau0(), cycle.beta_over_f(), cycle.bulk_term())),
          f_(f),
          b_(bulk_stress.value),
          residual_(std::move(residual)) {
        constexpr const char* fn = "fretting::cycle_fatigue";
        detail::require(detail::is_finite(f) && f > Real(0), fn, "f", f, "0 < f < infinity",
                        "the coefficient of friction");
        detail::require_finite(fn, "bulk_stress", b_);
        detail::check_fatigue_magnitudes(fn, f, b_, "bulk_stress", b_);
        detail::require(residual_.tau0() == cycle.tau0() &&
                            residual_.beta_over_f() == cycle.beta_over_f() &&
                            residual_.bulk_term() == cycle.bulk_term(),
                        fn, "residual", residual_.tau0(),
                        "a residual built for this cycle (the same tau0, beta_over_f, bulk_term)");
    }

    // ---- the cycle ---------------------------------------------------------------------------
    /// The steady cycle (closed forms: cycle.hpp).
    const steady_cycle<Real>& cycle() const { return cycle_; }
    /// The paper's solution at +Q0 (tau0, beta/f, S): the end of the first loading.
    const stick_zone<Real>& first_loading() const { return first_; }
    /// The friction coefficient f.
    Real friction() const { return f_; }
    /// Bulk stress amplitude / p0 (+ at +Q0, - at -Q0).
    Real bulk_stress() const { return b_; }
    /// The residual traction of the first unloading (zero_residual or gsl::route_residual).
    const Residual& residual() const { return residual_; }
    /// The first unloading (+Q0 -> -Q0): its stick zone, signed edge-slip increments and energy.
    cycle_half<Real> first_unloading() const { return residual_.first_unloading(); }

    /// Shear q/(f p0) on the pad at a state, |xi| <= 1.
    Real shear(cycle_state state, detail::identity_t<Real> xi) const {
        constexpr const char* fn = "fretting::cycle_fatigue::shear";
        detail::check_pad_position(fn, xi);
        if (state == cycle_state::first_max) return fretting::shear(first_, xi);
        const Real q = fretting::shear(cycle_.increment(), xi);
        return (is_max(state) ? q : -q) + residual_.shear(xi);
    }
    /// Local cyclic slip range Delta g (peak to peak, A f p0 a), |xi| <= 1.
    Real slip_range(detail::identity_t<Real> xi) const {
        detail::check_pad_position("fretting::cycle_fatigue::slip_range", xi);
        return cyclic_slip_range(cycle_, xi);
    }

    // ---- stresses ----------------------------------------------------------------------------
    /// The specimen's stress (p0) at (xi, y), y >= 0 (on the surface |xi| != 1) at a state.
    stress_state<Real> stress(cycle_state state, detail::identity_t<Real> xi,
                              detail::identity_t<Real> y) const {
        constexpr const char* fn = "fretting::cycle_fatigue::stress";
        detail::check_point(fn, xi, y);
        return stress_at(state, xi, y, residual_.stress(xi, y));
    }
    /// Mean over the steady cycle, (sigma(steady_max) + sigma(steady_min))/2: the pressure's
    /// stress plus the residual's.
    stress_state<Real> stress_mean(detail::identity_t<Real> xi, detail::identity_t<Real> y) const {
        constexpr const char* fn = "fretting::cycle_fatigue::stress_mean";
        detail::check_point(fn, xi, y);
        const stress_state<Real> p = specimen_stress_pressure(xi, y);
        const stress_state<Real> r = residual_.stress(xi, y);
        return {p.xx + f_ * r.xx, p.yy + f_ * r.yy, p.xy + f_ * r.xy};
    }
    /// Range over the steady cycle, sigma(steady_max) - sigma(steady_min) = 2 (f sigma[q~] + b):
    /// closed form for every beta/f.
    stress_state<Real> stress_range(detail::identity_t<Real> xi, detail::identity_t<Real> y) const {
        constexpr const char* fn = "fretting::cycle_fatigue::stress_range";
        detail::check_point(fn, xi, y);
        const stress_state<Real> q = specimen_stress_shear(cycle_.increment(), xi, y);
        const Real two(2);
        return {two * (f_ * q.xx + b_), two * f_ * q.yy, two * f_ * q.xy};
    }
    /// Surface sigma_xx (p0) at a state, |xi| != 1 (any other xi: outside the contact too).
    Real surface_stress_xx(cycle_state state, detail::identity_t<Real> xi) const {
        constexpr const char* fn = "fretting::cycle_fatigue::surface_stress_xx";
        detail::check_point(fn, xi, Real(0));
        return stress_at(state, xi, Real(0), residual_.stress(xi, Real(0))).xx;
    }
    /// Range of the surface sigma_xx over the steady cycle (closed form), |xi| != 1.
    Real surface_stress_xx_range(detail::identity_t<Real> xi) const {
        return stress_range(xi, Real(0)).xx;
    }
    /// sigma_xx next to an edge at a state: the log coefficient and the regular parts inside and
    /// outside the contact, exactly (header comment).
    edge_asymptote<Real> edge_stress_xx(cycle_state state, contact_edge edge) const {
        Real c(0), r(0);
        shear_edge(state, edge, c, r);
        const Real xe = edge_position<Real>(edge);
        const Real inside = -Real(1) + f_ * (r + residual_.stress(xe, Real(0)).xx) + bulk(state);
        return {f_ * c, inside, inside + Real(1)};
    }
    /// The same for the range over the steady cycle (no pressure jump: inside = outside).
    edge_asymptote<Real> edge_stress_xx_range(contact_edge edge) const {
        Real c(0), r(0);
        detail::zone_edge_xx(cycle_.increment(), edge, c, r);
        const Real two(2);
        const Real reg = two * (f_ * r + b_);
        return {two * f_ * c, reg, reg};
    }
    /// The specimen's stress (p0) at the load tau = Q/(fP) in [-tau0, tau0] on a branch of the
    /// steady cycle (loading: from -Q0 to +Q0, unloading: from +Q0 to -Q0), the bulk stress
    /// following the load (b tau/tau0): sigma(steady_min) + 2 I(tt) on loading,
    /// sigma(steady_max) - 2 I(tt) on unloading, I(tt) = f sigma[q~(tt)] + b (tt/tau0) e_xx the
    /// increment at tt = |tau - tau_start|/2 (cycle.hpp, steady_shear_increment).
    stress_state<Real> stress_on_branch(cycle_branch branch, detail::identity_t<Real> tau,
                                        detail::identity_t<Real> xi,
                                        detail::identity_t<Real> y) const {
        constexpr const char* fn = "fretting::cycle_fatigue::stress_on_branch";
        const Real tt = detail::cycle_increment_tau(fn, cycle_, tau, branch);
        detail::check_point(fn, xi, y);
        const stress_state<Real> res = residual_.stress(xi, y);
        const bool loading = branch == cycle_branch::loading;
        const stress_state<Real> start =
            stress_at(loading ? cycle_state::steady_min : cycle_state::steady_max, xi, y, res);
        const stress_state<Real> i = increment_stress(tt, xi, y);
        const Real two = loading ? Real(2) : -Real(2);
        return {start.xx + two * i.xx, start.yy + two * i.yy, start.xy + two * i.xy};
    }
    /// Lowest and highest surface sigma_xx (p0) over the whole steady cycle at |xi| != 1 (not
    /// always at the turning points: along a branch sigma_xx need not be monotone where a point
    /// sticks first and slips later in the half-cycle; docs/fatigue.md).
    cycle_range<Real> surface_stress_xx_extremes(detail::identity_t<Real> xi) const {
        constexpr const char* fn = "fretting::cycle_fatigue::surface_stress_xx_extremes";
        detail::check_point(fn, xi, Real(0));
        return surface_extremes(xi);
    }
    /// Largest surface sigma_xx at a state over |xi| <= 2 (the contact and one half-width on each
    /// side), at least edge_distance from the edges.
    surface_peak<Real> largest_tensile_stress(cycle_state state,
                                              detail::identity_t<Real> edge_distance) const {
        detail::check_edge_distance("fretting::cycle_fatigue::largest_tensile_stress",
                                    edge_distance);
        return surface_scan(
            [&](const Real& x) {
                return stress_at(state, x, Real(0), residual_.stress(x, Real(0))).xx;
            },
            edge_distance, true);
    }
    /// Largest surface sigma_xx over the whole steady cycle over |xi| <= 2, at least
    /// edge_distance from the edges.
    surface_peak<Real> largest_tensile_stress(detail::identity_t<Real> edge_distance) const {
        detail::check_edge_distance("fretting::cycle_fatigue::largest_tensile_stress",
                                    edge_distance);
        return surface_scan([&](const Real& x) { return surface_extremes(x).max; }, edge_distance,
                            true);
    }
    /// Largest range (highest minus lowest over the whole steady cycle) of the surface sigma_xx
    /// over |xi| <= 2, at least edge_distance from the edges.
    surface_peak<Real> largest_stress_range(detail::identity_t<Real> edge_distance) const {
        detail::check_edge_distance("fretting::cycle_fatigue::largest_stress_range", edge_distance);
        return surface_scan(
            [&](const Real& x) {
                const cycle_range<Real> r = surface_extremes(x);
                return r.max - r.min;
            },
            edge_distance, true);
    }

    // ---- the edge crack ----------------------------------------------------------------------
    /// K_I, K_II (p0 sqrt(a)) of an edge crack of depth c (units of a) perpendicular to the
    /// surface at the given edge: at the three states, their extremes over the whole steady
    /// cycle and the ranges (closure: a closed crack counts as K_I = 0), with the error
    /// estimates. The crack is assumed not to disturb the contact tractions (as in crack.hpp).
    /// 0 < c <= N^2/200 (the range of crack.hpp).
    template <std::size_t N>
    cycle_crack<Real> crack(const cycle_crack_rules<N, Real>& rules, contact_edge edge,
                            detail::identity_t<Real> c) const {
        constexpr const char* fn = "fretting::cycle_fatigue::crack";
        check_depth<N>(fn, rules, c);
        using std::abs;
        // per rule: the three states, (K_I, K_II) each
        std::array<std::array<Real, 6>, 3> k{};
        crack_states(rules.fine, edge, c, k[0]);
        crack_states(rules.middle, edge, c, k[1]);
        crack_states(rules.coarse, edge, c, k[2]);
        // the increment's K along a branch, per rule
        auto inc = [&](std::size_t level, const Real& tt) {
            if (level == 0) return crack_increment(rules.fine, edge, c, tt);
            if (level == 1) return crack_increment(rules.middle, edge, c, tt);
            return crack_increment(rules.coarse, edge, c, tt);
        };
        cycle_crack<Real> out{};
        out.depth = c;
        out.edge = edge;
        auto rich = [](const std::array<Real, 3>& v, Real& value, Real& error) {
            const Real r1 = (Real(4) * v[0] - v[1]) / Real(3);
            const Real r2 = (Real(4) * v[1] - v[2]) / Real(3);
            value = r1;
            error = abs(r1 - r2);
        };
        auto state = [&](std::size_t s) {
            sif_estimate<Real> e{};
            rich({k[0][2 * s], k[1][2 * s], k[2][2 * s]}, e.K_I, e.K_I_error);
            rich({k[0][2 * s + 1], k[1][2 * s + 1], k[2][2 * s + 1]}, e.K_II, e.K_II_error);
            return e;
        };
        out.first_max = state(0);
        out.steady_max = state(1);
        out.steady_min = state(2);
        // extremes over the steady cycle: sample the fine rule's increment, refine, then every
        // rule at the same half-increments
        const Real t0 = cycle_.tau0();
        // [mode][level]: the lowest and highest K over the cycle, and their parts: the value at
        // steady_min (base) and the offsets 2 max(M, e - m) >= 0, 2 min(m, e - M) <= 0
        std::array<std::array<Real, 3>, 2> lo{}, hi{}, base{}, up{}, down{};
        std::array<detail::path_extremes<Real>, 2> ext{};
        std::size_t last = 0;  // the sample index of tau0
        {
            // the crack mouth is at an edge, which slips from the start: no onset instant
            detail::cycle_path<Real> pk{
                t0, {Real(0), Real(0), Real(0)}, 0, {}, {}, detail::path_size};
            pk.n = detail::path_points(t0, -Real(1), pk.tt, pk.onset);
            last = pk.n - 1;
            for (std::size_t j = 1; j < pk.n; ++j) {
                const stress_intensity<Real> v = inc(0, pk.tt[j]);
                pk.inc[j] = {v.K_I, v.K_II, Real(0)};
            }
            auto kfun = [&](const Real& tt) {
                const stress_intensity<Real> v = inc(0, tt);
                return stress_state<Real>{v.K_I, v.K_II, Real(0)};
            };
            ext[0] = detail::sample_path(pk, [](const stress_state<Real>& t) { return t.xx; });
            ext[1] = detail::sample_path(pk, [](const stress_state<Real>& t) { return t.yy; });
            detail::refine_path(
                pk, kfun, [](const stress_state<Real>& t) { return t.xx; }, ext[0]);
            detail::refine_path(
                pk, kfun, [](const stress_state<Real>& t) { return t.yy; }, ext[1]);
        }
        for (std::size_t mode = 0; mode < 2; ++mode) {
            for (std::size_t level = 0; level < 3; ++level) {
                const stress_intensity<Real> ve = inc(level, t0);
                detail::path_extremes<Real> r = ext[mode];
                r.e = mode == 0 ? ve.K_I : ve.K_II;
                // every rule at the half-increments where the fine rule has its extremes
                auto value_at = [&](std::size_t ks, const Real& t) {
                    if (ks == 0) return Real(0);
                    if (ks == last) return r.e;
                    const stress_intensity<Real> v = inc(level, t);
                    return mode == 0 ? v.K_I : v.K_II;
                };
                r.M = value_at(r.kM, r.tM);
                r.m = value_at(r.km, r.tm);
                detail::over_cycle(k[level][4 + mode], r, lo[mode][level], hi[mode][level]);
                base[mode][level] = k[level][4 + mode];
                up[mode][level] = Real(2) * (std::max)(r.M, r.e - r.m);
                down[mode][level] = Real(2) * (std::min)(r.m, r.e - r.M);
            }
        }
        // The extremes as the extrapolated base plus the extrapolated offset (>= 0 upwards, <= 0
        // downwards): where the cycle's range lies below the rounding of K (near complete
        // stick), extrapolating the rounded sums could put the lowest above the highest. The
        // error estimates are those of the sums.
        auto extreme = [&](std::size_t mode, bool high, Real& value, Real& error) {
            Real b(0), b_err(0), o(0), o_err(0);
            rich(base[mode], b, b_err);
            rich(high ? up[mode] : down[mode], o, o_err);
            rich(high ? hi[mode] : lo[mode], value, error);
            value = b + (high ? (std::max)(o, Real(0)) : (std::min)(o, Real(0)));
        };
        Real kI_hi(0), kI_hi_err(0), kI_lo(0), kI_lo_err(0), kII_hi(0), kII_hi_err(0), kII_lo(0),
            kII_lo_err(0);
        extreme(0, true, kI_hi, kI_hi_err);
        extreme(0, false, kI_lo, kI_lo_err);
        extreme(1, true, kII_hi, kII_hi_err);
        extreme(1, false, kII_lo, kII_lo_err);
        out.cycle_max = {kI_hi, kII_hi, kI_hi_err, kII_hi_err};
        out.cycle_min = {kI_lo, kII_lo, kI_lo_err, kII_lo_err};
        // the ranges per rule from the offsets where the base cancels (no rounding of K)
        std::array<Real, 3> dI{}, dII{};
        for (std::size_t level = 0; level < 3; ++level) {
            const Real h = hi[0][level], l = lo[0][level];
            dI[level] = h > Real(0) ? (l > Real(0) ? up[0][level] - down[0][level] : h) : Real(0);
            dII[level] = up[1][level] - down[1][level];
        }
        rich(dI, out.delta_K_I, out.delta_K_I_error);
        rich(dII, out.delta_K_II, out.delta_K_II_error);
        // a range is >= 0 at every rule; its extrapolation only where the rules' ranges are
        // rounding noise (near complete stick the increment's stresses at depth are the
        // difference of the uniform shear's and the stick-zone reduction's, both O(f p0): the
        // range there is accurate absolutely, to its error estimate)
        out.delta_K_I = (std::max)(out.delta_K_I, Real(0));
        out.delta_K_II = (std::max)(out.delta_K_II, Real(0));
        out.open_delta_K_I = out.steady_max.K_I - out.steady_min.K_I;
        auto monotone = [&](const detail::path_extremes<Real>& r) {
            return (r.kM == last && r.km == 0) || (r.km == last && r.kM == 0) ||
                   (r.kM == 0 && r.km == 0);
        };
        out.turning_points_extreme = monotone(ext[0]) && monotone(ext[1]);
        return out;
    }
    /// The same at the trailing edge xi = +1: the specimen's tensile edge at +Q0.
    template <std::size_t N>
    cycle_crack<Real> crack(const cycle_crack_rules<N, Real>& rules,
                            detail::identity_t<Real> c) const {
        return crack(rules, contact_edge::trailing, c);
    }

    // ---- damage parameters (over the whole steady cycle) -------------------------------------
    /// The Ruiz parameters at |xi| < 1 (ruiz_values; docs/fatigue.md): sigma+ and q_peak are the
    /// highest tensile surface sigma_xx and the largest |q| over the whole steady cycle.
    ruiz_values<Real> ruiz(detail::identity_t<Real> xi) const {
        constexpr const char* fn = "fretting::cycle_fatigue::ruiz";
        detail::check_pad_position(fn, xi);
        detail::check_point(fn, xi, Real(0));
        return ruiz_at(xi);
    }
    /// The maxima of the Ruiz products along the contact, at least edge_distance from the edges.
    ruiz_maxima<Real> ruiz_max(detail::identity_t<Real> edge_distance) const {
        detail::check_edge_distance("fretting::cycle_fatigue::ruiz_max", edge_distance);
        const std::array<surface_peak<Real>, 3> m = surface_scan_k<3>(
            [&](const Real& x) {
                const ruiz_values<Real> r = ruiz_at(x);
                return std::array<Real, 3>{r.sigma_shear, r.shear_slip, r.sigma_shear_slip};
            },
            edge_distance, false);
        return {m[0], m[1], m[2]};
    }
    /// Smith-Watson-Topper on the critical plane at (xi, y): the maximum over the planes of
    /// max(0, sigma_n,max) (eps_n,max - eps_n,min)/2, extremes over the whole steady cycle
    /// (p0^2/E; Hooke's law of the specimen). On the surface |xi| != 1.
    critical_plane<Real> swt(const elastic_specimen<Real>& specimen, detail::identity_t<Real> xi,
                             detail::identity_t<Real> y) const {
        constexpr const char* fn = "fretting::cycle_fatigue::swt";
        check_specimen(fn, specimen);
        detail::check_point(fn, xi, y);
        return critical(detail::plane_parameter::swt, specimen, {Real(0), Real(1)}, xi, y);
    }
    /// The largest SWT on the surface |xi| <= 2, at least edge_distance from the edges.
    surface_critical_plane<Real> swt_surface_max(const elastic_specimen<Real>& specimen,
                                                 detail::identity_t<Real> edge_distance) const {
        constexpr const char* fn = "fretting::cycle_fatigue::swt_surface_max";
        check_specimen(fn, specimen);
        detail::check_edge_distance(fn, edge_distance);
        auto value = [&](const Real& x) {
            return critical(detail::plane_parameter::swt, specimen, {Real(0), Real(1)}, x, Real(0));
        };
        const surface_peak<Real> peak =
            surface_scan([&](const Real& x) { return value(x).value; }, edge_distance, true);
        return {value(peak.position), peak.position, peak.at_edge_distance};
    }
    /// Fatemi-Socie on the critical plane at (xi, y): the maximum over the planes of
    /// (gamma_max - gamma_min)/2 (1 + k sigma_n,max / sigma_y), extremes over the whole steady
    /// cycle, gamma the engineering shear strain on the plane (p0/E); sigma_y in p0.
    critical_plane<Real> fatemi_socie(const elastic_specimen<Real>& specimen,
                                      const fatemi_socie_constants<Real>& constants,
                                      detail::identity_t<Real> xi,
                                      detail::identity_t<Real> y) const {
        constexpr const char* fn = "fretting::cycle_fatigue::fatemi_socie";
        check_specimen(fn, specimen);
        detail::require(detail::is_finite(constants.k) && constants.k >= Real(0), fn, "k",
                        constants.k, "0 <= k < infinity", "the Fatemi-Socie material constant");
        detail::require(
            detail::is_finite(constants.yield_stress) && constants.yield_stress > Real(0), fn,
            "yield_stress", constants.yield_stress, "0 < yield_stress < infinity",
            "the yield stress sigma_y, in units of p0");
        detail::check_point(fn, xi, y);
        const critical_plane<Real> p =
            critical(detail::plane_parameter::fatemi_socie, specimen, constants, xi, y);
        // amp (1 + k sigma_n,max/sigma_y): k/sigma_y up to max/min, an overflow of the product
        // is not an infinite parameter
        if (!detail::is_finite(p.value))
            throw input_error(fn, "k", detail::format_value(constants.k),
                              "k with |Delta gamma/2 (1 + k sigma_n,max/sigma_y)| < infinity in "
                              "this precision (sigma_y = " +
                                  detail::format_value(constants.yield_stress) + " p0)",
                              "the Fatemi-Socie parameter overflows");
        return p;
    }

private:
    static bool is_max(cycle_state s) {
        return s == cycle_state::first_max || s == cycle_state::steady_max;
    }
    Real bulk(cycle_state s) const { return is_max(s) ? b_ : -b_; }

    // stress at a state, given the residual's stress there (per f p0); point already checked
    stress_state<Real> stress_at(cycle_state state, const Real& xi, const Real& y,
                                 const stress_state<Real>& res) const {
        const stress_state<Real> p = specimen_stress_pressure(xi, y);
        stress_state<Real> q{};
        if (state == cycle_state::first_max) {
            q = specimen_stress_shear(first_, xi, y);
        } else {
            const stress_state<Real> t = specimen_stress_shear(cycle_.increment(), xi, y);
            const Real sgn = is_max(state) ? Real(1) : Real(-1);
            q = {sgn * t.xx + res.xx, sgn * t.yy + res.yy, sgn * t.xy + res.xy};
        }
        return {p.xx + f_ * q.xx + bulk(state), p.yy + f_ * q.yy, p.xy + f_ * q.xy};
    }

    void shear_edge(cycle_state state, contact_edge edge, Real& c, Real& r) const {
        if (state == cycle_state::first_max) {
            detail::zone_edge_xx(first_, edge, c, r);
            return;
        }
        detail::zone_edge_xx(cycle_.increment(), edge, c, r);
        if (!is_max(state)) {
            c = -c;
            r = -r;
        }
    }

    // the increment stress I(tt) (p0) of a steady half-cycle at the half-increment tt; with
    // at_onset, tt is the slip onset of the surface point xi (the end of the increment's stick
    // zone at xi: detail::shear_stress_at_zone_end)
    stress_state<Real> increment_stress(const Real& tt, const Real& xi, const Real& y,
                                        bool at_onset = false) const {
        if (!(tt > Real(0))) return {Real(0), Real(0), Real(0)};
        const Real t0 = cycle_.tau0();
        stress_state<Real> q{};
        if (tt < t0) {
            const stick_zone<Real> z = detail::cycle_increment_zone(tt, t0, cycle_.bulk_term());
            q = at_onset && y == Real(0) ? detail::shear_stress_at_zone_end(z, xi)
                                         : specimen_stress_shear(z, xi, y);
        } else {
            q = specimen_stress_shear(cycle_.increment(), xi, y);
        }
        const Real bulk_part = tt < t0 ? b_ * (tt / t0) : b_;
        return {f_ * q.xx + bulk_part, f_ * q.yy, f_ * q.xy};
    }
    // the increment shear q~(tt)(xi) (f p0)
    Real increment_shear(const Real& tt, const Real& xi) const {
        if (!(tt > Real(0))) return Real(0);
        const Real t0 = cycle_.tau0();
        return tt < t0 ? zone_shear(detail::cycle_increment_zone(tt, t0, cycle_.bulk_term()), xi)
                       : zone_shear(cycle_.increment(), xi);
    }
    // q/(f p0) of the zone z at xi (fretting::shear), the stick zone's extent and the distances
    // to its ends without the rounding of its alpha and eps (zone_end_distances): near complete
    // stick the rounded ends put a point next to an edge in the slip zone of one increment zone
    // and in the stick zone of a later (smaller) one, a shear history that was not monotone
    static Real zone_shear(const stick_zone<Real>& z, const Real& xi) {
        const detail::stress_zone<Real> sz = detail::stress_zone_of(z);
        if (!(sz.alpha > Real(0))) return sz.sign;
        Real d_minus(0), d_plus(0);
        detail::zone_end_distances(sz, sz.sign * xi, d_minus, d_plus);
        if (!(d_minus >= Real(0)) || !(d_plus <= Real(0))) return sz.sign;  // eqn (4)
        return sz.sign * detail::stick_shear(z, d_minus, -d_plus);
    }

    // the half-increment at which the point xi starts to slip in a steady half-cycle (the end
    // of the increment's stick zone reaches it; the zones are nested), or -1: the edges slip
    // from the start, the points of the steady stick zone never, the rest of the surface and
    // the interior are not on the contact
    Real slip_onset(const Real& xi) const {
        using std::abs;
        if (!(abs(xi) < Real(1)) || inside_zone(cycle_.increment(), xi, true)) return -Real(1);
        const Real t0 = cycle_.tau0();
        Real lo(0), hi = t0;
        for (int it = 0; it < 400 && hi - lo > Real(4) * std::numeric_limits<Real>::epsilon() * hi;
             ++it) {
            const Real mid = (lo + hi) / Real(2);
            if (!(mid > lo && mid < hi)) break;
            const stick_zone<Real> z = detail::cycle_increment_zone(mid, t0, cycle_.bulk_term());
            // inside the zone by the distances from its ends formed from its gaps: near complete
            // stick the rounded ends lie up to an ulp off, which puts a point next to an edge
            // in the wrong zone (and its onset at the wrong instant)
            if (inside_zone(z, xi))
                lo = mid;
            else
                hi = mid;
        }
        return hi;
    }

    // xi inside the stick zone z, strictly or with its ends (the distances from the ends
    // without the rounding of its alpha and eps: specimen_stress.hpp, zone_end_distances; a
    // full-slip zone is the point lower() = upper())
    static bool inside_zone(const stick_zone<Real>& z, const Real& xi, bool closed = false) {
        const detail::stress_zone<Real> sz = detail::stress_zone_of(z);
        if (!(sz.alpha > Real(0))) return closed && xi == z.lower();
        Real d_minus(0), d_plus(0);
        detail::zone_end_distances(sz, sz.sign * xi, d_minus, d_plus);
        return closed ? d_minus >= Real(0) && d_plus <= Real(0)
                      : d_minus > Real(0) && d_plus < Real(0);
    }

    // the sampled stress path at a point (base: steady_min)
    detail::cycle_path<Real> stress_path(const Real& xi, const Real& y,
                                         const stress_state<Real>& res) const {
        const Real t0 = cycle_.tau0();
        detail::cycle_path<Real> p{
            t0, stress_at(cycle_state::steady_min, xi, y, res), 0, {}, {}, detail::path_size};
        p.n = detail::path_points(t0, slip_onset(xi), p.tt, p.onset);
        p.inc[0] = {Real(0), Real(0), Real(0)};
        for (std::size_t k = 1; k < p.n; ++k)
            p.inc[k] = increment_stress(p.tt[k], xi, y, k == p.onset);
        return p;
    }

    cycle_range<Real> surface_extremes(const Real& xi) const {
        const detail::cycle_path<Real> p = stress_path(xi, Real(0), residual_.stress(xi, Real(0)));
        auto xx = [](const stress_state<Real>& t) { return t.xx; };
        detail::path_extremes<Real> r = detail::sample_path(p, xx);
        detail::refine_path(
            p, [&](const Real& t) { return increment_stress(t, xi, Real(0)); }, xx, r);
        cycle_range<Real> out{};
        detail::over_cycle(p.base.xx, r, out.min, out.max);
        return out;
    }

    critical_plane<Real> critical(detail::plane_parameter kind, const elastic_specimen<Real>& m,
                                  const fatemi_socie_constants<Real>& k, const Real& xi,
                                  const Real& y) const {
        const detail::cycle_path<Real> ps = stress_path(xi, y, residual_.stress(xi, y));
        detail::cycle_path<Real> pe{ps.tau0, detail::hooke_strain(ps.base, m), ps.n, ps.tt, {},
                                    ps.onset};
        for (std::size_t j = 0; j < ps.n; ++j) pe.inc[j] = detail::hooke_strain(ps.inc[j], m);
        auto inc = [&](const Real& t) { return increment_stress(t, xi, y); };
        return detail::plane_maximum<Real>([&](const Real& th, bool refine) {
            return detail::plane_value(kind, ps, pe, k, m, inc, refine, th);
        });
    }

    static void check_specimen(const char* fn, const elastic_specimen<Real>& m) {
        detail::check_nu(fn, "specimen.nu", m.nu, m.state);
    }

    ruiz_values<Real> ruiz_at(const Real& xi) const {
        using std::abs;
        // the largest |q| over the cycle: q = q_min + 2 q~(tt) on loading, q_max - 2 q~(tt) on
        // unloading
        const Real t0 = cycle_.tau0();
        detail::cycle_path<Real> pq{
            t0, {-zone_shear(cycle_.increment(), xi) + residual_.shear(xi), Real(0), Real(0)},
            0,  {},
            {}, detail::path_size};
        pq.n = detail::path_points(t0, slip_onset(xi), pq.tt, pq.onset);
        for (std::size_t k = 1; k < pq.n; ++k)
            pq.inc[k] = {increment_shear(pq.tt[k], xi), Real(0), Real(0)};
        auto first = [](const stress_state<Real>& t) { return t.xx; };
        detail::path_extremes<Real> rq = detail::sample_path(pq, first);
        detail::refine_path(
            pq,
            [&](const Real& t) {
                return stress_state<Real>{increment_shear(t, xi), Real(0), Real(0)};
            },
            first, rq);
        Real qlo(0), qhi(0);
        detail::over_cycle(pq.base.xx, rq, qlo, qhi);
        const Real q_peak = (std::max)(abs(qlo), abs(qhi));
        const Real s_peak = surface_extremes(xi).max;
        const Real sp = s_peak > Real(0) ? s_peak : Real(0);
        const Real delta = cyclic_slip_range(cycle_, xi);
        return {sp, q_peak, delta, sp * q_peak, q_peak * delta, sp * q_peak * delta};
    }

    // K (p0 sqrt(a)) of the increment I(tt) with one rule
    template <std::size_t M>
    stress_intensity<Real> crack_increment(const edge_crack_rule<M, Real>& rule, contact_edge edge,
                                           const Real& c, const Real& tt) const {
        using std::sqrt;
        const Real xe = edge_position<Real>(edge);
        Real kI(0), kII(0);
        for (std::size_t k = 0; k < M; ++k) {
            const stress_state<Real> s = increment_stress(tt, xe, c * rule.y[k]);
            kI += rule.weight[k] * s.xx;
            kII += rule.weight[k] * s.xy;
        }
        const Real root = sqrt(numbers::pi<Real>()) * sqrt(c);
        return {root * kI, root * kII};
    }

    // maxima over the surface of the K components of fn: the contact (-1 + d, 1 - d) and, when
    // `outside`, also [-2, -1 - d] and [1 + d, 2]; the stick-zone ends as extra samples
    template <std::size_t K, class F>
    std::array<surface_peak<Real>, K> surface_scan_k(F&& fn, const Real& d, bool outside) const {
        const cycle_half<Real> u = residual_.first_unloading();
        const std::array<Real, 6> breaks{cycle_.lower(), cycle_.upper(), first_.lower(),
                                         first_.upper(), u.lower,        u.upper};
        const Real one(1), two(2);
        if (!outside)
            return detail::surface_maxima<K, Real>(
                fn, {-one + d, Real(0), Real(0)}, {one - d, Real(0), Real(0)}, {true, false, false},
                {true, false, false}, 1, d, breaks.data(), breaks.size());
        return detail::surface_maxima<K, Real>(
            fn, {-two, -one + d, one + d}, {-one - d, one - d, two}, {false, true, true},
            {true, true, false}, 3, d, breaks.data(), breaks.size());
    }
    template <class F>
    surface_peak<Real> surface_scan(F&& fn, const Real& d, bool outside) const {
        return surface_scan_k<1>([&](const Real& x) { return std::array<Real, 1>{fn(x)}; }, d,
                                 outside)[0];
    }

    template <std::size_t N>
    static void check_depth(const char* fn, const cycle_crack_rules<N, Real>& rules,
                            const Real& c) {
        detail::require(detail::is_finite(c) && c > Real(0), fn, "c", c, "0 < c < infinity",
                        "the crack depth in units of a");
        Real y_min = rules.fine.y[0];
        for (const Real& y : rules.fine.y) y_min = (std::min)(y_min, y);
        detail::require(c * y_min > Real(0), fn, "c", c,
                        "0 < c < infinity with c min_k y_k > 0 in this precision",
                        "the shallowest collocation depth c y_k underflows to the surface");
        const Real c_max = detail::fretting_crack_depth_limit<N, Real>();
        if (!(c <= c_max))
            throw input_error(fn, "c", detail::format_value(c),
                              "0 < c <= " + detail::format_value(c_max) +
                                  " = N^2/200 for N = " + std::to_string(N),
                              "the crack depth in units of a; deeper cracks are beyond the "
                              "accuracy of the rule (crack.hpp)");
    }

    // K (p0 sqrt(a)) at first_max, steady_max, steady_min with one rule: out[2 s + {0, 1}]
    template <std::size_t M>
    void crack_states(const edge_crack_rule<M, Real>& rule, contact_edge edge, const Real& c,
                      std::array<Real, 6>& out) const {
        using std::sqrt;
        const Real xe = edge_position<Real>(edge);
        std::array<Real, 2> kp{}, kf{}, ki{};
        Real kb(0);
        for (std::size_t k = 0; k < M; ++k) {
            const Real y = c * rule.y[k];
            const Real w = rule.weight[k];
            const stress_state<Real> p = specimen_stress_pressure(xe, y);
            const stress_state<Real> sf = specimen_stress_shear(first_, xe, y);
            const stress_state<Real> si = specimen_stress_shear(cycle_.increment(), xe, y);
            kp[0] += w * p.xx;
            kp[1] += w * p.xy;
            kf[0] += w * sf.xx;
            kf[1] += w * sf.xy;
            ki[0] += w * si.xx;
            ki[1] += w * si.xy;
            kb += w;
        }
        const Real root = sqrt(numbers::pi<Real>()) * sqrt(c);
        const stress_intensity<Real> km = residual_.crack_sif(rule, edge, c);
        const std::array<Real, 2> res{km.K_I, km.K_II};
        for (std::size_t m = 0; m < 2; ++m) {
            const Real bulk_part = m == 0 ? b_ * kb * root : Real(0);
            out[m] = root * (kp[m] + f_ * kf[m]) + bulk_part;                    // first_max
            out[2 + m] = root * (kp[m] + f_ * ki[m]) + f_ * res[m] + bulk_part;  // steady_max
            out[4 + m] = root * (kp[m] - f_ * ki[m]) + f_ * res[m] - bulk_part;  // steady_min
        }
    }

    steady_cycle<Real> cycle_;
    stick_zone<Real> first_;
    Real f_, b_;
    Residual residual_;
};

/// The fatigue quantities of a cycle with beta/f = 0 (or tau0 = 1): everything closed form.
/// Throws input_error for beta/f != 0 (use fretting::gsl::solve_cycle_fatigue), f <= 0 or a
/// non-finite bulk stress.
template <class Real>
cycle_fatigue<Real> solve_cycle_fatigue(
    const steady_cycle<Real>& cycle, detail::identity_t<Real> f,
    bulk_stress_over_p0<detail::identity_t<Real>> bulk_stress = {Real(0)}) {
    return cycle_fatigue<Real>(cycle, f, bulk_stress);
}

}  // namespace fretting

#endif
