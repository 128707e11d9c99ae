#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_public_api (tests/fuzz/corpus): one small file per entry
point, with valid shaped arguments (control byte 1: uniform in the valid range; 2: a boundary
value), plus raw NaN / infinity / denormal arguments. Layout: see fuzz_public_api.cpp."""
import os
import struct

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def shaped(u):  # control 1, fraction u of the valid range
    return bytes([1]) + struct.pack("<Q", min(int(u * 2**53), 2**53 - 1) << 11)


def edge(k):  # control 2, entry k of the boundary table
    return bytes([2]) + struct.pack("<Q", k)


def raw(x):  # control 0, the double itself
    return bytes([0]) + struct.pack("<d", x)


def decade(u, negative=False):  # control 3, sign * 10^(-300 + 600 u)
    return bytes([3]) + struct.pack("<Q", (min(int(u * 2**53), 2**53 - 1) << 11) | (1 if negative else 0))


seeds = {
    "materials": bytes([0]) + shaped(0.2) + shaped(0.8) + shaped(0.1) + shaped(0.83) + b"\x00",
    "materials_plane_stress_edges": bytes([0]) + edge(0) + edge(1) + edge(5) + edge(4) + b"\x01",
    "stick_zone_table1": bytes([1]) + shaped(0.95) + shaped(0.467) + b"\x00" + shaped(0.1) * 6,
    "stick_zone_full_slip_bulk": bytes([1]) + edge(1) + shaped(0.3) + b"\x01" + shaped(0.6) + shaped(0.02) * 6,
    "stick_zone_nan": bytes([1]) + raw(float("nan")) + raw(0.1) + b"\x00",
    "alpha_eps": bytes([2]) + shaped(0.4) + shaped(0.6) + shaped(0.5) + shaped(0.5) + edge(8),
    "shear_forms": bytes([3]) + shaped(0.5) + shaped(0.7) + shaped(0.9) + shaped(0.4) + shaped(0.5),
    "full_slip": bytes([4]) + shaped(0.3) + edge(0),
    "worn_profile_denormal": bytes([5]) + raw(5e-324) + decade(0.99, True),
    "contact": bytes([6]) + b"\x00" + shaped(0.5) + shaped(0.3) + shaped(0.5) + shaped(0.3)
    + shaped(0.4) + shaped(0.9) + b"\x01" + shaped(0.5) + shaped(0.2) + shaped(0.9),
    "contact_materials": bytes([6]) + b"\x01" + shaped(0.5) + shaped(0.3) + shaped(0.5)
    + shaped(0.3) + shaped(0.4) + shaped(0.95) + b"\x00" + shaped(0.9) + shaped(0.87)
    + shaped(0.3) + shaped(0.88) + shaped(0.1) + shaped(0.9),
    "batch": bytes([7]) + shaped(0.9) + shaped(0.4) + bytes([9]) + b"".join(shaped(i / 8) for i in range(9)),
    "batch_inf": bytes([7]) + shaped(1.0) + shaped(0.5) + bytes([3]) + shaped(0.2) + raw(float("inf")) + shaped(0.4),
    "specimen_stress": bytes([8]) + shaped(0.9) + shaped(0.467) + shaped(0.3) + shaped(0.4) + shaped(0.1) + shaped(0.5),
    "specimen_stress_edge": bytes([8]) + shaped(0.9) + shaped(0.467) + shaped(0.3) + edge(8) + edge(2) + shaped(0.5),
    "crack": bytes([9]) + shaped(0.9) + shaped(0.467) + shaped(0.3) + shaped(0.01) + shaped(0.5),
}

os.makedirs(HERE, exist_ok=True)
for name, data in seeds.items():
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)
print(f"{len(seeds)} seeds in {HERE}")
