//! A body's shape can deform within its rigid frame (`delfin_core::boundary::Deformation`). A
//! deformation that is a pure rigid rotation gives what the rigid path gives for the same
//! rotation: the loads and the trajectory of a free, asymmetric body agree to round-off.

use delfin_cases::numerics::geometry::fluid_lattice;
use delfin_core::boundary::{Deformation, DeformedPoint, FreeDofs};
use delfin_core::{
    BodyState, Boundary, Dim, Domain, GhostPoint, RigidMotion, Rotations, SchemeKind,
    SchemeParameters, Shape, Simulation, Slip,
};

/// A rigid rotation at Ω about the frame's origin, written as a deformation.
struct Spin(f64);

impl Deformation<2> for Spin {
    fn point(&self, x: &[f64; 2], n: &[f64; 2], t: f64) -> DeformedPoint<2> {
        let angle = self.0 * t;
        let p = Dim::<2>::rotate(&angle, x);
        let v = Dim::<2>::cross(&self.0, &p);
        DeformedPoint {
            position: p,
            velocity: v,
            acceleration: Dim::<2>::cross(&self.0, &v),
            normal: Dim::<2>::rotate(&angle, n),
        }
    }
}

/// An L-shaped body on the lattice (a bar with a nub at one end), centred on its centre of
/// mass `centre`; each point's normal is that of the nearest side of its rectangle.
fn l_shape(dx: f64, h: f64, centre: [f64; 2]) -> Vec<GhostPoint<2>> {
    let rectangles = [([-0.15, -0.04], [0.15, 0.04]), ([0.07, 0.04], [0.15, 0.12])];
    let mut points: Vec<GhostPoint<2>> = Vec::new();
    let n = (0.4 / dx) as i64;
    for j in -n..n {
        for i in -n..n {
            let p = [(i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx];
            let inside = rectangles
                .iter()
                .find(|(lo, hi)| p[0] > lo[0] && p[0] < hi[0] && p[1] > lo[1] && p[1] < hi[1]);
            if let Some((lo, hi)) = inside {
                let sides = [
                    (p[0] - lo[0], [-1.0, 0.0]),
                    (hi[0] - p[0], [1.0, 0.0]),
                    (p[1] - lo[1], [0.0, -1.0]),
                    (hi[1] - p[1], [0.0, 1.0]),
                ];
                let normal = sides.iter().min_by(|a, b| a.0.total_cmp(&b.0)).unwrap().1;
                points.push(GhostPoint {
                    position: p,
                    normal,
                    volume: dx * dx,
                    smoothing_length: h,
                });
            }
        }
    }
    // centre the body on its centre of mass, then place it
    let k = points.len() as f64;
    let mut c = [0.0; 2];
    for p in &points {
        c[0] += p.position[0] / k;
        c[1] += p.position[1] / k;
    }
    for p in &mut points {
        p.position = [
            p.position[0] - c[0] + centre[0],
            p.position[1] - c[1] + centre[1],
        ];
    }
    points
}

struct Run {
    centres: Vec<[f64; 2]>,
    forces: Vec<[f64; 2]>,
    torques: Vec<f64>,
}

fn run(deforming: bool) -> Run {
    let dx = 1.0 / 40.0;
    let omega = 2.0;
    let prm = SchemeParameters::preset(SchemeKind::DeltaPlus, dx, 1.0, 10.0, 0.01, 1.0);
    let centre = [0.5, 0.5];
    let points = l_shape(dx, prm.h(), centre);
    let inside = |x: f64, y: f64| {
        points
            .iter()
            .any(|p| (p.position[0] - x).abs() < 0.5 * dx && (p.position[1] - y).abs() < 0.5 * dx)
    };
    let fluid = fluid_lattice(
        [0.0, 0.0],
        [1.0, 1.0],
        dx,
        prm.h(),
        |_, _| 1.0,
        |x, y| !inside(x, y),
    )
    .expect("lattice");
    let mass = points.len() as f64 * dx * dx;
    let mut state = BodyState::at_rest(centre);
    if !deforming {
        state.angular_velocity = omega;
    }
    let motion = RigidMotion::Free {
        mass,
        inertia: 1.0,
        dofs: FreeDofs {
            translation: [true, true],
            rotation: false,
        },
    };
    let mut boundary = Boundary::new();
    let b = boundary.add_body(
        "l",
        motion,
        Slip::NoSlip,
        state,
        &points,
        fluid.len() as u64,
    );
    if deforming {
        let mass_points = points
            .iter()
            .map(|p| {
                (
                    [p.position[0] - centre[0], p.position[1] - centre[1]],
                    p.volume,
                )
            })
            .collect();
        boundary.set_shape(
            b,
            Shape::Deforming {
                deformation: Box::new(Spin(omega)),
                mass_points,
            },
        );
    }
    let domain = Domain::periodic([0.0, 0.0], [1.0, 1.0]);
    let mut sim = Simulation::with_boundary(prm, fluid, boundary, domain).unwrap();
    let mut r = Run {
        centres: Vec::new(),
        forces: Vec::new(),
        torques: Vec::new(),
    };
    for _ in 0..40 {
        sim.step(f64::INFINITY).unwrap();
        let body = &sim.boundary.bodies()[0];
        r.centres.push(body.state.centre);
        r.forces.push(body.loads.force);
        r.torques.push(body.loads.torque);
    }
    r
}

#[test]
fn a_rigid_rotation_written_as_a_deformation_gives_the_rigid_loads_and_trajectory() {
    let rigid = run(false);
    let deforming = run(true);
    let scale_f = rigid
        .forces
        .iter()
        .flatten()
        .fold(0.0f64, |m, f| m.max(f.abs()));
    let scale_t = rigid.torques.iter().fold(0.0f64, |m, t| m.max(t.abs()));
    // the rotation loads the body: an asymmetric shape feels a net force and a torque
    assert!(scale_f > 1e-4 && scale_t > 1e-5, "{scale_f} {scale_t}");
    let mut moved = 0.0f64;
    for k in 0..rigid.centres.len() {
        for a in 0..2 {
            let df = (rigid.forces[k][a] - deforming.forces[k][a]).abs();
            assert!(
                df <= 1e-9 * scale_f,
                "step {k}: force {df:e} of {scale_f:e}"
            );
            let dx = (rigid.centres[k][a] - deforming.centres[k][a]).abs();
            assert!(dx <= 1e-12, "step {k}: centre differs by {dx:e}");
            moved = moved.max((rigid.centres[k][a] - 0.5).abs());
        }
        let dt = (rigid.torques[k] - deforming.torques[k]).abs();
        assert!(
            dt <= 1e-9 * scale_t,
            "step {k}: torque {dt:e} of {scale_t:e}"
        );
    }
    // and the body moved under those loads
    assert!(moved > 1e-8, "{moved}");
}
