//! The NACA0012 foil and its particles (docs/theory.md §14.1, §14.5).
//!
//! Half-thickness `y_t = 5 T_k L [0.2969 √ξ' − 0.1260 ξ' − 0.3516 ξ'² + 0.2843 ξ'³ − 0.1015 ξ'⁴]`,
//! `ξ' = ξ/L`, `T_k = 0.12`, with ξ the chord coordinate from the head (ξ = 0) to the tail
//! (ξ = L; the open form, thickness 0.0025 L there, is closed to a point by the lattice).
//!
//! Frames: the body frame has its origin at the head on the centre line and its x axis pointing
//! from the tail to the head, `x_b = −ξ`, so that the foil, unrotated, swims in +x.
//!
//! Particles sit on the fluid's lattice (spacing Δx, cell centres; the head on a cell edge and
//! the centre line on a cell edge, so that no particle lies on the centre line). The fluid keeps
//! the lattice points outside the foil. The boundary particles are **per side**: each side of
//! the foil (upper, s = +1; lower, s = −1) has its own layers, the lattice points of the chord
//! below its surface, `s y < y_t(ξ)`, within the kernel support 2h of it, so that where the foil
//! is thinner than the support (the trailing edge; the whole foil below about 70 particles per
//! chord) a side's layers reach across the centre line, and its fluid still sees a full support.
//! Each side's particles are seen only by the fluid on that side of the centre line (the pair
//! exclusion of `kinematics.rs`); a particle with no visible fluid lattice point inside the
//! support is dropped, so none is orphaned. Their normals are those of their side's surface at
//! the same ξ, `(−y_t', s)/√(1 + y_t'²)` in (ξ, y).
//!
//! The option `boundary = "fitted"` ([`BoundaryKind::Fitted`], [`FoilLattice::fitted_points`];
//! docs/theory.md §14.5) places each side's particles along its surface's inward normals
//! instead: layers at depths (k + ½)Δx below surface points equally spaced in arc length, so
//! that round a nose whose radius is under one Δx the wall follows the surface, not a staircase.

use delfin_core::GhostPoint;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// What the `boundary` key names (`"lattice"`, the default, or `"fitted"`; any other name is
/// refused where the case file gives it, with both listed): the foil's boundary particles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BoundaryKind {
    /// The lattice points below each side's surface ([`FoilLattice::boundary_points`]).
    #[default]
    Lattice,
    /// Body-fitted layers along each side's normals ([`FoilLattice::fitted_points`]).
    Fitted,
}

/// Maximum thickness as a fraction of the chord (NACA 0012).
pub const THICKNESS: f64 = 0.12;

/// NACA 4-digit coefficients of Eq. 1 (open trailing edge).
const A: [f64; 5] = [0.2969, -0.1260, -0.3516, 0.2843, -0.1015];

/// Half-thickness `y_t(ξ)` of a NACA0012 foil of chord `l` (0 outside the chord).
pub fn half_thickness(xi: f64, l: f64) -> f64 {
    if !(0.0..=l).contains(&xi) {
        return 0.0;
    }
    let s = xi / l;
    5.0 * THICKNESS * l * (A[0] * s.sqrt() + s * (A[1] + s * (A[2] + s * (A[3] + s * A[4]))))
}

/// Its slope `dy_t/dξ` (unbounded at the head: ξ is kept ≥ 10⁻⁶ L).
pub fn half_thickness_slope(xi: f64, l: f64) -> f64 {
    let s = (xi / l).clamp(1e-6, 1.0);
    5.0 * THICKNESS
        * (0.5 * A[0] / s.sqrt() + A[1] + s * (2.0 * A[2] + s * (3.0 * A[3] + s * 4.0 * A[4])))
}

/// The foil's area `2 ∫ y_t dξ` (Gauss–Legendre in √ξ, exact for the polynomial in √ξ).
pub fn area(l: f64) -> f64 {
    // with ξ = L u², dξ = 2 L u du: 2 ∫₀¹ y_t(L u²) 2 L u du, a polynomial of degree 9 in u
    let (nodes, weights) = (
        [
            -0.906_179_845_938_664,
            -0.538_469_310_105_683,
            0.0,
            0.538_469_310_105_683,
            0.906_179_845_938_664,
        ],
        [
            0.236_926_885_056_189,
            0.478_628_670_499_366,
            0.568_888_888_888_889,
            0.478_628_670_499_366,
            0.236_926_885_056_189,
        ],
    );
    let mut sum = 0.0;
    for (x, w) in nodes.iter().zip(weights) {
        let u = 0.5 * (x + 1.0);
        sum += 0.5 * w * 2.0 * half_thickness(l * u * u, l) * 2.0 * l * u;
    }
    sum
}

/// The foil on the lattice: its chord, spacing and kernel support.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FoilLattice {
    /// Chord L.
    pub chord: f64,
    /// Lattice spacing Δx (L/Δx an integer).
    pub dx: f64,
    /// Kernel support 2h: the depth of each side's layers.
    pub support: f64,
    /// Smoothing length of the boundary particles.
    pub h: f64,
}

/// One side's boundary particle: its point, and its side (+1 upper, −1 lower) and chord
/// position for the pair exclusion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SidedPoint {
    /// The particle, in the body frame (`x_b = −ξ`).
    pub point: GhostPoint<2>,
    /// Side of the centre line whose fluid sees it.
    pub side: f64,
}

impl FoilLattice {
    /// Lattice points per chord.
    pub fn per_chord(&self) -> usize {
        (self.chord / self.dx).round() as usize
    }

    /// True where a lattice point (body frame) lies inside the undeformed foil.
    pub fn inside(&self, x_b: f64, y: f64) -> bool {
        y.abs() < half_thickness(-x_b, self.chord)
    }

    /// The lattice points inside the foil with their volumes: the mass points of a free body.
    pub fn mass_points(&self) -> Vec<([f64; 2], f64)> {
        let (n, dx) = (self.per_chord() as i64, self.dx);
        let rows = (0.5 * THICKNESS * self.chord / dx).ceil() as i64 + 1;
        let mut points = Vec::new();
        for m in 0..n {
            let x_b = -(m as f64 + 0.5) * dx;
            for j in -rows..rows {
                let y = (j as f64 + 0.5) * dx;
                if self.inside(x_b, y) {
                    points.push(([x_b, y], dx * dx));
                }
            }
        }
        points
    }

    /// Both sides' boundary particles, upper side first, in the body frame.
    pub fn boundary_points(&self) -> Vec<SidedPoint> {
        let (n, dx, l) = (self.per_chord() as i64, self.dx, self.chord);
        let reach = (self.support / dx).ceil() as i64 + 1;
        let rows = (0.5 * THICKNESS * l / dx).ceil() as i64 + reach + 1;
        let mut out = Vec::new();
        for side in [1.0, -1.0] {
            for m in 0..n {
                let xi = (m as f64 + 0.5) * dx;
                let yt = half_thickness(xi, l);
                let slope = half_thickness_slope(xi, l);
                let norm = slope.hypot(1.0);
                // (−y_t', s) in (ξ, y); x_b = −ξ flips the first component
                let normal = [slope / norm, side / norm];
                for j in -rows..rows {
                    let y = (j as f64 + 0.5) * dx;
                    if yt - side * y <= 0.0 || self.distance_to_side(xi, y, side) > self.support {
                        continue;
                    }
                    if !self.sees_fluid(xi, y, side) {
                        continue;
                    }
                    out.push(SidedPoint {
                        point: GhostPoint {
                            position: [-xi, y],
                            normal,
                            volume: dx * dx,
                            smoothing_length: self.h,
                        },
                        side,
                    });
                }
            }
        }
        out
    }

    /// The boundary particles `kind` names, upper side first, in the body frame.
    pub fn boundary(&self, kind: BoundaryKind) -> Vec<SidedPoint> {
        match kind {
            BoundaryKind::Lattice => self.boundary_points(),
            BoundaryKind::Fitted => self.fitted_points(),
        }
    }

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
        let curve = Surface::new(self.chord, dx / 32.0);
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

    /// Distance from (ξ, y) to `side`'s surface `y = side · y_t(ξ')`, 0 ≤ ξ' ≤ L (sampled every
    /// Δx/8 within a support of ξ, and at the head), so that round the nose a side's layers
    /// reach into the other half as deep as the support.
    fn distance_to_side(&self, xi: f64, y: f64, side: f64) -> f64 {
        let l = self.chord;
        let step = self.dx / 8.0;
        let n = (self.support / step).ceil() as i64;
        let mut d = xi.hypot(y);
        for k in -n..=n {
            let x = xi + k as f64 * step;
            if (0.0..=l).contains(&x) {
                d = d.min((x - xi).hypot(side * half_thickness(x, l) - y));
            }
        }
        d
    }

    /// True when a fluid lattice point on `side` of the centre line lies within the support
    /// of the point (ξ, y).
    fn sees_fluid(&self, xi: f64, y: f64, side: f64) -> bool {
        let dx = self.dx;
        let k = (self.support / dx).ceil() as i64;
        for a in -k..=k {
            for b in -k..=k {
                let (fx, fy) = (xi + a as f64 * dx, y + b as f64 * dx);
                let d = (a as f64 * dx).hypot(b as f64 * dx);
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
    /// `(u, σ)` at the table's nodes, 0 ≤ u ≤ 1.
    table: Vec<(f64, f64)>,
    /// The upper surface, sampled every `step` of arc: `(σ, ξ, y)`.
    samples: Vec<(f64, f64, f64)>,
}

impl Surface {
    /// The surface of a foil of chord `l`, sampled for distances every `step` of arc.
    pub fn new(l: f64, step: f64) -> Self {
        let n = 8192;
        let mut table = Vec::with_capacity(n + 1);
        let mut sigma = 0.0;
        let speed = |u: f64| Self::derivatives(l, u).0.hypot(Self::derivatives(l, u).1);
        table.push((0.0, 0.0));
        for i in 0..n {
            // Simpson on each interval: the integrand is smooth in u
            let (a, b) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
            sigma += (b - a) / 6.0 * (speed(a) + 4.0 * speed(0.5 * (a + b)) + speed(b));
            table.push((b, sigma));
        }
        let mut s = Surface {
            l,
            table,
            samples: Vec::new(),
        };
        let count = (sigma / step).ceil() as usize;
        s.samples = (0..=count)
            .map(|i| {
                let u = s.u_at(sigma * i as f64 / count as f64);
                (sigma * i as f64 / count as f64, l * u * u, Self::y(l, u))
            })
            .collect();
        s
    }

    /// `Y(u) = y_t(L u²)`.
    fn y(l: f64, u: f64) -> f64 {
        5.0 * THICKNESS
            * l
            * u
            * (A[0] + u * (A[1] + u * u * (A[2] + u * u * (A[3] + u * u * A[4]))))
    }

    /// `(dξ/du, dY/du, d²ξ/du², d²Y/du²)`.
    fn derivatives(l: f64, u: f64) -> (f64, f64, f64, f64) {
        let c = 5.0 * THICKNESS * l;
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
        let (dxi, dy, ddxi, ddy) = Self::derivatives(self.l, u);
        let speed = dxi.hypot(dy);
        Foot {
            // the outward normal (−dY, on dξ)/|r'| in (ξ, y), x_b = −ξ
            position: [-self.l * u * u, on * Self::y(self.l, u)],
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
mod tests {
    use super::*;

    #[test]
    fn naca0012_thickness_and_area() {
        // maximum thickness 0.12 L near ξ = 0.3 L
        let l = 1.0;
        let max = (0..=1000)
            .map(|k| 2.0 * half_thickness(k as f64 / 1000.0, l))
            .fold(0.0, f64::max);
        assert!((max - 0.12).abs() < 2e-4, "{max}");
        // the tabulated NACA0012 area, 0.0822 L² (open trailing edge)
        let a = area(l);
        assert!((a - 0.08220).abs() < 1e-4, "{a}");
        // slope by finite differences
        let (x, e) = (0.4, 1e-6);
        let fd = (half_thickness(x + e, l) - half_thickness(x - e, l)) / (2.0 * e);
        assert!((fd - half_thickness_slope(x, l)).abs() < 1e-8);
    }

    #[test]
    fn the_lattice_fills_the_foil_with_its_area_at_every_resolution() {
        for nx in [30, 60, 100, 200, 400] {
            let dx = 1.0 / nx as f64;
            let f = FoilLattice {
                chord: 1.0,
                dx,
                support: 4.0 * dx,
                h: 2.0 * dx,
            };
            let m: f64 = f.mass_points().iter().map(|p| p.1).sum();
            assert!((m - area(1.0)).abs() < 0.05 * area(1.0), "nx {nx}: {m}");
            let b = f.boundary_points();
            assert!(!b.is_empty());
            // every particle lies below its side's surface, normal outward
            for p in &b {
                let [x, y] = p.point.position;
                let yt = half_thickness(-x, 1.0);
                assert!(yt - p.side * y > 0.0);
                assert!((p.point.normal[0].hypot(p.point.normal[1]) - 1.0).abs() < 1e-12);
                assert!(p.point.normal[1] * p.side > 0.0);
            }
        }
    }
}

#[cfg(test)]
mod fitted_tests {
    use super::*;

    fn foil(nx: usize) -> FoilLattice {
        let dx = 1.0 / nx as f64;
        FoilLattice {
            chord: 1.0,
            dx,
            support: 4.0 * dx,
            h: 2.0 * dx,
        }
    }

    /// Every body-fitted particle lies below its side's surface (within the chord), at its
    /// depth from that surface to the fold test's Δx/50, with a unit normal; the particles
    /// kept are those of the layers that see fluid.
    #[test]
    fn fitted_particles_lie_below_their_side_at_their_depths() {
        for nx in [30, 60, 120] {
            let f = foil(nx);
            let curve = Surface::new(1.0, f.dx / 32.0);
            let layers = f.fitted_layers();
            for p in &layers {
                let [x, y] = p.point.point.position;
                let side = p.point.side;
                assert!((0.0..1.0).contains(&-x), "nx {nx}: {p:?}");
                assert!(half_thickness(-x, 1.0) - side * y > 0.0, "nx {nx}: {p:?}");
                let k = p.depth / f.dx - 0.5;
                assert!((k - k.round()).abs() < 1e-9 && k.round() < 4.0, "{p:?}");
                let d = curve.distance(&p.point.point.position, side);
                assert!((d - p.depth).abs() < f.dx / 50.0, "nx {nx}: {d} {p:?}");
                let n = p.point.point.normal;
                assert!((n[0].hypot(n[1]) - 1.0).abs() < 1e-12);
                // the first layer is inside the foil wherever it is more than Δx thick
                if p.sigma > 0.0 && k.round() == 0.0 && half_thickness(-x, 1.0) > 0.5 * f.dx {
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
            let curve = Surface::new(1.0, dx / 32.0);
            let s = curve.side_arc();
            let turn = std::f64::consts::PI - 1.0f64.atan2(-half_thickness_slope(1.0, 1.0));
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
                    let yt = half_thickness(xi, 1.0);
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
