#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-only
"""Material constants for the scripts, read from the package's files in potentials/.

The scripts take the constants they compare against (moduli, densities,
strengths) from the same material files the simulations use, so that a
number lives in one place.  The format is that of potentials/*.ssph
(src/physics/material.h): "material <name>" ... "end" blocks of "<key> <value>".
"""
import os

POTENTIALS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "potentials")


def read(path):
    """{material name: {key: value text}} of a material file"""
    if not os.path.isabs(path) and not os.path.exists(path):
        path = os.path.join(POTENTIALS, path)
    mats, cur = {}, None
    with open(path) as f:
        for line in f:
            w = line.split("#", 1)[0].split()
            if not w:
                continue
            if w[0] == "material":
                cur = mats.setdefault(w[1], {})
            elif w[0] == "end":
                cur = None
            elif cur is not None:
                cur[w[0]] = w[1]
    return mats


def material(path, name):
    """the numeric keys of one material as floats (the names of its laws, eos and strength, stay text)"""
    m = read(path)[name]
    return {k: (v if k in ("eos", "strength", "fracture") else float(v)) for k, v in m.items()}


def elastic(m):
    """E, nu from the bulk and shear moduli of a linear-elastic material"""
    K, mu = m["bulk_modulus"], m["shear_modulus"]
    return 9 * K * mu / (3 * K + mu), (3 * K - 2 * mu) / (2 * (3 * K + mu))
