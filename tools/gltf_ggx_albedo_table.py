#!/usr/bin/env python3
"""Fits the directional albedo used by gltfGgxAlbedo (shaders/lib/gltf_brdf.glsl) and
ggxDirectionalAlbedo (host/oracle/gltf_brdf.cpp) and prints its 7 x 7 coefficients kFit[a][b]
(of T_a(2 r - 1) T_b(2 mu^(1/4) - 1), least squares weighted by 1 / E^2) and the worst relative
error at the nodes. The integral at the nodes: the directional albedo
E(mu, roughness) of the single-scattering GGX lobe with Fresnel 1 and height-correlated Smith
masking-shadowing, E = integral of D G2 / (4 mu n.l) n.l over the hemisphere = the mean of
G2 / G1(v) over microfacet normals drawn from the visible-normal distribution (Heitz 2018, JCGT
7(4)). Quadrature: the midpoint rule on a QUAD x QUAD grid of the sampler's unit square (the
oracle, host/oracle/gltf_brdf.cpp ggxDirectionalAlbedo, integrates the same rule in its own code).
Nodes: roughness i / (ROUGH - 1), mu (j + 0.5) / MU; alpha = roughness^2; E = 1 where alpha is
below the smooth cut 1e-3 (a mirror reflects everything)."""
import math

ROUGH, MU, QUAD = 32, 32, 64


def lam(a2, c):  # Smith Lambda for GGX, (sqrt(1 + a2 tan^2) - 1) / 2
    t2 = max(0.0, 1.0 - c * c) / (c * c)
    return (math.sqrt(1.0 + a2 * t2) - 1.0) / 2.0


def albedo(alpha, mu):
    if alpha < 1e-3:
        return 1.0
    a2 = alpha * alpha
    vx, vz = math.sqrt(max(0.0, 1.0 - mu * mu)), mu
    # stretched view direction and its frame (Heitz 2018, listing 1)
    sx, sz = alpha * vx, vz
    ln = math.hypot(sx, sz)
    sx, sz = sx / ln, sz / ln
    t1 = (0.0, 1.0, 0.0) if sx > 0.0 else (1.0, 0.0, 0.0)
    # t2 = cross(vh, t1) with vh = (sx, 0, sz)
    t2 = (0.0 * t1[2] - sz * t1[1], sz * t1[0] - sx * t1[2], sx * t1[1] - 0.0 * t1[0])
    lv = lam(a2, mu)
    total = 0.0
    for a in range(QUAD):
        for b in range(QUAD):
            u1, u2 = (a + 0.5) / QUAD, (b + 0.5) / QUAD
            r, phi = math.sqrt(u1), 2.0 * math.pi * u2
            p1, p2 = r * math.cos(phi), r * math.sin(phi)
            w = 0.5 * (1.0 + sz)
            p2 = (1.0 - w) * math.sqrt(max(0.0, 1.0 - p1 * p1)) + w * p2
            p3 = math.sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2))
            nx = p1 * t1[0] + p2 * t2[0] + p3 * sx
            ny = p1 * t1[1] + p2 * t2[1]
            nz = p1 * t1[2] + p2 * t2[2] + p3 * sz
            hx, hy, hz = alpha * nx, alpha * ny, max(0.0, nz)
            hl = math.sqrt(hx * hx + hy * hy + hz * hz)
            hx, hy, hz = hx / hl, hy / hl, hz / hl
            vh = vx * hx + vz * hz
            lz = 2.0 * vh * hz - vz
            if lz > 0.0:
                total += (1.0 + lv) / (1.0 + lv + lam(a2, lz))
    return total / (QUAD * QUAD)


def cheb(x, d):
    t = [1.0, x]
    for _ in range(2, d + 1):
        t.append(2.0 * x * t[-1] - t[-2])
    return t


def main(degree=6):
    pts = []
    for i in range(1, ROUGH):
        r = i / (ROUGH - 1)
        for j in range(MU):
            mu = (j + 0.5) / MU
            pts.append((r, mu, albedo(r * r, mu)))

    def feat(r, mu):
        tx, ty = cheb(2 * r - 1, degree), cheb(2 * mu ** 0.25 - 1, degree)
        return [tx[a] * ty[b] for a in range(degree + 1) for b in range(degree + 1)]

    n = (degree + 1) ** 2
    a_mat = [[0.0] * n for _ in range(n)]
    rhs = [0.0] * n
    for r, mu, e in pts:
        f, w = feat(r, mu), 1.0 / (e * e)
        for i in range(n):
            rhs[i] += w * f[i] * e
            for q in range(n):
                a_mat[i][q] += w * f[i] * f[q]
    for c in range(n):  # Gaussian elimination with partial pivoting
        piv = max(range(c, n), key=lambda k: abs(a_mat[k][c]))
        a_mat[c], a_mat[piv] = a_mat[piv], a_mat[c]
        rhs[c], rhs[piv] = rhs[piv], rhs[c]
        for k in range(c + 1, n):
            m = a_mat[k][c] / a_mat[c][c]
            for q in range(c, n):
                a_mat[k][q] -= m * a_mat[c][q]
            rhs[k] -= m * rhs[c]
    x = [0.0] * n
    for c in range(n - 1, -1, -1):
        x[c] = (rhs[c] - sum(a_mat[c][q] * x[q] for q in range(c + 1, n))) / a_mat[c][c]
    worst = max(abs(min(1.0, sum(c * f for c, f in zip(x, feat(r, mu)))) / e - 1) for r, mu, e in pts)
    print("// worst relative error at the nodes %.4f" % worst)
    for a in range(degree + 1):
        print("{" + ", ".join("%.9e" % x[a * (degree + 1) + b] for b in range(degree + 1)) + "},")


if __name__ == "__main__":
    main()
