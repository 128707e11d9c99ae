#!/usr/bin/env python3
"""Writes the seed corpora of the fuzzers: tests/fuzz/corpus (fuzz_public_api) and
tests/fuzz/corpus_gsl (fuzz_gsl_routes). Layout (fuzz_common.hpp, fuzz_public_api.cpp): the
first byte picks the entry (fuzz_public_api: low five bits modulo 15; bits 5-7 modulo 3 the
precision, 0 double, 1 float, 2 long double; fuzz_gsl_routes: modulo 6); every real argument is
a control byte and eight data bytes (control 0: the bits of the value, a long double takes two
more bytes of sign and exponent; 1: a uniform fraction of the valid range; 2: entry k of the
boundary table; 3: sign * 10^u over the decades of the type); a choice or a flag is one byte.

Seeds: for every entry and precision a few inputs of shaped valid arguments, plus the
reproducers of the findings listed in docs/robustness.md (named regression-*), each written so
that the harness reaches the same call."""
import base64
import os
import random
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
DOUBLE, FLOAT, LONG_DOUBLE = 0, 1, 2


def head(entry, precision=DOUBLE):
    return bytes([entry | (precision << 5)])


def shaped(u):  # control 1: fraction u of the valid range
    return bytes([1]) + struct.pack("<Q", min(int(u * 2**53), 2**53 - 1) << 11)


def edge(k):  # control 2: entry k of the boundary table
    return bytes([2]) + struct.pack("<Q", k)


def raw(x, precision=DOUBLE):  # control 0: the value itself
    if precision == FLOAT:
        return bytes([0]) + struct.pack("<f", x) + bytes(4)
    if precision == DOUBLE:
        return bytes([0]) + struct.pack("<d", x)
    raise ValueError("long double raw values: use raw_ld")


def raw_ld(mantissa, exponent, negative=False):
    """control 0 of a long double: 64-bit significand (integer bit explicit), biased exponent."""
    se = exponent | (0x8000 if negative else 0)
    return bytes([0]) + struct.pack("<Q", mantissa) + struct.pack("<H", se)


def decade(u, negative=False):  # control 3
    return bytes([3]) + struct.pack("<Q", (min(int(u * 2**53), 2**53 - 1) << 11) | (1 if negative else 0))


def byte(v):
    return bytes([v])


def ld_power_of_ten(e10):
    """The long double nearest 10^e10 as (significand, biased exponent), from Python integers."""
    from fractions import Fraction
    v = Fraction(10) ** e10
    e2 = v.numerator.bit_length() - v.denominator.bit_length()
    while Fraction(2) ** e2 > v:
        e2 -= 1
    while Fraction(2) ** (e2 + 1) <= v:
        e2 += 1
    m = round(v / Fraction(2) ** (e2 - 63))
    if m >= 2**64:
        m //= 2
        e2 += 1
    return m, e2 + 16383


public = {}
gsl = {}

# --- reproducers ---------------------------------------------------------------------------
# batch slip: the vector kernels and the scalar slip differ by 1 ulp (FMA contraction) at
# tau = 1 - 2^-52, beta/f = 1.3969838619232178e-09, xi[2] = 1.39e-309 (a subnormal); bounded by
# the condition of the slip at the point (check_batch_slip)
public["regression-batch-slip-condition"] = (
    head(7) + raw(0.99999999999999978) + raw(1.3969838619232178e-09) + byte(3)
    + byte(1) + raw(-0.61829230785369327) + byte(1) + raw(0.89227941036224356)
    + byte(1) + raw(1.3907898357746666e-309))
# shear near complete stick: q = 2 tau/pi at tau = 1e-200, beta/f = 0, xi = 0 (it underflowed
# to 0 when the margin was formed by squaring tau); float 1e-22 and 3.7e-23, long double 1e-2466
public["regression-shear-complete-stick"] = (
    head(1) + byte(0) + raw(0.0) + byte(0) + raw(1e-200) + raw(0.0) + raw(0.0) + raw(0.0) + raw(0.0))
for name, tau in (("1e-22", 1e-22), ("3.7e-23", 3.7e-23)):
    public["regression-shear-complete-stick-float-" + name] = (
        head(1, FLOAT) + byte(0) + raw(0.0, FLOAT) + byte(0) + raw(tau, FLOAT) + raw(0.0, FLOAT) * 4)
m, e = ld_power_of_ten(-2466)
public["regression-shear-complete-stick-long-double"] = (
    head(1, LONG_DOUBLE) + byte(0) + raw_ld(0, 0) + byte(0) + raw_ld(m, e) + raw_ld(0, 0) * 4)
# a stick zone on the validity limit: b = -0.2972750263513555, tau = validity_limit(b); its end
# was 1 ulp outside the contact and shear/slip refused it (entry 10 at the limit itself, then
# entry 1 mode 2 at the limit and at both neighbours)
public["regression-zone-on-validity-limit"] = head(10) + raw(-0.2972750263513555) + byte(0) + byte(4) + byte(0)
for k, name in ((3, "at"), (2, "below"), (4, "above")):
    public["regression-zone-on-validity-limit-" + name] = (
        head(1) + byte(2) + raw(-0.2972750263513555) + byte(0) + byte(0) + byte(k))
    public["regression-zone-on-validity-limit-negative-" + name] = (
        head(1) + byte(2) + raw(-0.2972750263513555) + byte(0) + byte(1) + byte(k))
for p in (FLOAT, LONG_DOUBLE):
    public["regression-zone-on-validity-limit-" + ("float" if p == FLOAT else "long-double")] = (
        head(10, p) + shaped(0.35) + byte(0) + byte(4) + byte(0))
# consistency_residual at eps = 1 + 2^-52, alpha = 1.4e-15 (inside the rounding slack of
# |eps| <= 1 - alpha): a NaN before |eps| <= 1 was required
public["regression-eps-above-one"] = (
    head(2) + raw(1.4e-15) + raw(1 + 2**-52) + shaped(0.5) + shaped(0.5) + edge(8))

# edge_slip_amplitude (long double, A = 1e-3926) at an f between f_min and f_max where
# tanh(pi |lambda|/2) rounds to 1: the zone was solved at a NaN limit (as found)
public["regression-inverse-tanh-rounds-to-one"] = base64.b64decode(
    "q/z+/w9gDQ0NDQ0NDQ0NDQ0NDQ0NDQ0NDQ0NDQ0NDQ0NDQ0NDQ0MDQ0NDQ0NJA18vlEAY0UAAABhRA==")

# friction_from_stick_width (long double, the same contact): the root finder looked an ulp
# below f_min, where tanh(pi |lambda|/2) rounding to 1 is refused before |Q| > f P (as found)
public["regression-inverse-tanh-rounds-to-one-below-f-min"] = base64.b64decode(
    "q/z+/w9gDQ0NDQ0NDQ0NAQAABg0NDQ0NDQ0NDQ0NDQ0NDQ0NDQ0MDQ0NDQ0kDQ18vkEAY0UAAABhRA==")

# the inverse problems with subnormal Q and P (double): tau = |Q|/(f P) steps over the whole
# valid band between two neighbouring f, no f is a load of the model (f_max came back below
# f_min); and two float loads whose bulk term cancels beta (lambda's rounding makes the amplitude
# non-monotone at the 43 eps level next to f = |Q|/P) (as found)
public["regression-inverse-empty-range"] = base64.b64decode(
    "eex5eXl5eXkxeXl5eZHDoGAC9wBVKKyvaaoAAAAweXl5kQEAAHl5eXl5eSYAhWUx")
public["regression-inverse-bulk-cancellation-amplitude"] = base64.b64decode(
    "KwEAKADuH23trQEAkC+3l6W/dQHVAFh1Rn+QCLlMAWJldGFA/xh6ubm5ubm5uTG5ubm5ubm5ubm5ubm5ublA")
public["regression-inverse-bulk-cancellation-range"] = base64.b64decode(
    "KwEAKADuH23trQEAkC+3l6VodQHVAFh1Rn+QCLlMAWJldGFA/xh6ubm5ubm5uTG5uTC5ubm5ubm5ubm5ubm5ubm5"
    "uZ4=")

# the amplitude slack of the harness where P A underflows even in binary128 (long double): the
# reference term must be formed as the library forms it (as found)
public["regression-inverse-bulk-slack-underflow"] = base64.b64decode(
    "SwB7/eEBACBpcwAAVXnx8qwg7v4EAAAALTDvsMIBeTEwXwAAAAAAbwAAAAAAAABlZAggciVuZyDw99ZwAFCdZZGG"
    "x8QBAIhAf73vsMIBA6DgTIBqJWIBQADYSHj0UYim")

# classify_cycle (float) where the reversal's tanh(pi |S|/2) rounds to 1 and the first
# loading's does not: lambda_too_large comes first, the harness expected first_loading_invalid
# (as found)
public["regression-boundary-cycle-reversal-limit-float"] = base64.b64decode(
    "KgEAAAAAQQCJje3///90Z/50GY0AZ0osAAAAjQ==")

# friction_from_stick_width (long double, A = 1e-3926, a range a few ulps wide): 1/y of the
# solver's root rounded an ulp above f_max (as found)
public["regression-inverse-root-above-f-max"] = base64.b64decode(
    "q/z+//Gf8vQNDQ0NDQ0NDQ0NDQ0NDQ0NDQ0NDQwNDQ0NDSQNDQ0MDQ0NDQMkDQ18vkEAY0UAAABhRA==")

# contact (long double) with Q = tau f P underflowing to -0 and a representable bulk term whose
# denominator f p0 A overflows: the harness's reference took the term as 0 (as found)
public["regression-contact-unloaded-bulk-term"] = base64.b64decode(
    "RgAAAAAAAAAAAP8gaXO1IG9Xa/MBAIiWKKvqBMYBBAAAAABgVna+8lnnAQC4ndiz1wToFgGQdQBJCFL4pgEAIMGJ"
    "q1TUFgEAMEjDdaxlVAF1dHNpZGUgdGhlIAEAAAAAAADXcmFuZ2Ug//////8AqToBAeExMIQAAAIBAIhtc9Dpnc8=")

# contact::specimen_stress at x = a = 5.96e180 m, y = 8.9e-304 m: y/a underflowed to the
# surface and the normalised function refused xi = 1 under its own name (as found)
public["regression-contact-stress-depth-underflow"] = base64.b64decode(
    "BhoaGhYaGhoaGhoaGhoaGhoaGhoaBwEAAIADAQEAMDMz+QAAd2UGBgYGBgYGBgYGBgYGBgYGBgYGBgYGBgYGBgYG"
    "KioqKioqKjIqKioqWyoqKioqKioqKioNABoaGhoaGhoaGhoaGhoaGhoaGhoaBwAwMzP5AAB3ZSAAAAAAAIADAQkA"
    "MDM3MzP+////AABmZjs=")

# friction_from_stick_width of the zone at f_min (float; Q = k P subnormal, 9e-44): the width,
# rounded just under the zone at f_min = |Q|/P rounded up, had no sign change to bracket and the
# root finder's unconverged midpoint (2 f_min) came back (the libFuzzer reproducer as found)
public["regression-inverse-width-below-f-min-float"] = base64.b64decode(
    "KwABAJA+IHJhbmdlIEXRNWluIHRoaXMgcHJlY2lzlW9uMBHBLwMBAPD5ZZqpP24JAAA5vwAAAAAAADl0eXBlX2luZm8r"
    "83lwZV9pbmZvK/MfAwIMAAAAAAAAAAIBACDxfiBpcyBvdXRzaWRlIHRoZSBhbGxvd2VkIHJhbmdlIEXRNWluIHRoaXMg"
    "cHJlY2lzaW9uMBHBLwMBAPD5ZZqpP24BAQDYHwRfxgACCQAAOb8AAAAAAAA5dHlwZV9pbmZvK/MfAwIMAB8AAAAAAAIB"
    "ACDxyk/3KAI=")

# the widest zone of a bounded range (double, A = 5.6e-311 subnormal, f_max = 0.21595): 1/(1/f_max)
# is an ulp under f_max where alpha is steep, no sign change was left and the midpoint came back
public["regression-inverse-width-at-f-max"] = base64.b64decode(
    "DQAAAH/8oewJnQJcXFxcXFxcXFxcAQAAAAAAAAADAQL//yADTAEAiCJDWg7A1wEAsF7vmwEAA0wBAIgiQ1oAF4Xq"
    "EhDVAQKB6jxhbmdlIAAAAAAAAAAAAAAAAAAAWbwBAQBo+p33eNLBAgEAEOyUqs4A3gABvELmWlm8AQEAaPqd93jS"
    "wQIBABDslKrOAN4AAbwA5IuClfCoAQIFIGlzIG91dHNpZGUgdGhlIGFsbG93ZWQgclAlQubNWbwBAQBo+p33Qe4C"
    "AQCAinbr+VbxAgEAsLb+2GEcrQABAKgCRLMELko=")

# a zone within an ulp of complete stick (double, alpha = 1 - 2^-53, f = 2.2e90): the search of
# the unbounded range ended on the root itself and that end was taken for f_min
public["regression-inverse-width-complete-stick"] = base64.b64decode(
    "CwEAELW6MA1jTAEAMIAnPVXz7QEAGLGXZVdr8wEAiJYoq+oExgEAAABgVna+8lnnAQC4ndiz1wToWwEAkHUWSVL4"
    "pgEAF8GJq1TUFgEAMEgldaxlVAEAoImPj7T6pAEAsAZOADn/LwEAiFm18xaz+gEAuNhjmCJz9kEAAH3ORt3X0joA"
    "2DNNngWhVAEAeA9q2Sqe6QEAwFKcnjAhWAEAKNuf76UZeQEAkBEmXiUCnwEA2E8W1pZXagIPAAAAqAAAAAEA0Diq"
    "15+uPAEAeAlXb8hlFgIIAAAAAAAAAA==")

# a steady cycle at the bulk limit with a tiny S (long double): the increment zone's subnormal
# lambda was not nudged inside the validity limit and solve_stick_zone refused it (as found)
public["regression-cycle-increment-subnormal-bulk"] = base64.b64decode(
    "TAMDQ6oNuywAAQAlIPIaiI6ikjECAQDAMfJ7wQMBO3RhdRrE+OJT")

# tangential_force_for_stick_width at width 0 with a subnormal f P (long double P = 2.5e-4932,
# a = 2.7e-4944): f P rounded exceeded the contact's exact |Q| <= f P (as found)
public["regression-inverse-full-slip-force-subnormal"] = base64.b64decode(
    "SwB7/eEBACBpcyBvdRMpJNBg7v4EAAAALTB5MTBfAAAAAABvAAAAAAAAAGlzICBhbGxvd2VkCCByJW5nIPD31v2j"
    "AQAKSwB7/aMBAAogBv/vBg==")

def raw_ld_of(x):
    """control 0 of the long double nearest the Python float x (every double is one)."""
    import math
    if x == 0:
        return raw_ld(0, 0, math.copysign(1.0, x) < 0)
    fr, ex = math.frexp(abs(x))
    return raw_ld(int(fr * 2**64), ex - 1 + 16383, x < 0)


def fatigue_seed(p, tau0, f, b, S=None, xi=None, x=None, y=0.1, scans=False, d_eps=True,
                 c=0.3, leading=False):
    """An input of fuzz_fatigue (entry 13): tau0 (None: 1 by the choice byte), S, beta/f = 0,
    f, b, the points xi and x (a value, or ('edge', -1 or 1, k ulps) a few ulps from an edge),
    y, the specimen and Fatemi-Socie constants shaped, then the scans and the crack."""
    r = (lambda v: raw(v, p)) if p != LONG_DOUBLE else raw_ld_of
    out = head(13, p)
    out += byte(0) if tau0 is None else byte(1) + (tau0 if isinstance(tau0, bytes) else r(tau0))
    out += byte(0) if S is None else byte(1) + r(S)
    out += byte(1)  # beta/f = 0
    out += r(f) + r(b)
    for v in (xi, x):
        if isinstance(v, tuple):
            out += byte(0) + byte(1 if v[1] > 0 else 0) + byte(4 + v[2])
        else:
            out += byte(1) + r(0.3 if v is None else v)
    out += r(y)
    out += shaped(0.8) + byte(0) + shaped(0.4) + shaped(0.3)  # nu, plane strain, k, sigma_y
    if not scans:
        return out + byte(1)
    out += byte(0)  # the scans and the crack
    out += byte(0) + byte(1) if d_eps else byte(1) + shaped(0.01)
    out += shaped((c - 1e-3) / (2 - 1e-3)) + byte(1 if leading else 0)
    return out


# edge asymptotes near complete stick (alpha rounds to 1): +-inf before; tau0 = 2.65e-309
# (double), 1e-20 (float), 1e-4900 (long double); the scans at d = epsilon and the crack too
public["regression-fatigue-edge-complete-stick"] = fatigue_seed(DOUBLE, 2.65e-309, 0.5, 0.25,
                                                                scans=True)
public["regression-fatigue-edge-complete-stick-float"] = fatigue_seed(FLOAT, 1e-20, 0.5, -0.25,
                                                                      scans=True)
m, e = ld_power_of_ten(-4900)
public["regression-fatigue-edge-complete-stick-long-double"] = fatigue_seed(
    LONG_DOUBLE, raw_ld(m, e), 0.5, 0.25, scans=True)
# the crack near complete stick: cycle_min.K_II above cycle_max.K_II (long double tau0 =
# 1e-4803, f = 1.23613, b = 0.686616, c = 0.824576, leading edge)
m, e = ld_power_of_ten(-4803)
public["regression-fatigue-crack-complete-stick"] = fatigue_seed(
    LONG_DOUBLE, raw_ld(m, e), 1.23613, 0.686616, scans=True, d_eps=False, c=0.824576,
    leading=True)
# the surface extremes over the cycle and Ruiz an ulp from the leading edge (tau0 = 1,
# S = -0.5): -inf, +inf before
for p, pname in ((DOUBLE, ""), (FLOAT, "-float"), (LONG_DOUBLE, "-long-double")):
    public["regression-fatigue-extremes-next-to-edge" + pname] = fatigue_seed(
        p, None, 0.5, 0.0, S=-0.5, xi=("edge", -1, 1), x=("edge", -1, 1))
# Ruiz's q_peak near complete stick next to the trailing edge (double tau0 = 2.41e-8, xi = 1 -
# 3 ulp): 1.35 > f p0 from the rounded ends of the increment zones (the libFuzzer input as found)
public["regression-fatigue-ruiz-shear-complete-stick"] = base64.b64decode(
    "Ddopsv2Io2cAAAAAAAAAAAAAAAAAAAAAAAAACgAAAAAAAIJbKoKtjzT1bfPI2l0A07OJvbJWvGRJD4zAaogOtOK//d8h"
    "w+5qPwcuEiBpcyBvdXRzaWRlIHRoZSBhbGxvd2VkIHJhbmdlIA==")
# contact_cycle far from a small contact (float x = -1e38, a = 0.01): refused by the inner
# cycle_fatigue::stress as xi = -inf before; then the scans at d = a epsilon
public["regression-contact-cycle-far-field"] = (
    head(14, FLOAT) + byte(1) + shaped(0.01) + raw(0.01, FLOAT) + raw(0.5, FLOAT) + raw(0.5, FLOAT)
    + shaped(0.5) + shaped(0.5) + byte(1) + byte(0) + shaped(0.5) + raw(-1e38, FLOAT)
    + raw(1e-3, FLOAT) + byte(0) + byte(0) + byte(1))

# --- shaped valid arguments for every entry and precision ------------------------------------
rng = random.Random(17)
names = ["materials", "stick_zone", "alpha_eps", "shear_forms", "full_slip", "worn_profile",
         "contact", "batch", "specimen_stress", "crack", "validity_boundary", "inverse", "cycle",
         "fatigue", "contact_cycle"]
for entry, name in enumerate(names):
    for p, pname in ((DOUBLE, "double"), (FLOAT, "float"), (LONG_DOUBLE, "long_double")):
        for k in range(2):
            body = bytearray()
            for _ in range(24):
                # a choice/flag byte, then a shaped real; the harness reads them in its own order
                body += byte(rng.randrange(4)) if k == 0 else b""
                body += shaped(rng.random()) if rng.random() < 0.85 else edge(rng.randrange(16))
            public[f"{name}_{pname}_{k}"] = head(entry, p) + bytes(body)
public["stick_zone_nan"] = head(1) + byte(0) + raw(0.1) + byte(0) + raw(float("nan"))
public["batch_inf"] = head(7) + shaped(1.0) + shaped(0.5) + byte(3) + byte(1) + shaped(0.2) + byte(1) + raw(float("inf")) + byte(1) + shaped(0.4)
public["worn_profile_denormal"] = head(5) + raw(5e-324) + decade(0.99, True)

# --- fuzz_gsl_routes ----------------------------------------------------------------------------
gsl_names = ["stick_zone_route", "quadratures", "slip_routes", "stress_route", "inverse_routes", "cycle_route"]
for entry, name in enumerate(gsl_names):
    for k in range(3):
        body = bytearray()
        for _ in range(12):
            body += byte(rng.randrange(4))
            body += shaped(rng.random())
        gsl[f"{name}_{k}"] = bytes([entry]) + bytes(body)
# the stress route on the validity limit (eqn9_shear took the square root of a negative
# radicand): beta/f = -0.98699, bulk term -0.49490, tau = -validity_limit
gsl["regression-stress-route-on-validity-limit"] = (
    bytes([3]) + byte(2) + raw(-0.986990114624595626935) + byte(1) + raw(-0.494901661837430228985)
    + raw(0.0) + byte(0) + byte(1) + raw(0.811803395490984791572) + raw(0.5) + raw(0.679792844175408861318)
    + byte(1) + raw(-1.0))

# gsl::shear_route_gaps with a near-side gap of 3.9e-32 (beta/f = 1, tau = -(validity_limit +
# 1 ulp), t = 0.89): QAWC over the whole zone failed, GSL_ESING (as found)
gsl["regression-shear-route-gaps-near-singularity"] = base64.b64decode(
    "6+KmWAACAG17n/Lipljx8fHx8fHx8fHx8fHx8fHx8fEAAgAAAADZcMLvPwEAAA==")

# eqn (8) by gsl::shear_route next to the edge (lambda = -2.439, tau 1.3e-6 (1 - L) above the
# limit, near-side gap 1.5e-16): the rounding of (alpha, eps) leaves the gap its absolute error,
# route - closed form 2.3e-8 (the libFuzzer input as found; out of the checked domain since)
gsl["regression-shear-route-gap-rounding"] = base64.b64decode(
    "AQEtAHgLcJ9VzgP9AQDAIXfZo2gA9aB4AQAsFgAAAGM1YKZYAAEAJwK3XAEAYA68")

# the stress quadrature on the validity limit (lambda = -1.3073, gap 4e-17, xi = 1, y = 4.6e-5):
# route - closed form 7e-7, moving erratically with the gap's rounding (as found)
gsl["regression-stress-route-gap-rounding"] = base64.b64decode(
    "b3ZlcmZsb3dtVCwAAQABAGBgAACG+v6BKgMBALgvkY96uJSkAwEAyMDNS/zR4IICAQCNEQEAGMCLKNQ=")

# the core's and GSL's f_max 4 ulps apart (the validity rule is not monotone in f at the ulp
# level): an amplitude at the core's f_max below the GSL range's lower end (as found)
gsl["regression-inverse-f-max-ulps"] = base64.b64decode(
    "BAEBAAAh6zJtaW4gdC5oaXMgcHJlY2lzaW9uAQAADTqnsNaSIJkeAGBgAABNHUv66esxbWluIHQuaAI=")

# the slip routes at an end of the stick zone with the default tolerance (gsl_error GSL_ESING,
# GSL_EROUND: a double s = 1 - v did not resolve the kernel's pole at X = 1 + 1e-17): load mode 0,
# beta/f = -1.7744, tau = 0.99249, xi at the lower, then the upper end, epsabs = 0
for which, name in ((1, "lower"), (0, "upper")):
    gsl[f"regression-slip-route-zone-end-{name}"] = (
        bytes([2]) + byte(0) + raw(-1.7744013051756524) + byte(0) + raw(0.99248545234093988)
        + byte(1) + byte(which) + byte(0))

# the slip gradient 1e-11 from the stick-zone end next to a tiny gap (load mode 0, beta/f =
# 1.356, tau = -0.97215, gap 2.3e-10, xi = 0.99999999977997955, the default tolerance): route and
# closed form took the distance from the end from the rounded eps, alpha (1.5e-8 apart, each 7e-8
# from the exact gradient)
gsl["regression-slip-gradient-tiny-gap"] = (
    bytes([2]) + byte(0) + raw(1.356) + byte(0) + raw(-0.9721537360188004) + byte(0)
    + raw(0.99999999977997955) + byte(0))

# eqn (12) by quadrature at full slip next to an edge (alpha = 0, eps = -1: the centred
# logarithm was 0/0, gsl_error GSL_EBADFUNC), as the argument check's second call
gsl["regression-force-quadrature-full-slip-edge"] = (
    bytes([1]) + byte(0) + raw(0.1) + byte(0) + raw(0.5) + raw(0.3) + raw(0.0) + raw(-1.0))

# the stress quadrature at tiny depths (gsl_error GSL_EDIVERGE: values near the underflow
# threshold) and next to complete stick (GSL_EROUND: the cusps of eqn (9) at the zone's ends)
gsl["regression-stress-route-depth-1e-302"] = (
    bytes([3]) + byte(0) + raw(-0.986990114624595626935) + byte(1) + raw(-0.494901661837430228985)
    + raw(-0.98116083562933476) + raw(0.6) + raw(0.3) + raw(1e-302) + byte(0))
gsl["regression-stress-route-depth-1e-174"] = (
    bytes([3]) + byte(0) + raw(-0.11) + byte(0) + raw(0.5) + raw(0.6) + raw(2.0) + raw(1e-174)
    + byte(0))
gsl["regression-stress-route-near-complete-stick"] = (
    bytes([3]) + byte(0) + raw(-0.0) + byte(1) + raw(4.91595029721664587121e-151)
    + raw(0.000686705452093594459484) + raw(0.0500000000001108446668)
    + raw(-0.207847595203993762425) + raw(2.37270944571719599736) + byte(0))

# eqn (8) from the gaps next to the zone's end nearer to an edge (shear_route from (alpha, eps)
# is off there by 4.4e-9 at t = 1 - 1e-8) and on the validity limit (gap 0: GSL_ESING of the
# QAWC until its log-singular end was split off)
gsl["regression-shear-route-gaps-upper-end"] = (
    bytes([1]) + byte(0) + raw(-0.1855) + byte(0) + raw(0.2835) + raw(1 - 1e-8) + raw(0.5)
    + raw(0.1))
gsl["regression-shear-route-gaps-on-limit"] = (
    bytes([1]) + byte(0) + raw(1.96287878327507980813) + byte(1) + raw(0.458868541719737343954)
    + raw(0.999007707558114521618) + raw(0.860111441002743504214) + raw(0.5) + raw(0.1))

# the stress quadrature from the gaps on the validity limit (load mode 2: tau = L exactly;
# lambda = -1.3073, f = 1.14, xi = 0.99, y = 1e-4)
gsl["regression-stress-route-gaps-on-limit"] = (
    bytes([3]) + byte(2) + raw(-1.3073469480171358) + byte(0) + raw(0.5) + byte(0) + byte(0)
    + raw(1.14) + raw(0.99) + raw(1e-4) + byte(0))

# the cycle route's steady unloading on a stick zone other than the closed form's, the same
# state (the traction at the friction limit, no slip increment, on [0.0517475, 0.0530835])
gsl["regression-cycle-route-degenerate-zone"] = (
    bytes([5]) + raw(0.999984932999331110892) + byte(1) + raw(-0.0364728055283152219346) + byte(1)
    + raw(-0.5) + raw(0.5) + raw(0.3))

for directory, seeds in (("corpus", public), ("corpus_gsl", gsl)):
    path = os.path.join(HERE, directory)
    os.makedirs(path, exist_ok=True)
    for f in os.listdir(path):
        os.remove(os.path.join(path, f))
    for name, data in seeds.items():
        with open(os.path.join(path, name), "wb") as f:
            f.write(data)
    print(f"{len(seeds)} seeds in {path}")
