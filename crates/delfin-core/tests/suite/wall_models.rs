//! The wall model is chosen per body: a body that names none takes its scheme's, a body may
//! name its scheme's own, and a model the scheme does not implement is refused when the
//! simulation is built, with an error naming the body, the model and what the scheme has.

use delfin_core::schemes::SchemeError;
use delfin_core::{
    BodyState, Boundary, Domain, GhostPoint, ParticleSet, RigidMotion, SchemeKind,
    SchemeParameters, Simulation, Slip, StepError, WallModel,
};

const N: usize = 16;
const DX: f64 = 1.0 / N as f64;

/// A periodic channel over a fixed floor of four ghost rows, its floor's model `model`.
fn channel(kind: SchemeKind, model: Option<WallModel>) -> Result<Simulation<2>, StepError> {
    let prm = SchemeParameters::preset(kind, DX, 1.0, 10.0, 0.01, 1.0);
    let h = prm.h();
    let mut fluid = ParticleSet::with_capacity(N * N);
    for j in 0..N {
        for i in 0..N {
            let x = [(i as f64 + 0.5) * DX, (j as f64 + 0.5) * DX];
            fluid.push(x, [0.0; 2], 1.0, 0.0, DX * DX, h, (j * N + i) as u64);
        }
    }
    let mut floor = Vec::new();
    for k in 0..4 {
        for i in 0..N {
            floor.push(GhostPoint {
                position: [(i as f64 + 0.5) * DX, -(k as f64 + 0.5) * DX],
                normal: [0.0, 1.0],
                volume: DX * DX,
                smoothing_length: h,
            });
        }
    }
    let mut boundary = Boundary::new();
    let b = boundary.add_body(
        "floor",
        RigidMotion::Fixed,
        Slip::NoSlip,
        BodyState::at_rest([0.5, 0.0]),
        &floor,
        (N * N) as u64,
    );
    if let Some(m) = model {
        boundary.set_wall_model(b, m);
    }
    let domain = Domain {
        lower: [0.0, -0.5],
        upper: [1.0, 1.5],
        periodic: [true, false],
    };
    Simulation::with_boundary(prm, fluid, boundary, domain)
}

#[test]
fn each_scheme_takes_its_own_wall_model_and_refuses_the_others() {
    for kind in SchemeKind::ALL {
        let own = kind.wall_model();
        for model in [None, Some(own)] {
            if let Err(e) = channel(kind, model) {
                panic!("{} with {model:?}: {e}", kind.name());
            }
        }
        for model in WallModel::ALL.into_iter().filter(|m| *m != own) {
            let Err(StepError::Scheme(e)) = channel(kind, Some(model)) else {
                panic!("{} took the {} wall model", kind.name(), model.name());
            };
            assert!(matches!(e, SchemeError::WallModel { model: m, .. } if m == model));
            let text = e.to_string();
            assert!(
                text.contains("body `floor`")
                    && text.contains(model.name())
                    && text.contains(&format!("it implements: {}", own.name())),
                "{text}"
            );
        }
    }
}
