#!/usr/bin/env python3
"""Writes shaders/shared/spectral_tables.h, the data of the spectral kernel (docs/spectral.md):
CIE 1931 2-degree colour matching functions, the D65 illuminant and three reflectance basis
spectra S_r, S_g, S_b at 5 nm from 360 to 830 nm, and the XYZ -> linear sRGB matrix.

Data: CIE 1931 2-degree observer (1 nm table, read at 5 nm) and CIE D65 (the CIE D-series at the
D65 chromaticity, which reproduces the CIE D65 table 300-830 nm) from the PyPI package
colour-science. Between nodes every table is linear: that is what the kernel and the oracle
interpolate, so every integral here is taken of the linear interpolants (Simpson per 5 nm interval,
exact for the product of three linear functions).

Normalisation (docs/spectral.md): ILLUMINANT = D65 / N with N chosen so that the integral of
ybar * ILLUMINANT is 1; a radiance spectrum L converts by XYZ = integral L * cmf d(lambda) (nm)
and rgb = XYZ_TO_RGB * XYZ. XYZ_TO_RGB is the IEC 61966-2-1 matrix with its rows scaled (by at
most a few 1e-4) so that the tabulated illuminant maps to rgb (1, 1, 1) exactly.

Basis: Mallett & Yuksel 2019, "Spectral Primary Decomposition for Rendering with sRGB
Reflectance" (EGSR): the smoothest (least squared first differences) non-negative S_r, S_g, S_b
with S_r + S_g + S_b = 1 whose colours under the illuminant are the unit rgb vectors, so that
reflectance(lambda) = r S_r + g S_g + b S_b round-trips exactly and lies in [0, 1] for rgb in
[0, 1]^3. Solved here as a small quadratic programme (scipy SLSQP).

  build/spectral-venv/bin/python tools/make_spectral_tables.py > shaders/shared/spectral_tables.h
  (venv: python3 -m venv build/spectral-venv && build/spectral-venv/bin/pip install numpy scipy
  colour-science)
"""
import sys
import warnings

import numpy as np
from scipy.optimize import minimize

warnings.filterwarnings("ignore")
import colour  # noqa: E402
from colour.colorimetry import sd_CIE_illuminant_D_series  # noqa: E402

LMIN, LMAX, STEP = 360, 830, 5
LAM = np.arange(LMIN, LMAX + 1, STEP, dtype=float)
N = len(LAM)


def simpson_weights(f, g):
    """Weights w (N) with sum(w * h) = integral of lerp(f) lerp(g) lerp(h) over [LMIN, LMAX]."""
    w = np.zeros(N)
    for j in range(N - 1):
        fm, gm = 0.5 * (f[j] + f[j + 1]), 0.5 * (g[j] + g[j + 1])
        # Simpson on [j, j+1]: (STEP / 6) (F0 + 4 Fm + F1); h's midpoint is (h_j + h_{j+1}) / 2.
        w[j] += STEP / 6.0 * (f[j] * g[j] + 2.0 * fm * gm)
        w[j + 1] += STEP / 6.0 * (f[j + 1] * g[j + 1] + 2.0 * fm * gm)
    return w


def main():
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    cmf = np.array([cmfs[l] for l in LAM])  # N x 3
    xy = colour.temperature.CCT_to_xy_CIE_D(6500.0 * 1.4388 / 1.4380)
    d65 = sd_CIE_illuminant_D_series(xy)
    illum = np.array([d65[l] for l in LAM])
    one = np.ones(N)
    illum = illum / (simpson_weights(cmf[:, 1], one) @ illum)
    # W[c] . rho = XYZ component c of reflectance rho under the illuminant.
    W = np.array([simpson_weights(cmf[:, c], illum) for c in range(3)])
    white = W @ one
    m = np.array(colour.RGB_COLOURSPACES["sRGB"].matrix_XYZ_to_RGB, dtype=float)
    rowScale = 1.0 / (m @ white)
    m = m * rowScale[:, None]
    A = m @ W  # rgb of a reflectance
    # Unknowns: S_r, S_g (S_b = 1 - S_r - S_g).
    D = np.diff(np.eye(N), axis=0)
    Q = D.T @ D

    def objective(x):
        r, g = x[:N], x[N:]
        b = 1.0 - r - g
        return r @ Q @ r + g @ Q @ g + b @ Q @ b

    def gradient(x):
        r, g = x[:N], x[N:]
        b = 1.0 - r - g
        return np.concatenate([2 * Q @ r - 2 * Q @ b, 2 * Q @ g - 2 * Q @ b])

    cons = [
        {"type": "eq", "fun": lambda x: A @ x[:N] - np.array([1.0, 0.0, 0.0]),
         "jac": lambda x: np.hstack([A, np.zeros((3, N))])},
        {"type": "eq", "fun": lambda x: A @ x[N:] - np.array([0.0, 1.0, 0.0]),
         "jac": lambda x: np.hstack([np.zeros((3, N)), A])},
        {"type": "ineq", "fun": lambda x: 1.0 - x[:N] - x[N:],
         "jac": lambda x: np.hstack([-np.eye(N), -np.eye(N)])},
    ]
    x0 = np.full(2 * N, 1.0 / 3.0)
    res = minimize(objective, x0, jac=gradient, method="SLSQP", constraints=cons,
                   bounds=[(0.0, 1.0)] * (2 * N), options={"maxiter": 2000, "ftol": 1e-15})
    if not res.success:
        sys.exit("make_spectral_tables: QP did not converge: " + res.message)
    r = np.clip(res.x[:N], 0.0, 1.0)
    g = np.clip(res.x[N:], 0.0, 1.0)
    b = np.clip(1.0 - r - g, 0.0, 1.0)
    basis = np.stack([r, g, b], axis=1)
    # Round to float, then report the round trip of the float tables (what the header holds).
    basis32 = basis.astype(np.float32).astype(float)
    cmf32, illum32 = cmf.astype(np.float32).astype(float), illum.astype(np.float32).astype(float)
    W32 = np.array([simpson_weights(cmf32[:, c], illum32) for c in range(3)])
    m32 = m.astype(np.float32).astype(float)
    trip = m32 @ W32 @ basis32
    err = np.abs(trip - np.eye(3)).max()
    sys.stderr.write(f"make_spectral_tables: basis rgb round trip worst {err:.3g}, "
                     f"row scales {rowScale}, min {basis.min():.3g} max {basis.max():.3g}\n")

    def table(name, values, per):
        out = [f"CURTAIN_FLOAT_TABLE({name}, {len(values)})"]
        for j in range(0, len(values), per):
            out.append("    " + ", ".join(f"{v:.9g}" for v in values[j:j + per]) + ",")
        out[-1] = out[-1].rstrip(",")
        out.append("CURTAIN_TABLE_END;")
        return "\n".join(out)

    print("// GENERATED by tools/make_spectral_tables.py: do not edit. Data: CIE 1931 2-degree colour")
    print("// matching functions and CIE D65 (D-series at 6504 K) from the PyPI package colour-science")
    print(f"// {colour.__version__}; basis spectra solved by the tool (Mallett & Yuksel 2019 spectral primary")
    print("// decomposition). Every table is sampled at 5 nm from 360 nm and linear between nodes")
    print("// (docs/spectral.md gives the normalisations).")
    print("#ifndef CURTAIN_SHARED_SPECTRAL_TABLES_H")
    print("#define CURTAIN_SHARED_SPECTRAL_TABLES_H")
    print('#include "bridge.h"')
    print("CURTAIN_BEGIN_SHARED")
    print("CURTAIN_CONST(float, SPECTRAL_LAMBDA_MIN, 360.0f);  // nm, first node")
    print("CURTAIN_CONST(float, SPECTRAL_LAMBDA_MAX, 830.0f);  // nm, last node")
    print("CURTAIN_CONST(float, SPECTRAL_LAMBDA_STEP, 5.0f);   // nm between nodes")
    print(f"CURTAIN_CONST(uint, SPECTRAL_NODES, {N}u);")
    print("// CIE 1931 xbar, ybar, zbar interleaved (3 per node).")
    print(table("SPECTRAL_CMF", cmf32.reshape(-1), 6))
    print("// D65 scaled so that the integral of ybar * SPECTRAL_ILLUMINANT d(lambda in nm) is 1.")
    print(table("SPECTRAL_ILLUMINANT", illum32, 6))
    print("// Reflectance basis S_r, S_g, S_b interleaved (3 per node); they sum to 1 at every node.")
    print(table("SPECTRAL_BASIS", basis32.reshape(-1), 6))
    print("// XYZ -> linear sRGB, row-major: IEC 61966-2-1 with rows scaled so the illuminant gives (1,1,1).")
    print(table("SPECTRAL_XYZ_TO_RGB", m32.reshape(-1), 3))
    print("CURTAIN_END_SHARED")
    print("#endif")


if __name__ == "__main__":
    main()
