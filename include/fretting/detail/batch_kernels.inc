// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
//
// The batch kernels, one source compiled once per target: included (no include guard) by
// batch_vector128.hpp, batch_avx2.hpp and batch_avx512.hpp, which define
//   FRETTING_BATCH_TARGET_NS      the namespace of the variant (vector128, avx2, avx512)
//   FRETTING_BATCH_TARGET         the attribute on every function (empty for vector128,
//                                 __attribute__((target("..."))) for the others)
//   FRETTING_BATCH_TARGET_BYTES   the vector width in bytes (16, 32, 64)
//   FRETTING_BATCH_SQRT_PD(x), FRETTING_BATCH_SQRT_PS(x)   the vector square roots
//   FRETTING_BATCH_ANY64(m), FRETTING_BATCH_ANY32(m)       whether any lane of a mask is set
// Everything lives in fretting::detail::FRETTING_BATCH_ABI::FRETTING_BATCH_TARGET_NS (see
// batch_abi.hpp), GNU vector extensions throughout (g++ and clang++).
//
// Shear: the formula of fretting::shear (shear.hpp) in every lane, the square root by the
// vector instruction (correctly rounded, as std::sqrt), atan2 by Cephes' atan/atanf (S. L.
// Moshier), branch-free.
// Slip: positive_slip() of slip.hpp in every lane, both the half-angle form near the stick
// zone (same expressions, atanh(x) - x by the same polynomial) and the main form with a vector
// log1p (the algorithm of FreeBSD's/musl's log1p: < 1 ulp); lanes that need the near-edge
// forms (or sit on a contact edge) are recomputed by the scalar positive_slip().

// No contraction of a*b + c into a fused multiply-add: every kernel performs the same
// roundings in the same order whatever its width, so all of them return the same values (and
// the slip, with its cancellations, keeps the error of the scalar form).
#if defined(__clang__)
#pragma float_control(push)
#pragma clang fp contract(off)
#else
#pragma GCC push_options
#pragma GCC optimize("fp-contract=off")
#endif

namespace fretting {
namespace detail {
inline namespace FRETTING_BATCH_ABI {
namespace FRETTING_BATCH_TARGET_NS {

typedef double vdouble __attribute__((vector_size(FRETTING_BATCH_TARGET_BYTES)));
typedef float vfloat __attribute__((vector_size(FRETTING_BATCH_TARGET_BYTES)));
typedef long long vmask64 __attribute__((vector_size(FRETTING_BATCH_TARGET_BYTES)));
typedef int vmask32 __attribute__((vector_size(FRETTING_BATCH_TARGET_BYTES)));
typedef unsigned long long vu64 __attribute__((vector_size(FRETTING_BATCH_TARGET_BYTES)));
typedef unsigned int vu32 __attribute__((vector_size(FRETTING_BATCH_TARGET_BYTES)));

template <class Real>
struct lanes;
template <>
struct lanes<double> {
    using V = vdouble;
    using M = vmask64;
    static constexpr std::size_t n = FRETTING_BATCH_TARGET_BYTES / sizeof(double);
};
template <>
struct lanes<float> {
    using V = vfloat;
    using M = vmask32;
    static constexpr std::size_t n = FRETTING_BATCH_TARGET_BYTES / sizeof(float);
};

template <class To, class From>
FRETTING_BATCH_TARGET inline To bit_cast(const From& x) noexcept {
    static_assert(sizeof(To) == sizeof(From), "same size");
    To r;
    std::memcpy(&r, &x, sizeof r);
    return r;
}

FRETTING_BATCH_TARGET inline vdouble vsqrt(vdouble x) noexcept {
    return FRETTING_BATCH_SQRT_PD(x);
}
FRETTING_BATCH_TARGET inline vfloat vsqrt(vfloat x) noexcept {
    return FRETTING_BATCH_SQRT_PS(x);
}
FRETTING_BATCH_TARGET inline bool any(vmask64 m) noexcept {
    return FRETTING_BATCH_ANY64(m);
}
FRETTING_BATCH_TARGET inline bool any(vmask32 m) noexcept {
    return FRETTING_BATCH_ANY32(m);
}

template <class V, class Real>
FRETTING_BATCH_TARGET inline V load(const Real* p) noexcept {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
template <class V, class Real>
FRETTING_BATCH_TARGET inline void store(Real* p, const V& v) noexcept {
    std::memcpy(p, &v, sizeof v);
}

// ---- the input check ------------------------------------------------------------------------

/// Whether every xi[i], i < n, is in [-1, 1] (NaN: no).
template <class Real>
FRETTING_BATCH_TARGET inline bool all_in_contact(const Real* xi, std::size_t n) noexcept {
    using V = typename lanes<Real>::V;
    using M = typename lanes<Real>::M;
    constexpr std::size_t w = lanes<Real>::n;
    const V one = V{} + Real(1), minus_one = V{} - Real(1);
    M bad{};
    std::size_t i = 0;
    for (; i + 4 * w <= n; i += 4 * w) {
        const V a = load<V>(xi + i), b = load<V>(xi + i + w);
        const V c = load<V>(xi + i + 2 * w), d = load<V>(xi + i + 3 * w);
        bad |= ~((a >= minus_one) & (a <= one)) | ~((b >= minus_one) & (b <= one)) |
               ~((c >= minus_one) & (c <= one)) | ~((d >= minus_one) & (d <= one));
    }
    for (; i + w <= n; i += w) {
        const V a = load<V>(xi + i);
        bad |= ~((a >= minus_one) & (a <= one));
    }
    bool ok = !any(bad);
    for (; i < n; ++i) ok = ok && xi[i] >= Real(-1) && xi[i] <= Real(1);
    return ok;
}

// ---- shear ----------------------------------------------------------------------------------

/// atan(a/b) in every lane, a >= 0, b > 0 (b = +0 gives pi/2 for a > 0): Cephes atan.c
/// (three-interval reduction, 4/5 rational approximation), branch-free; < 1 ulp against the
/// exact arctangent of the rounded quotient.
FRETTING_BATCH_TARGET inline vdouble atan_ratio(vdouble a, vdouble b) noexcept {
    const vdouble zero{};
    const vdouble t3p8 = zero + 2.41421356237309504880;  // tan(3 pi/8)
    const vdouble morebits = zero + 6.123233995736765886130e-17;
    const vdouble pio2 = zero + 1.57079632679489661923, pio4 = zero + 0.78539816339744830962;
    const auto big = a > t3p8 * b;
    const auto small = a <= 0.66 * b;
    const vdouble diff = a - b, sum = a + b, minus_b = -b;
    const vdouble num = big ? minus_b : (small ? a : diff);
    const vdouble den = big ? a : (small ? b : sum);
    const vdouble y0 = big ? pio2 : (small ? zero : pio4);
    const vdouble extra = big ? morebits : (small ? zero : 0.5 * morebits);
    const vdouble x = num / den, z = x * x;
    const vdouble p = (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) * z -
                        7.500855792314704667340e1) *
                           z -
                       1.228866684490136173410e2) *
                          z -
                      6.485021904942025371773e1;
    const vdouble q = ((((z + 2.485846490142306297962e1) * z + 1.650270098316988542046e2) * z +
                        4.328810604912902668951e2) *
                           z +
                       4.853903996359136964868e2) *
                          z +
                      1.945506571482613964425e2;
    return y0 + ((x * (z * p / q) + x) + extra);
}

/// Float lanes: Cephes atanf.c polynomial, < 2 ulp.
FRETTING_BATCH_TARGET inline vfloat atan_ratio(vfloat a, vfloat b) noexcept {
    const vfloat zero{};
    const auto big = a > 2.414213562373095f * b;
    const auto mid = a > 0.4142135623730950f * b;
    const vfloat diff = a - b, sum = a + b, minus_b = -b;
    const vfloat num = big ? minus_b : (mid ? diff : a);
    const vfloat den = big ? a : (mid ? sum : b);
    const vfloat y0 = big ? zero + 1.5707963267948966f : (mid ? zero + 0.7853981633974483f : zero);
    const vfloat x = num / den, z = x * x;
    return y0 + ((((8.05374449538e-2f * z - 1.38776856032e-1f) * z + 1.99777106478e-1f) * z -
                  3.33329491539e-1f) *
                     z * x +
                 x);
}

template <class Real>
FRETTING_BATCH_TARGET inline typename lanes<Real>::V shear_lanes(
    const shear_setup<Real>& k, typename lanes<Real>::V xi) noexcept {
    using V = typename lanes<Real>::V;
    const V zero{}, one = zero + Real(1);
    const V xp = k.sign * xi;  // positive problem
    const V d_lower = xp - k.lo, d_upper = k.hi - xp;
    const auto inside = (d_lower >= zero) & (d_upper >= zero);
    const V num = k.mu + k.e0 * (k.lower_near ? d_lower : d_upper);
    const auto loaded = num > zero;
    const V product = d_lower * d_upper;
    // 1 where eqn (9) is not used (outside, or num = 0): no 0/0 in atan_ratio.
    const V radicand = (inside & loaded) ? product : one;
    const V angle = k.two_over_pi * atan_ratio(num, vsqrt(radicand));
    const V value = loaded ? angle : zero;
    const V signed_value = k.sign * value;
    const V outside = zero + k.sign;
    return inside ? signed_value : outside;
}

/// q[i] = shear at xi[i], i < n (a stick zone with alpha > 0; xi checked by the caller).
template <class Real>
FRETTING_BATCH_TARGET inline void shear(const shear_setup<Real>& k, const Real* xi, Real* q,
                                        std::size_t n) noexcept {
    using V = typename lanes<Real>::V;
    constexpr std::size_t w = lanes<Real>::n;
    std::size_t i = 0;
    for (; i + w <= n; i += w) store(q + i, shear_lanes(k, load<V>(xi + i)));
    if (i < n) {  // tail: padded with the pad centre
        Real buffer[w] = {};
        std::memcpy(buffer, xi + i, (n - i) * sizeof(Real));
        store(buffer, shear_lanes(k, load<V>(buffer)));
        std::memcpy(q + i, buffer, (n - i) * sizeof(Real));
    }
}

// ---- slip -----------------------------------------------------------------------------------

/// atanh(x) - x for |x| <= 1/2 in every lane: the polynomial of atanh_minus_x().
template <class Real>
FRETTING_BATCH_TARGET inline typename lanes<Real>::V vatanh_minus_x(
    typename lanes<Real>::V x) noexcept {
    using V = typename lanes<Real>::V;
    using fit = atanh_series_fit<std::numeric_limits<Real>::digits>;
    const V z = x * x;
    V p = V{} + fit::c[fit::degree];
    for (int j = fit::degree - 1; j >= 0; --j) p = p * z + fit::c[j];
    return x * z * p;
}

/// log(u) + c for u > 0 normal and a small correction c in every lane (double): FreeBSD's /
/// musl's log kernel, u = 2^k (1 + f), sqrt(2)/2 <= 1 + f < sqrt(2),
/// log(1 + f) = f - f^2/2 + s (f^2/2 + R(s^2)), s = f/(2 + f). With `direct` lanes taking
/// f = x, k = 0, c = 0 (log1p of a small x).
FRETTING_BATCH_TARGET inline vdouble vlog_kernel(vdouble f, vdouble dk, vdouble c) noexcept {
    const vdouble hfsq = 0.5 * f * f, s = f / (2.0 + f), z = s * s, w = z * z;
    const vdouble t1 = w * (3.999999999940941908e-01 +
                            w * (2.222219843214978396e-01 + w * 1.531383769920937332e-01));
    const vdouble t2 = z * (6.666666666666735130e-01 +
                            w * (2.857142874366239149e-01 +
                                 w * (1.818357216161805012e-01 + w * 1.479819860511658591e-01)));
    const vdouble R = t2 + t1;
    return s * (hfsq + R) + (dk * 1.90821492927058770002e-10 + c) - hfsq + f +
           dk * 6.93147180369123816490e-01;
}

/// u = 2^k (1 + f) with sqrt(2)/2 <= 1 + f < sqrt(2) for u > 0 normal (double lanes).
FRETTING_BATCH_TARGET inline void vlog_reduce(vdouble u, vdouble& f, vdouble& dk) noexcept {
    const vdouble zero{}, one = zero + 1.0;
    vu64 b = bit_cast<vu64>(u);
    b += 0x3ff0000000000000ULL - 0x3fe6a09e00000000ULL;
    dk = bit_cast<vdouble>((b >> 52) | 0x4330000000000000ULL) - (zero + (0x1p52 + 1023.0));
    b = (b & 0x000fffffffffffffULL) + 0x3fe6a09e00000000ULL;
    f = bit_cast<vdouble>(b) - one;
}

/// log(y) for y > 0 normal in every lane (double), < 1 ulp.
FRETTING_BATCH_TARGET inline vdouble vlog(vdouble y) noexcept {
    vdouble f, dk;
    vlog_reduce(y, f, dk);
    return vlog_kernel(f, dk, vdouble{});
}

/// log(1 + x) for x >= -1/2 in every lane (double): FreeBSD's / musl's log1p without its
/// special cases (x <= -1, |x| < 2^-53 and infinities are not its arguments here): 1 + x =
/// 2^k (1 + f), sqrt(2)/2 <= 1 + f < sqrt(2), with the rounding of 1 + x corrected, and
/// log(1 + f) = f - f^2/2 + s (f^2/2 + R(s^2)), s = f/(2 + f).
FRETTING_BATCH_TARGET inline vdouble vlog1p(vdouble x) noexcept {
    const vdouble zero{}, one = zero + 1.0;
    const vdouble u = one + x;
    vdouble f, dk;
    vlog_reduce(u, f, dk);
    vdouble c = dk >= 2.0 ? one - (u - x) : x - (u - one);
    c = dk < 54.0 ? c / u : zero;
    // sqrt(2)/2 <= 1 + x < sqrt(2): f = x exactly, no correction
    const auto direct = (x >= -0.2928932188134524) & (x < 0.4142135623730950);
    f = direct ? x : f;
    c = direct ? zero : c;
    dk = direct ? zero : dk;
    return vlog_kernel(f, dk, c);
}

/// Float lanes: FreeBSD's / musl's log1pf likewise.
FRETTING_BATCH_TARGET inline vfloat vlog_kernel(vfloat f, vfloat dk, vfloat c) noexcept {
    const vfloat s = f / (2.0f + f), z = s * s, w = z * z;
    const vfloat t1 = w * (0xccce13.0p-25f + w * 0xf89e26.0p-26f);
    const vfloat t2 = z * (0xaaaaaa.0p-24f + w * 0x91e9ee.0p-25f);
    const vfloat R = t2 + t1;
    const vfloat hfsq = 0.5f * f * f;
    return s * (hfsq + R) + (dk * 9.0580006145e-06f + c) - hfsq + f + dk * 6.9313812256e-01f;
}

FRETTING_BATCH_TARGET inline void vlog_reduce(vfloat u, vfloat& f, vfloat& dk) noexcept {
    const vfloat zero{}, one = zero + 1.0f;
    vu32 b = bit_cast<vu32>(u);
    b += 0x3f800000U - 0x3f3504f3U;
    dk = bit_cast<vfloat>((b >> 23) | 0x4b000000U) - (zero + (0x1p23f + 127.0f));
    b = (b & 0x007fffffU) + 0x3f3504f3U;
    f = bit_cast<vfloat>(b) - one;
}

FRETTING_BATCH_TARGET inline vfloat vlog1p(vfloat x) noexcept {
    const vfloat zero{}, one = zero + 1.0f;
    const vfloat u = one + x;
    vfloat f, dk;
    vlog_reduce(u, f, dk);
    vfloat c = dk >= 2.0f ? one - (u - x) : x - (u - one);
    c = dk < 25.0f ? c / u : zero;
    const auto direct = (x >= -0.29289321f) & (x < 0.41421356f);
    f = direct ? x : f;
    c = direct ? zero : c;
    dk = direct ? zero : dk;
    return vlog_kernel(f, dk, c);
}

/// log(y) for y > 0 normal in every lane (float).
FRETTING_BATCH_TARGET inline vfloat vlog(vfloat y) noexcept {
    vfloat f, dk;
    vlog_reduce(y, f, dk);
    return vlog_kernel(f, dk, vfloat{});
}

/// Per lane, the constants of the zone a lane is in: right ? side[0] : side[1].
template <class Real>
struct side_lanes {
    using V = typename lanes<Real>::V;
    V xP, xQ, cQ, sQ, tP, tQ, k, one_minus_tP, one_minus_tQ, cQ_plus_alpha, gQ;
};

template <class Real>
FRETTING_BATCH_TARGET inline side_lanes<Real> pick_side(const slip_setup<Real>& k,
                                                        typename lanes<Real>::M right) noexcept {
    using V = typename lanes<Real>::V;
    const slip_side<Real>& r = k.side[0];
    const slip_side<Real>& l = k.side[1];
    const V z{};
    side_lanes<Real> s;
    s.xP = right ? z + r.xP : z + l.xP;
    s.xQ = right ? z + r.xQ : z + l.xQ;
    s.cQ = right ? z + r.cQ : z + l.cQ;
    s.sQ = right ? z + r.sQ : z + l.sQ;
    s.tP = right ? z + r.tP : z + l.tP;
    s.tQ = right ? z + r.tQ : z + l.tQ;
    s.k = right ? z + r.k : z + l.k;
    s.one_minus_tP = right ? z + r.one_minus_tP : z + l.one_minus_tP;
    s.one_minus_tQ = right ? z + r.one_minus_tQ : z + l.one_minus_tQ;
    s.cQ_plus_alpha = right ? z + r.cQ_plus_alpha : z + l.cQ_plus_alpha;
    s.gQ = right ? z + r.gQ : z + l.gQ;
    return s;
}

/// pi g of the positive problem at xp in every lane (the value of positive_slip<false>);
/// `scalar` receives the lanes the kernel leaves to the scalar function.
template <class Real>
FRETTING_BATCH_TARGET inline typename lanes<Real>::V slip_lanes(
    const slip_setup<Real>& k, typename lanes<Real>::V xp,
    typename lanes<Real>::M& scalar) noexcept {
    using V = typename lanes<Real>::V;
    using M = typename lanes<Real>::M;
    const slip_frame<Real>& fr = k.frame;
    const Real alpha = fr.alpha;
    const V zero{}, one = zero + Real(1), two = zero + Real(2), half = zero + Real(0.5);
    const V u = xp + fr.eps;
    const M right = u > alpha;
    const M left = u < -alpha;
    const M nonempty =
        right ? M{} + (k.side[0].nonempty ? -1 : 0) : M{} + (k.side[1].nonempty ? -1 : 0);
    const M in_zone = (right | left) & nonempty;  // else the stick zone or an empty zone: 0
    if (!any(in_zone)) {
        scalar = M{};
        return zero;
    }
    const side_lanes<Real> sd = pick_side(k, right);
    const V m = right ? one - xp : one + xp;  // distance to the near edge
    const V n = right ? one + xp : one - xp;  // distance to the far edge
    // The distance from the stick-zone end from the exact gap and m, as zone_slip() forms it
    // (v - alpha would carry the rounding of eps and alpha); vm <= 0: the exact stick zone, 0.
    const V vm = sd.gQ - m;
    const M active = in_zone & (vm > zero);
    const V v = alpha + vm;
    const V vpa = v + alpha;
    // Inactive lanes get harmless arguments (v = 2 alpha): no 0/0, no sqrt of a negative.
    const V vm_safe = active ? vm : zero + alpha;
    const V vpa_safe = active ? vpa : zero + Real(3) * alpha;
    const V T = vsqrt(vm_safe / vpa_safe);
    const M near = active & (T <= half);
    const M main = active & ~near;
    M fallback = active & (m == zero);  // on a contact edge: the edge-slip closed form
    V g = zero;
    if (any(near)) {
        const V gap = two * alpha * m / (sd.cQ_plus_alpha * vpa_safe * (sd.tQ + T));
        // atanh_difference(T, tP T, T (1 - tP))
        const V a = T, b = sd.tP * T, a_minus_b = T * sd.one_minus_tP;
        const V one_minus_ab = one - a * b;
        const V ad =
            vatanh_minus_x<Real>(a_minus_b / one_minus_ab) + a_minus_b * a * b / one_minus_ab;
        V gn = two * T * vm_safe * sd.k + two * n * ad -
               Real(4) * fr.one_minus_t * vatanh_minus_x<Real>(T);
        // atanh_difference_edge(T, tQ, gap, 1 - tQ)
        const M edge = (m > zero) & (gap > zero);
        const V d = -T * sd.one_minus_tQ / (gap + T * (one - T));
        const M d_small = (d < half) & (d > -half);
        V Rd = vatanh_minus_x<Real>(d_small ? d : zero);
        const M d_large = near & edge & ~d_small;
        if (any(d_large)) {  // next to the edge: atanh(d) from the exact gap
            const V q = (one + T) * gap / ((one - T) * (sd.tQ + T));
            const V log_form = half * vlog(d_large ? q : one) - d;
            Rd = d_small ? Rd : log_form;
        }
        const V ade = Rd + d * T * (T / sd.tQ);
        gn = edge ? gn + two * m * ade : gn;
        g = near ? gn : g;
    }
    if (any(main)) {
        const V S = vsqrt(vm_safe * vpa_safe);
        const V w = v + S;
        const V wp = alpha * alpha / w;
        const V a1_arg = two * S / (sd.xP + wp);
        const V arg2 = -two * S / (sd.xQ - wp);
        const M arg2_ok = arg2 >= -half;
        const V A1 = vlog1p(main ? a1_arg : zero);
        V A2 = vlog1p((main & arg2_ok) ? arg2 : zero);
        const M edge_form = main & ~arg2_ok & (m > zero);
        if (any(edge_form)) {
            // xQ - w = m (1 + (cQ + v)/(sQ + S)): no cancellation near the contact edge
            const V near_edge = m * (one + (sd.cQ_plus_alpha + vm) / (sd.sQ + S));
            A2 = arg2_ok ? A2 : vlog(edge_form ? near_edge / (sd.xQ - wp) : one);
        }
        const V L = vlog1p(main ? (vm_safe + S) / alpha : zero);  // acosh(v/alpha)
        V gm = n * A1 - Real(2) * fr.one_minus_t * L;
        gm = (m > zero) ? gm + m * A2 : gm;
        g = main ? gm : g;
    }
    // Anything not finite (it should not happen) goes to the scalar function too.
    const V big = zero + std::numeric_limits<Real>::max();
    fallback |= active & ~((g >= -big) & (g <= big));
    scalar = fallback;
    return active ? g : zero;
}

/// g[i] = slip at xi[i], i < n (xi checked by the caller): the slip_lanes above and the scalar
/// positive_slip() for the lanes it leaves. The last n mod lanes points are computed in a
/// padded vector like the others, so that a point's value does not depend on its index or on
/// the vector width: every kernel returns the same values.
template <class Real>
FRETTING_BATCH_TARGET inline void slip_block(const slip_setup<Real>& k, const Real* xi,
                                             Real* out) noexcept {
    using V = typename lanes<Real>::V;
    using M = typename lanes<Real>::M;
    constexpr std::size_t w = lanes<Real>::n;
    const V xp = k.sign * load<V>(xi);
    M scalar;
    const V r = k.sign * slip_lanes(k, xp, scalar) / k.pi;
    store(out, r);
    if (any(scalar)) {
        for (std::size_t j = 0; j < w; ++j) {
            if (scalar[j]) {
                const Real x = xp[j];
                out[j] = k.sign * positive_slip<false>(k.frame, x).slip_pi / k.pi;
            }
        }
    }
}

template <class Real>
FRETTING_BATCH_TARGET inline void slip(const slip_setup<Real>& k, const Real* xi, Real* g,
                                       std::size_t n) noexcept {
    constexpr std::size_t w = lanes<Real>::n;
    if (k.full_slip) {  // eqn (17): the scalar function
        for (std::size_t i = 0; i < n; ++i)
            g[i] = k.sign * positive_slip<false>(k.frame, k.sign * xi[i]).slip_pi / k.pi;
        return;
    }
    std::size_t i = 0;
    for (; i + w <= n; i += w) slip_block(k, xi + i, g + i);  // loads before it stores: in place
    if (i < n) {                                              // tail: padded with the pad centre
        Real in[w] = {}, buffer[w];
        std::memcpy(in, xi + i, (n - i) * sizeof(Real));
        slip_block(k, in, buffer);
        std::memcpy(g + i, buffer, (n - i) * sizeof(Real));
    }
}

}  // namespace FRETTING_BATCH_TARGET_NS
}  // namespace FRETTING_BATCH_ABI
}  // namespace detail
}  // namespace fretting

#if defined(__clang__)
#pragma float_control(pop)
#else
#pragma GCC pop_options
#endif
