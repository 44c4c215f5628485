//! Body-fitted boundary particles for the foil (`boundary = "fitted"`, docs/theory.md §14.5):
//! layers at depths (k + ½)Δx below each side's surface along its normals, from feet equally
//! spaced in arc length, with the strips' volumes; the surface's arc-length parametrisation.

use super::geometry::{FoilLattice, Section, SidedPoint, A};
use delfin_core::GhostPoint;
use std::f64::consts::PI;

impl FoilLattice {
    /// Both sides' body-fitted boundary particles, upper side first, in the body frame.
    ///
    /// Side s's surface, head to tail (arc S), carries `M = round(S/Δx)` feet at the middles of
    /// equal arcs `Δs = S/M`; below each foot, along the inward normal, one particle at each
    /// depth `d_k = (k + ½)Δx`, k = 0 … ⌈2h/Δx⌉ − 1, with the foot's normal and the volume of
    /// its strip of the offset band, `Δs (1 − κ d_k) Δx` (κ the surface's curvature at the foot).
    /// A particle is kept only where it is `d_k` from its side's surface (to Δx/50): past the
    /// centre of curvature (round the nose, whose radius 0.0158 L is under one Δx below 63
    /// particles per chord) the normals cross and fold back, and the particle is nearer another
    /// foot. Round the head, where the head itself is the surface's nearest point (the far
    /// side of the centre line, ξ > 0), the layers go on as quarter circles of radius `d_k`
    /// about it, `round(π d_k/(2Δx))` particles each of volume `d_k Δθ Δx`, so that, as the
    /// lattice's, a side's layers reach round the nose as deep as the support. As on the
    /// lattice, a particle with no fluid lattice point of its side within the support is
    /// dropped.
    pub fn fitted_points(&self) -> Vec<SidedPoint> {
        self.fitted_layers()
            .into_iter()
            .filter(|f| {
                let [x, y] = f.point.point.position;
                self.sees_fluid_near(-x, y, f.point.side)
            })
            .map(|f| f.point)
            .collect()
    }

    /// [`FoilLattice::fitted_points`] before the orphans are dropped, each with its foot's
    /// signed arc σ and its depth.
    pub fn fitted_layers(&self) -> Vec<FittedPoint> {
        let dx = self.dx;
        let Section::Naca(t) = self.section else {
            // built for the NACA family only; `Foil::validate` refuses any other section
            return Vec::new();
        };
        let curve = Surface::new(self.chord, t, dx / 32.0);
        let arc = curve.side_arc();
        let m = (arc / dx).round().max(1.0) as usize;
        let ds = arc / m as f64;
        let layers = (self.support / dx - 1e-9).ceil() as usize;
        let tol = dx / 50.0;
        let mut out = Vec::new();
        for side in [1.0, -1.0] {
            // below the surface, along its normals
            for i in 0..m {
                let sigma = (i as f64 + 0.5) * ds;
                let foot = curve.at(sigma, side);
                for k in 0..layers {
                    let depth = (k as f64 + 0.5) * dx;
                    let stretch = 1.0 - foot.curvature * depth;
                    let [nx, ny] = foot.normal;
                    let position = [foot.position[0] - depth * nx, foot.position[1] - depth * ny];
                    // folded back: past the centre of curvature, or another foot nearer
                    if stretch <= 0.0 || curve.distance(&position, side) < depth - tol {
                        continue;
                    }
                    out.push(FittedPoint {
                        point: SidedPoint {
                            point: GhostPoint {
                                position,
                                normal: foot.normal,
                                volume: ds * stretch * dx,
                                smoothing_length: self.h,
                            },
                            side,
                        },
                        sigma,
                        depth,
                    });
                }
            }
            // round the head: the quarter circles about it on the far side of the centre line,
            // where the head is the surface's nearest point
            for k in 0..layers {
                let r = (k as f64 + 0.5) * dx;
                let n = ((0.5 * PI * r / dx).round() as usize).max(1);
                let step = 0.5 * PI / n as f64;
                for j in 0..n {
                    let theta = (j as f64 + 0.5) * step;
                    let (sin, cos) = theta.sin_cos();
                    let position = [-r * cos, -side * r * sin];
                    if curve.distance(&position, side) < r - tol {
                        continue;
                    }
                    out.push(FittedPoint {
                        point: SidedPoint {
                            point: GhostPoint {
                                position,
                                normal: [cos, side * sin],
                                volume: r * step * dx,
                                smoothing_length: self.h,
                            },
                            side,
                        },
                        sigma: -r * theta,
                        depth: r,
                    });
                }
            }
        }
        out
    }

    /// True when a fluid lattice point on `side` of the centre line lies within the support
    /// of the point (ξ, y), which need not be a lattice point.
    fn sees_fluid_near(&self, xi: f64, y: f64, side: f64) -> bool {
        let dx = self.dx;
        let (a0, a1) = (
            ((xi - self.support) / dx).floor() as i64 - 1,
            ((xi + self.support) / dx).ceil() as i64 + 1,
        );
        let (b0, b1) = (
            ((y - self.support) / dx).floor() as i64 - 1,
            ((y + self.support) / dx).ceil() as i64 + 1,
        );
        for a in a0..=a1 {
            for b in b0..=b1 {
                let (fx, fy) = ((a as f64 + 0.5) * dx, (b as f64 + 0.5) * dx);
                let d = (fx - xi).hypot(fy - y);
                if d < self.support && fy * side > 0.0 && !self.inside(-fx, fy) {
                    return true;
                }
            }
        }
        false
    }
}

/// A body-fitted boundary particle with the arc σ of its foot from the head along its side's
/// surface (round the head, minus the arc along its quarter circle) and its depth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FittedPoint {
    /// The particle.
    pub point: SidedPoint,
    /// Its foot's signed arc from the head.
    pub sigma: f64,
    /// Its depth (k + ½)Δx.
    pub depth: f64,
}

/// A point of a side's surface: position and outward normal in the body frame, and the
/// curvature there (positive where the foil is convex).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Foot {
    /// Position `(−ξ, y)`.
    pub position: [f64; 2],
    /// Outward unit normal.
    pub normal: [f64; 2],
    /// Curvature κ.
    pub curvature: f64,
}

/// The foil's surface by arc length: with `ξ = L u²` the upper surface `(L u², y_t(L u²))` is a
/// polynomial in u with a finite tangent at the head, so the arc `σ(u)` is tabulated on a fine
/// grid of u and inverted there; the lower surface is its mirror image.
pub struct Surface {
    l: f64,
    /// Thickness as a fraction of the chord.
    t: f64,
    /// `(u, σ)` at the table's nodes, 0 ≤ u ≤ 1.
    table: Vec<(f64, f64)>,
    /// The upper surface, sampled every `step` of arc: `(σ, ξ, y)`.
    samples: Vec<(f64, f64, f64)>,
}

impl Surface {
    /// The surface of a foil of chord `l` and thickness `t` (a fraction of the chord), sampled
    /// for distances every `step` of arc.
    pub fn new(l: f64, t: f64, step: f64) -> Self {
        let n = 8192;
        let mut table = Vec::with_capacity(n + 1);
        let mut sigma = 0.0;
        let speed = |u: f64| {
            Self::derivatives(l, t, u)
                .0
                .hypot(Self::derivatives(l, t, u).1)
        };
        table.push((0.0, 0.0));
        for i in 0..n {
            // Simpson on each interval: the integrand is smooth in u
            let (a, b) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
            sigma += (b - a) / 6.0 * (speed(a) + 4.0 * speed(0.5 * (a + b)) + speed(b));
            table.push((b, sigma));
        }
        let mut s = Surface {
            l,
            t,
            table,
            samples: Vec::new(),
        };
        let count = (sigma / step).ceil() as usize;
        s.samples = (0..=count)
            .map(|i| {
                let u = s.u_at(sigma * i as f64 / count as f64);
                (sigma * i as f64 / count as f64, l * u * u, Self::y(l, t, u))
            })
            .collect();
        s
    }

    /// `Y(u) = y_t(L u²)`.
    fn y(l: f64, t: f64, u: f64) -> f64 {
        5.0 * t * l * u * (A[0] + u * (A[1] + u * u * (A[2] + u * u * (A[3] + u * u * A[4]))))
    }

    /// `(dξ/du, dY/du, d²ξ/du², d²Y/du²)`.
    fn derivatives(l: f64, t: f64, u: f64) -> (f64, f64, f64, f64) {
        let c = 5.0 * t * l;
        let u2 = u * u;
        let dy = c
            * (A[0] + 2.0 * A[1] * u + u2 * u * (4.0 * A[2] + u2 * (6.0 * A[3] + u2 * 8.0 * A[4])));
        let ddy = c * (2.0 * A[1] + u2 * (12.0 * A[2] + u2 * (30.0 * A[3] + u2 * 56.0 * A[4])));
        (2.0 * l * u, dy, 2.0 * l, ddy)
    }

    /// Arc from head to tail along one side.
    pub fn side_arc(&self) -> f64 {
        self.table.last().map_or(0.0, |t| t.1)
    }

    /// u at arc σ from the head (0 ≤ σ ≤ S), linear between the table's nodes.
    fn u_at(&self, sigma: f64) -> f64 {
        let k = self
            .table
            .partition_point(|t| t.1 < sigma)
            .clamp(1, self.table.len() - 1);
        let (a, b) = (self.table[k - 1], self.table[k]);
        a.0 + (b.0 - a.0) * ((sigma - a.1) / (b.1 - a.1)).clamp(0.0, 1.0)
    }

    /// The point of `side`'s surface at arc σ from the head (0 ≤ σ ≤ S).
    pub fn at(&self, sigma: f64, side: f64) -> Foot {
        let on = side;
        let u = self.u_at(sigma);
        let (dxi, dy, ddxi, ddy) = Self::derivatives(self.l, self.t, u);
        let speed = dxi.hypot(dy);
        Foot {
            // the outward normal (−dY, on dξ)/|r'| in (ξ, y), x_b = −ξ
            position: [-self.l * u * u, on * Self::y(self.l, self.t, u)],
            normal: [dy / speed, on * dxi / speed],
            curvature: (ddxi * dy - dxi * ddy) / (speed * speed * speed),
        }
    }

    /// Distance from a body-frame point to `side`'s surface, head to tail (the polyline through
    /// the samples).
    pub fn distance(&self, p: &[f64; 2], side: f64) -> f64 {
        let (xi, y) = (-p[0], p[1]);
        self.samples
            .windows(2)
            .map(|w| segment_distance((xi, y), (w[0].1, side * w[0].2), (w[1].1, side * w[1].2)))
            .fold(f64::INFINITY, f64::min)
    }
}

/// Distance from `p` to the segment from `a` to `b`.
fn segment_distance(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (ex, ey) = (b.0 - a.0, b.1 - a.1);
    let len2 = ex * ex + ey * ey;
    let t = if len2 > 0.0 {
        (((p.0 - a.0) * ex + (p.1 - a.1) * ey) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p.0 - a.0 - t * ex).hypot(p.1 - a.1 - t * ey)
}

#[cfg(test)]
mod fitted_tests {
    use super::*;
    use crate::cases::swimmer::geometry::{half_thickness, half_thickness_slope, THICKNESS};

    fn foil(nx: usize) -> FoilLattice {
        let dx = 1.0 / nx as f64;
        FoilLattice {
            chord: 1.0,
            dx,
            support: 4.0 * dx,
            h: 2.0 * dx,
            section: Section::NACA0012,
        }
    }

    /// Every body-fitted particle lies below its side's surface (within the chord), at its
    /// depth from that surface to the fold test's Δx/50, with a unit normal; the particles
    /// kept are those of the layers that see fluid.
    #[test]
    fn fitted_particles_lie_below_their_side_at_their_depths() {
        for nx in [30, 60, 120] {
            let f = foil(nx);
            let curve = Surface::new(1.0, THICKNESS, f.dx / 32.0);
            let layers = f.fitted_layers();
            for p in &layers {
                let [x, y] = p.point.point.position;
                let side = p.point.side;
                assert!((0.0..1.0).contains(&-x), "nx {nx}: {p:?}");
                assert!(
                    half_thickness(-x, 1.0, THICKNESS) - side * y > 0.0,
                    "nx {nx}: {p:?}"
                );
                let k = p.depth / f.dx - 0.5;
                assert!((k - k.round()).abs() < 1e-9 && k.round() < 4.0, "{p:?}");
                let d = curve.distance(&p.point.point.position, side);
                assert!((d - p.depth).abs() < f.dx / 50.0, "nx {nx}: {d} {p:?}");
                let n = p.point.point.normal;
                assert!((n[0].hypot(n[1]) - 1.0).abs() < 1e-12);
                // the first layer is inside the foil wherever it is more than Δx thick
                if p.sigma > 0.0
                    && k.round() == 0.0
                    && half_thickness(-x, 1.0, THICKNESS) > 0.5 * f.dx
                {
                    assert!(f.inside(x, y), "nx {nx}: {p:?}");
                }
            }
            let kept = f.fitted_points();
            assert!(kept.len() > layers.len() * 8 / 10, "nx {nx}");
            assert!(kept.iter().all(|k| layers.iter().any(|l| l.point == *k)));
        }
    }

    /// Each side's layers below its surface hold `S K Δx` (S the side's arc, K = 4 layers) less
    /// what the convex surface's offset curves lack, at most `θ Σ d_k Δx` (θ ≈ 1.71, the
    /// normal's turn from head to tail; less where the folded points are dropped), and with the
    /// quarter circles round the head they fill the region below the surface within the support
    /// that a fine grid counts, to 3 % (the midpoint rule's error on the strips round the nose,
    /// and the wedge at the tail whose nearest surface point is the trailing edge itself).
    #[test]
    fn fitted_layers_hold_the_volume_of_their_band() {
        for nx in [30, 60, 120] {
            let f = foil(nx);
            let dx = f.dx;
            let curve = Surface::new(1.0, THICKNESS, dx / 32.0);
            let s = curve.side_arc();
            let turn =
                std::f64::consts::PI - 1.0f64.atan2(-half_thickness_slope(1.0, 1.0, THICKNESS));
            let deficit = turn * (0.5 + 1.5 + 2.5 + 3.5) * dx * dx;
            let layers = f.fitted_layers();
            for side in [1.0, -1.0] {
                let of = |round: bool| -> f64 {
                    layers
                        .iter()
                        .filter(|p| p.point.side == side && (p.sigma <= 0.0) == round)
                        .map(|p| p.point.point.volume)
                        .sum()
                };
                let (below, head) = (of(false), of(true));
                let full = s * 4.0 * dx;
                assert!(
                    below <= full && below >= full - deficit,
                    "nx {nx}: {below} {full}"
                );
                // the grid count of the band, every Δx/8 (within the chord, below the surface,
                // within 4Δx of it)
                let g = dx / 8.0;
                let mut area = 0.0;
                for i in 0..(1.0 / g).round() as i64 {
                    let xi = (i as f64 + 0.5) * g;
                    let yt = half_thickness(xi, 1.0, THICKNESS);
                    let rows = ((yt + 4.0 * dx) / g).ceil() as i64;
                    for j in -rows..=rows {
                        let y = (j as f64 + 0.5) * g;
                        if side * y < yt && curve.distance(&[-xi, y], side) < 4.0 * dx {
                            area += g * g;
                        }
                    }
                }
                let total = below + head;
                assert!(
                    (total - area).abs() < 0.03 * area,
                    "nx {nx}: {total} against {area}"
                );
            }
        }
    }
}
