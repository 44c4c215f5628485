//! The free bodies' stage solve: the ghost pressure's dependence on the body's own
//! acceleration, taken implicitly (docs/theory.md §13.5).
//!
//! The extrapolated pressure of Adami, Hu & Adams (2012, JCP 231:7057, Eq. 27),
//! `p_g = Σ_f [p_f + ρ_f (f − a_g)·(r_g − r_f)] W_gf / Σ_f W_gf`, depends on the wall's
//! acceleration `a_g`, and so the stage's loads on a free body depend on the acceleration the
//! stage is solving for. Evaluated with the previous stage's acceleration, the lag acts as a
//! mass `M_g` that answers the body's acceleration one stage late: each stage multiplies an
//! error in the acceleration by about `−M_g/M`. `M_g` is of the order of the fluid that fills
//! the ghost layer (ρ × perimeter × kernel support); for a light, slender body moving
//! sideways (a swimming foil: `M = 0.082 ρL²`) it exceeds the body's mass and the lag grows.
//!
//! The loads are exactly affine in the frame's generalised acceleration `A` (the reference
//! point's `a` and the angular `α`, with `a_g = a + α × r + …`): with `q_g` the ghost pressure's
//! sensitivity (`p_g` falls by `q_g·δa_g`) and `G_g = ∂F_g/∂p_g` from the loads pass,
//! `L(A) = L(A₀) − M_g (A − A₀)`, `M_g[i][j] = Σ_g (G_g, r_g × G_g)_i (q_g·∂a_g/∂A_j)`.
//! The body's rates are affine in its loads, `A = R₀ + B L`, so each stage solves
//! `(1 + B M_g) A = R₀ + B (L(A₀) + M_g A₀)` and the body moves with `L(A)`: the fixed point
//! that the lagged stages would approach if they converged. The fluid takes up the same change
//! of each ghost's pressure, `δp_g = −q_g·δa_g`, pair by pair (`loads.rs`,
//! `take_up_pressure_changes`), so that fluid and body keep their total momentum. Everything
//! else in the ghost pressure (the fluid's pressure, the body force, the deformation's own
//! acceleration) stays as evaluated.

use super::body::{Body, Loads};
use super::motion::{DofMatrix, MAX_DOFS};
use super::Ghosts;
use crate::dimension::{Angular, Dim, Rotations};
use crate::domain::Domain;
use crate::vector::{dot, Vector};

/// The number of rigid degrees of freedom in `D` dimensions.
pub(super) fn dofs<const D: usize>() -> usize
where
    Dim<D>: Rotations<D>,
{
    D + <Dim<D> as Rotations<D>>::ANGULAR
}

/// The lag mass `M_g` of `body`'s ghosts, from the latest extrapolation and loads pass, about
/// the body's reference point; all zeros where the loads pass leaves `∂F_g/∂p_g` at zero.
pub(super) fn ghost_mass<const D: usize>(
    body: &Body<D>,
    ghosts: &Ghosts<D>,
    domain: &Domain<D>,
) -> DofMatrix
where
    Dim<D>: Rotations<D>,
{
    let n = dofs::<D>();
    let mut m = [[0.0; MAX_DOFS]; MAX_DOFS];
    for g in body.ghost_range() {
        let dp = &ghosts.force_per_pressure[g];
        let q = &ghosts.pressure_per_acceleration[g];
        let arm = domain.displacement(&ghosts.position[g], &body.state.centre);
        let force = generalised(&arm, dp);
        let mut response = [0.0; MAX_DOFS];
        for (j, r) in response.iter_mut().enumerate().take(n) {
            *r = if j < D {
                q[j]
            } else {
                let unit = Dim::<D>::angular_unit(j - D);
                dot(q, &Dim::<D>::cross(&unit, &arm))
            };
        }
        for i in 0..n {
            for j in 0..n {
                m[i][j] += force[i] * response[j];
            }
        }
    }
    m
}

/// `(F, r × F)` as one generalised vector.
fn generalised<const D: usize>(arm: &Vector<D>, f: &Vector<D>) -> [f64; MAX_DOFS]
where
    Dim<D>: Rotations<D>,
{
    let mut v = [0.0; MAX_DOFS];
    v[..D].copy_from_slice(f);
    let torque = Dim::<D>::moment(arm, f);
    for k in 0..<Dim<D> as Rotations<D>>::ANGULAR {
        v[D + k] = Dim::<D>::angular_component(&torque, k);
    }
    v
}

/// The generalised acceleration `(a, α)`.
pub(super) fn pack<const D: usize>(a: &Vector<D>, alpha: &Angular<D>) -> [f64; MAX_DOFS]
where
    Dim<D>: Rotations<D>,
{
    let mut v = [0.0; MAX_DOFS];
    v[..D].copy_from_slice(a);
    for k in 0..<Dim<D> as Rotations<D>>::ANGULAR {
        v[D + k] = Dim::<D>::angular_component(alpha, k);
    }
    v
}

/// The angular part of a generalised vector.
pub(super) fn unpack_angular<const D: usize>(v: &[f64; MAX_DOFS]) -> Angular<D>
where
    Dim<D>: Rotations<D>,
{
    let mut a = Dim::<D>::zero();
    for k in 0..<Dim<D> as Rotations<D>>::ANGULAR {
        a = Dim::<D>::add_scaled(&a, v[D + k], &Dim::<D>::angular_unit(k));
    }
    a
}

/// `loads` with `s × (generalised vector v)` added to its force and torque.
pub(super) fn add_to_loads<const D: usize>(
    loads: &Loads<D>,
    s: f64,
    v: &[f64; MAX_DOFS],
) -> Loads<D>
where
    Dim<D>: Rotations<D>,
{
    let mut out = *loads;
    for k in 0..D {
        // the added mass acts through the ghosts' pressures: a pressure load
        out.force[k] += s * v[k];
        out.pressure[k] += s * v[k];
    }
    for k in 0..<Dim<D> as Rotations<D>>::ANGULAR {
        let unit = Dim::<D>::angular_unit(k);
        out.torque = Dim::<D>::add_scaled(&out.torque, s * v[D + k], &unit);
    }
    out
}

/// `m v` over the first `n` components.
pub(super) fn times(m: &DofMatrix, v: &[f64; MAX_DOFS], n: usize) -> [f64; MAX_DOFS] {
    let mut r = [0.0; MAX_DOFS];
    for i in 0..n {
        for j in 0..n {
            r[i] += m[i][j] * v[j];
        }
    }
    r
}

/// Solves `a x = b` over the first `n` rows by Gaussian elimination with partial pivoting;
/// `None` for a singular matrix.
pub(super) fn solve(mut a: DofMatrix, mut b: [f64; MAX_DOFS], n: usize) -> Option<[f64; MAX_DOFS]> {
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))?;
        if a[p][c] == 0.0 || !a[p][c].is_finite() {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..n {
            let f = a[r][c] / a[c][c];
            for k in c..n {
                a[r][k] -= f * a[c][k];
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = [0.0; MAX_DOFS];
    for r in (0..n).rev() {
        let mut s = b[r];
        for k in r + 1..n {
            s -= a[r][k] * x[k];
        }
        x[r] = s / a[r][r];
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::boundary::{BodyState, Boundary, FreeDofs, GhostPoint, RigidMotion, Slip};

    /// A free rigid disc (mass 0.05, inertia 0.0001, much lighter than the fluid its eight
    /// ghosts stand for) whose ghosts carry given pressure forces and sensitivities.
    fn light_disc() -> (Boundary<2>, Domain<2>) {
        let centre = [1.0, 1.0];
        let points: Vec<_> = (0..8)
            .map(|k| {
                let a = k as f64 * std::f64::consts::FRAC_PI_4 + 0.3;
                GhostPoint {
                    position: [centre[0] + 0.1 * a.cos(), centre[1] + 0.1 * a.sin()],
                    normal: [a.cos(), a.sin()],
                    volume: 1e-3,
                    smoothing_length: 0.02,
                }
            })
            .collect();
        let dofs = FreeDofs {
            translation: [true; 2],
            rotation: true,
        };
        let motion = RigidMotion::Free {
            mass: 0.05,
            inertia: 0.0001,
            dofs,
        };
        let mut state = BodyState::<2>::at_rest(centre);
        state.acceleration = [0.4, -0.7];
        state.angular_acceleration = 2.0;
        let mut b = Boundary::new();
        b.add_body("disc", motion, Slip::NoSlip, state, &points, 0);
        let g = &mut b.ghosts;
        for k in 0..8 {
            let (s, c) = (k as f64 * 0.9 + 0.3).sin_cos();
            let n = g.normal[k];
            // the fluid pushes inwards, more so the higher the ghost's pressure, and the
            // pressure falls as the wall accelerates into the fluid (the tangential parts
            // give the disc a lag moment of inertia)
            g.pressure_force[k] = [-0.02 * n[0] + 0.003 * s, -0.02 * n[1] + 0.002 * c];
            g.force_per_pressure[k] = [-0.3 * n[0] - 0.05 * n[1], -0.3 * n[1] + 0.05 * n[0]];
            g.pressure_per_acceleration[k] = [-0.2 * n[0] - 0.04 * n[1], -0.2 * n[1] + 0.04 * n[0]];
        }
        (b, Domain::periodic([0.0; 2], [4.0; 2]))
    }

    #[test]
    fn the_loads_carry_their_pressure_part_through_the_implicit_solve() {
        let (mut b, domain) = light_disc();
        for k in 0..8 {
            b.ghosts.viscous_force[k] = [0.001 * k as f64, -0.0005];
        }
        b.begin_step();
        b.sum_stage_loads(&domain);
        let l = b.bodies()[0].stage_loads;
        let g = &b.ghosts;
        for a in 0..2 {
            let p: f64 = (0..8).map(|k| g.pressure_force[k][a]).sum();
            let v: f64 = (0..8).map(|k| g.viscous_force[k][a]).sum();
            assert!((l.pressure[a] - p).abs() < 1e-15, "pressure part {a}");
            assert!(
                (l.force[a] - l.pressure[a] - v).abs() < 1e-15,
                "viscous part {a}"
            );
        }
        // the added mass acts through the ghosts' pressures: the solve changes the pressure
        // part by what it changes the force, and leaves the viscous part
        b.solve_free_bodies(&[0.0; 2], &domain);
        let s = b.bodies()[0].stage_loads;
        for a in 0..2 {
            assert!(s.force[a] != l.force[a], "the solve changed no force");
            let viscous = |x: &crate::Loads<2>| x.force[a] - x.pressure[a];
            assert!(
                (viscous(&s) - viscous(&l)).abs() < 1e-15,
                "viscous part {a}"
            );
        }
    }

    #[test]
    fn a_free_body_moves_with_the_loads_its_own_acceleration_gives() {
        let (mut b, domain) = light_disc();
        b.begin_step();
        b.sum_stage_loads(&domain);
        let evaluated = b.bodies()[0].stage_loads;
        let placed = pack(&[0.4, -0.7], &2.0);
        // the lag mass from its definition, ghost by ghost
        let mut m = [[0.0; 3]; 3];
        for k in 0..8 {
            let g = &b.ghosts;
            let arm = domain.displacement(&g.position[k], &[1.0, 1.0]);
            let dp = g.force_per_pressure[k];
            let q = g.pressure_per_acceleration[k];
            let force = [dp[0], dp[1], arm[0] * dp[1] - arm[1] * dp[0]];
            let response = [q[0], q[1], -q[0] * arm[1] + q[1] * arm[0]];
            for i in 0..3 {
                for j in 0..3 {
                    m[i][j] += force[i] * response[j];
                }
            }
        }
        // heavier than the body sideways: the lagged stages would not converge
        assert!(
            m[0][0] > 0.05 && m[1][1] > 0.05 && m[2][2] > 0.0001,
            "{m:?}"
        );
        b.solve_free_bodies(&[0.0; 2], &domain);
        b.stage(&[0.0; 2], 0.1, 1.0, true);
        let body = &b.bodies()[0];
        let (a, alpha) = (body.state.acceleration, body.state.angular_acceleration);
        let l = body.stage_loads;
        // Newton with the loads it moved with
        assert!((a[0] - l.force[0] / 0.05).abs() < 1e-12);
        assert!((a[1] - l.force[1] / 0.05).abs() < 1e-12);
        assert!((alpha - l.torque / 0.0001).abs() < 1e-12);
        // and those loads are the evaluated ones at that acceleration
        let solved = pack(&a, &alpha);
        let got = [l.force[0], l.force[1], l.torque];
        let base = [evaluated.force[0], evaluated.force[1], evaluated.torque];
        for i in 0..3 {
            let mut want = base[i];
            for j in 0..3 {
                want -= m[i][j] * (solved[j] - placed[j]);
            }
            assert!((got[i] - want).abs() < 1e-14, "{i}: {} vs {want}", got[i]);
        }
        // the lag changed them: the test is not of a body the correction leaves alone
        assert!((got[0] - base[0]).abs() > 1e-4);
        // and the ghosts' pressure changes, pair by pair, give the fluid the opposite change
        let g = &b.ghosts;
        let mut from_ghosts = [0.0; 3];
        for k in 0..8 {
            let arm = domain.displacement(&g.position[k], &[1.0, 1.0]);
            let df = g.force_per_pressure[k].map(|v| v * g.pressure_change[k]);
            from_ghosts[0] += df[0];
            from_ghosts[1] += df[1];
            from_ghosts[2] += arm[0] * df[1] - arm[1] * df[0];
        }
        for i in 0..3 {
            let d = got[i] - base[i];
            assert!(
                (from_ghosts[i] - d).abs() < 1e-14,
                "{i}: {} vs {d}",
                from_ghosts[i]
            );
        }
    }

    #[test]
    fn without_the_sensitivities_the_loads_are_kept_to_the_bit() {
        let (mut b, domain) = light_disc();
        b.ghosts.force_per_pressure.fill([0.0; 2]);
        b.begin_step();
        b.sum_stage_loads(&domain);
        let evaluated = b.bodies()[0].stage_loads;
        b.solve_free_bodies(&[0.0; 2], &domain);
        b.stage(&[0.0; 2], 0.1, 1.0, true);
        assert_eq!(b.bodies()[0].stage_loads, evaluated);
        assert!(b.ghosts.pressure_change.iter().all(|d| *d == 0.0));
        assert_eq!(
            b.bodies()[0].state.acceleration[0],
            evaluated.force[0] / 0.05
        );
    }

    #[test]
    fn solve_inverts_a_pivoting_system() {
        let mut a = [[0.0; MAX_DOFS]; MAX_DOFS];
        a[0] = [0.0, 2.0, 1.0, 0.0, 0.0, 0.0];
        a[1] = [1.0, 1.0, 0.0, 0.0, 0.0, 0.0];
        a[2] = [3.0, 0.0, 4.0, 0.0, 0.0, 0.0];
        let x = [1.5, -2.0, 0.25, 0.0, 0.0, 0.0];
        let b = times(&a, &x, 3);
        let y = solve(a, b, 3).unwrap();
        for k in 0..3 {
            assert!((y[k] - x[k]).abs() < 1e-14, "{k}: {} vs {}", y[k], x[k]);
        }
        a[2] = [1.0, 3.0, 1.0, 0.0, 0.0, 0.0]; // row 0 + row 1
        assert!(solve(a, b, 3).is_none());
    }
}
