#!/usr/bin/env python3
"""The rigid foil's pressure drag from a run directory's ParaView files, as an independent check
of the pair loads in `series.csv` (docs/validation.md, "Rigid foil at zero incidence").

    python3 scripts/foil-surface-loads.py RUN_DIR NX FIRST LAST

RUN_DIR holds fluid_NNNNN.vtu and foil_NNNNN.vtu (`delfin run foil` with snapshots), NX is c/Δx, FIRST..LAST the output indices to average. For each output:

- surface: the fluid pressure at 2 × 100 points on the NACA0012 surface (cosine-spaced in the
  chord, each side seeing only the fluid on its own side of the centre line, as the pair
  exclusion does), by a Shepard mean and by a weighted linear least-squares fit (Wendland C2,
  h = 2Δx), then Cd_p = 2 ∮ p n_x ds (the tow is in +x, so n_x > 0 faces it);
- pairs: the pair sum Σ_i Σ_g (m_i/ρ_i)(p_i + p_g) ∇_i W_ig V_g (docs/theory.md §12.1; the
  ghost's volume Δx², the fluid's mass ρ0 Δx²) over the pairs of each side's ghosts with the
  fluid on that side, with and without the ghosts' support-weighted mean pressure p̄ removed,
  and the geometric factor −2 Σ_i Σ_g V_i V_g ∂_x W_ig that a uniform pressure multiplies.
  The pair sum should reproduce the run's own pressure part to a few per cent (the pairs of
  fluid behind the tail, which see both sides, are taken by side here); the ghosts are told
  apart by side by their order (the upper side's first, `swimmer/geometry.rs`).

Needs numpy. Reads the VTU files with its own parser (raw appended data, UInt64 headers), so
it is independent of delfin's writer.
"""
import sys

import numpy as np

from vtu import read_vtu

A = [0.2969, -0.1260, -0.3516, 0.2843, -0.1015]


def half_thickness(s):
    return 0.6 * (A[0] * np.sqrt(s) + s * (A[1] + s * (A[2] + s * (A[3] + s * A[4]))))


def slope(s):
    s = np.clip(s, 1e-9, 1.0)
    return 0.6 * (0.5 * A[0] / np.sqrt(s) + A[1] + s * (2 * A[2] + s * (3 * A[3] + s * 4 * A[4])))


def wendland(q, h):
    return np.where(q < 2.0, 7.0 / (4.0 * np.pi * h * h) * (1 - q / 2) ** 4 * (2 * q + 1), 0.0)


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    run, nx, first, last = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
    dx = 1.0 / nx
    h = 2.0 * dx
    sigma = 7.0 / (4.0 * np.pi * h * h)
    # cosine-spaced chord stations (panel mid-points) and their panel lengths along ξ
    edges = 0.5 * (1 - np.cos(np.linspace(0.0, np.pi, 101)))
    s = 0.5 * (edges[1:] + edges[:-1])
    dxi = np.diff(edges)
    yt, dyt = half_thickness(s), slope(s)
    rows = []
    bins = np.array([0.0, 0.02, 0.1, 0.3, 0.7, 0.9, 1.0, 10.0])
    binned = np.zeros((2, len(bins) - 1))
    for k in range(first, last + 1):
        ghosts = read_vtu(f"{run}/foil_{k:05d}.vtu")
        fluid = read_vtu(f"{run}/fluid_{k:05d}.vtu")
        xg, pg = ghosts["Points"][:, :2], ghosts["pressure"]
        # the ghosts in id order: the upper side's first, then as many of the lower side's
        order = np.argsort(ghosts["id"])
        xg, pg = xg[order], pg[order]
        xf, pf, rho = fluid["Points"][:, :2], fluid["pressure"], fluid["density"]
        # the head: the ghosts' largest x plus what the lattice leaves in front of it
        yc = 0.5 * (xg[:, 1].max() + xg[:, 1].min())
        head = xg[:, 0].max() + 0.5 * dx
        near = (xf[:, 0] > head - 1.0 - 3 * h) & (xf[:, 0] < head + 3 * h) & \
            (np.abs(xf[:, 1] - yc) < 0.06 + 3 * h)
        xf, pf, rho = xf[near], pf[near], rho[near]
        side_f = np.sign(xf[:, 1] - yc)
        cd = {"shepard": 0.0, "linear": 0.0}
        surface_points, surface_p = {}, {}
        for side in (1.0, -1.0):
            pts = np.c_[head - s, yc + side * yt]
            # outward normal in (x, y) with x = head − ξ: (dy_t/dξ, side)/√(1 + y_t'²)
            norm = np.sqrt(1 + dyt ** 2)
            n_x = dyt / norm
            ds = dxi * norm
            mine = side_f == side
            xs_f, ps_f = xf[mine], pf[mine]
            for name in cd:
                p_s = np.empty(len(s))
                for a, xs in enumerate(pts):
                    d = xs_f - xs
                    q = np.hypot(d[:, 0], d[:, 1]) / h
                    m = q < 2.0
                    w = wendland(q[m], h)
                    if name == "shepard":
                        p_s[a] = (w * ps_f[m]).sum() / w.sum()
                    else:
                        a_mat = np.c_[np.ones(m.sum()), d[m]] * np.sqrt(w)[:, None]
                        p_s[a] = np.linalg.lstsq(a_mat, ps_f[m] * np.sqrt(w), rcond=None)[0][0]
                cd[name] += 2.0 * (p_s * n_x * ds).sum()
                surface_points[side], surface_p[(side, name)] = pts, p_s.copy()
                if name == "linear":
                    idx = np.digitize(s, bins) - 1
                    np.add.at(binned[0], idx, 2.0 * p_s * n_x * ds)
        # pair sums, each ghost with the fluid on its side (the side of its normal's y)
        side_g = np.where(np.arange(len(xg)) < len(xg) // 2, 1.0, -1.0)
        pairs, geom, pairs_fit = 0.0, 0.0, 0.0
        support_p, support = 0.0, 0.0
        for side in (1.0, -1.0):
            g = side_g == side
            f = side_f == side
            r = xf[f][:, None, :] - xg[g][None, :, :]
            dist = np.hypot(r[..., 0], r[..., 1])
            q = dist / h
            inside = q < 2.0
            factor = np.where(inside, sigma * (-5.0 * q) * (1.0 - q / 2.0) ** 3 / h
                              / np.maximum(dist, 1e-300), 0.0)
            geometry = ((dx * dx / rho[f])[:, None] * factor * dx * dx)[..., None] * r
            per_ghost = ((pf[f][:, None] + pg[g][None, :])[..., None] * geometry).sum(axis=0)[:, 0]
            # the same with each ghost's pressure replaced by the surface fit at its nearest
            # surface point of its side (the fluid's own field carried to the wall)
            pts = surface_points[side]
            nearest = np.argmin(np.hypot(*(xg[g][:, None, :] - pts[None, :, :]).transpose(2, 0, 1)),
                                axis=1)
            pg_fit = surface_p[(side, "linear")][nearest]
            pairs_fit += ((pf[f][:, None] + pg_fit[None, :])[..., None] * geometry).sum()
            pairs += per_ghost.sum()
            idx = np.clip(np.digitize(head - xg[g][:, 0], bins) - 1, 0, len(bins) - 2)
            np.add.at(binned[1], idx, -2.0 * per_ghost)
            geom += geometry.sum(axis=(0, 1))[0]
            w = np.where(inside, sigma * (1.0 - q / 2.0) ** 4 * (2.0 * q + 1.0), 0.0).sum(0)
            support_p += (w * pg[g]).sum()
            support += w.sum()
        p_bar = support_p / support
        rows.append((cd["shepard"], cd["linear"], -2.0 * pairs,
                     -2.0 * (pairs - 2.0 * p_bar * geom), p_bar, -2.0 * geom, -2.0 * pairs_fit))
    m = np.array(rows).mean(axis=0)
    print(f"outputs {first}..{last} of {run} (c/Δx = {nx}), means:")
    print(f"  Cd_p, surface, Shepard             {m[0]:.4f}")
    print(f"  Cd_p, surface, linear fit          {m[1]:.4f}")
    print(f"  Cd_p, pairs                        {m[2]:.4f}")
    print(f"  Cd_p, pairs with p̄ removed         {m[3]:.4f}")
    print(f"  Cd_p, pairs, ghosts at the surface fit {m[6]:.4f}")
    print(f"  surface pressure p̄                 {m[4]:.4f}")
    print(f"  geometric factor −2 Σ V_i V_g ∂xW  {m[5]:.4f}")
    binned /= last - first + 1
    print("  by chord position ξ/c (surface: the linear fit; pairs: by the ghost's ξ)")
    for a in range(len(bins) - 1):
        hi = "…" if bins[a + 1] > 1.0 else f"{bins[a + 1]:.2f}"
        print(f"    {bins[a]:.2f}–{hi:5}  surface {binned[0][a]:+.4f}  pairs {binned[1][a]:+.4f}")


if __name__ == "__main__":
    main()
