#!/usr/bin/env python3
"""The towed cylinder's pressure drag from a run directory's ParaView files, three ways, as an
independent check of the loads in `series.csv` (docs/validation.md, "Towed cylinder").

    python3 scripts/cylinder-surface-loads.py RUN_DIR NX FIRST LAST

RUN_DIR holds fluid_NNNNN.vtu and cylinder_NNNNN.vtu (delfin run/validate cylinder), NX is
D/Δx, FIRST..LAST the output indices to average (t = index × output_interval). For each output:

- surface: the fluid pressure interpolated at 72 points on the cylinder's surface, by a Shepard
  mean and by a weighted linear least-squares fit (Wendland C2, h = 2Δx, fluid only), then
  Cd_p = −2 ∮ p n_x dS (the tow is in +x);
- pairs: the pair sum of docs/theory.md §12.1, Σ_i Σ_g (m_i/ρ_i)(p_i + p_g) ∇_i W_ig V_g (ghost
  volume Δx²), with and without the ghosts' support-weighted mean pressure p̄ removed, and the
  geometric factor −2 Σ_i Σ_g (m_i/ρ_i) ∇_i W_ig V_g, which a uniform pressure multiplies;
  and the change of Cd if min(p̄, 0) is also removed from the pairs with p_i ≥ 0 (the
  difference between removing it from every pair and from the pairs under TIC only).

Needs numpy. Reads the VTU files with its own parser (raw appended data, UInt64 headers), so
it is independent of delfin's writer.
"""
import sys

import numpy as np

from vtu import read_vtu


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    run, nx, first, last = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
    dx = 1.0 / nx
    h = 2.0 * dx
    sigma = 7.0 / (4.0 * np.pi * h * h)
    radius = 0.5
    angles = np.arange(72) * 2.0 * np.pi / 72
    rows = []
    for k in range(first, last + 1):
        ghosts = read_vtu(f"{run}/cylinder_{k:05d}.vtu")
        fluid = read_vtu(f"{run}/fluid_{k:05d}.vtu")
        xg = ghosts["Points"][:, :2]
        pg = ghosts["pressure"]
        centre = xg.mean(axis=0)
        xf = fluid["Points"][:, :2]
        near = np.hypot(*(xf - centre).T) < radius + 3.0 * h
        xf, pf, rho = xf[near], fluid["pressure"][near], fluid["density"][near]
        # surface interpolation
        shepard, linear = [], []
        for a in angles:
            xs = centre + radius * np.array([np.cos(a), np.sin(a)])
            d = xf - xs
            q = np.hypot(d[:, 0], d[:, 1]) / h
            m = q < 2.0
            w = (1.0 - q[m] / 2.0) ** 4 * (2.0 * q[m] + 1.0)
            shepard.append((w * pf[m]).sum() / w.sum())
            a_mat = np.c_[np.ones(m.sum()), d[m]] * np.sqrt(w)[:, None]
            linear.append(np.linalg.lstsq(a_mat, pf[m] * np.sqrt(w), rcond=None)[0][0])
        ds = 2.0 * np.pi / 72 * radius

        def surface_cd(p):
            return 2.0 * (np.asarray(p) * np.cos(angles)).sum() * ds

        # pair sums
        r = xf[:, None, :] - xg[None, :, :]
        dist = np.hypot(r[..., 0], r[..., 1])
        q = dist / h
        inside = q < 2.0
        factor = np.where(inside, sigma * (-5.0 * q) * (1.0 - q / 2.0) ** 3 / h
                          / np.maximum(dist, 1e-300), 0.0)
        geometry = ((dx * dx / rho)[:, None] * factor * dx * dx)[..., None] * r
        pairs = ((pf[:, None] + pg[None, :])[..., None] * geometry).sum(axis=(0, 1))
        s = geometry.sum(axis=(0, 1))
        support = np.where(inside, sigma * (1.0 - q / 2.0) ** 4 * (2.0 * q + 1.0), 0.0).sum(0)
        p_bar = (support * pg).sum() / support.sum()
        # the part of the removal that falls on pairs whose fluid particle has p_i ≥ 0
        s_pos = geometry[pf >= 0.0].sum(axis=(0, 1))
        rows.append((surface_cd(shepard), surface_cd(linear), -2.0 * pairs[0],
                     -2.0 * (pairs[0] - 2.0 * p_bar * s[0]), p_bar, -2.0 * s[0],
                     -2.0 * (-2.0 * min(p_bar, 0.0) * s_pos[0])))
    m = np.array(rows).mean(axis=0)
    print(f"outputs {first}..{last} of {run} (D/Δx = {nx}), means:")
    print(f"  Cd_p, surface, Shepard             {m[0]:.4f}")
    print(f"  Cd_p, surface, linear fit          {m[1]:.4f}")
    print(f"  Cd_p, pairs                        {m[2]:.4f}")
    print(f"  Cd_p, pairs with p̄ removed         {m[3]:.4f}")
    print(f"  surface pressure p̄                 {m[4]:.4f}")
    print(f"  geometric factor −2 Σ V_i V_g ∂xW  {m[5]:.4f}")
    print(f"  Cd: min(p̄, 0) removed from the p_i ≥ 0 pairs, less not  {m[6]:.4f}")


if __name__ == "__main__":
    main()
