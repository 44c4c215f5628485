//! A time step allocates nothing once the work arrays are warmed up (counting allocator).
//! This file holds one test so that no other test thread allocates while it counts.

use delfin_cases::swimmer::fixed::SwimmerFixed;
use delfin_cases::swimmer::free::Swimmer;
use delfin_cases::taylor_green::TaylorGreen;
use delfin_cases::walls::cylinder::Cylinder;
use delfin_cases::walls::hydrostatic::Hydrostatic;
use delfin_cases::Case;
use delfin_core::schemes::SchemeKind;
use delfin_core::Simulation;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

struct Counting;
static COUNTING: AtomicBool = AtomicBool::new(false);
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn time_steps_do_not_allocate() {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    for kind in SchemeKind::ALL {
        let case = TaylorGreen {
            nx: 24,
            perturb: 0.1,
            ..Default::default()
        };
        let prm = case.scheme_parameters(kind);
        let fluid = case.build_fluid(&prm);
        let count = pool.install(|| {
            let mut sim = Simulation::new(prm, fluid, case.domain()).unwrap();
            sim.resort_interval = 5;
            // warm up: first neighbour builds and re-sorts size every buffer
            for _ in 0..12 {
                sim.step(f64::INFINITY).unwrap();
            }
            ALLOCATIONS.store(0, Ordering::SeqCst);
            COUNTING.store(true, Ordering::SeqCst);
            for _ in 0..20 {
                sim.step(f64::INFINITY).unwrap();
            }
            COUNTING.store(false, Ordering::SeqCst);
            ALLOCATIONS.load(Ordering::SeqCst)
        });
        assert_eq!(
            count,
            0,
            "{} allocated {count} times in 20 steps",
            kind.name()
        );
    }
    // with walls and bodies: the towed cylinder, the heaving disc, and the swimmer free (a
    // deforming free body: its mass properties every evaluation) and towed
    let presets: [Box<dyn Case>; 5] = [
        Box::new(Cylinder {
            nx: 6,
            tf: Some(4.0),
            length: Some(14.0),
            width: 6.0,
            ..Default::default()
        }),
        // the corrected viscous term's extra pass (its corrections are sized with the fluid)
        Box::new(Cylinder {
            nx: 6,
            tf: Some(4.0),
            length: Some(14.0),
            width: 6.0,
            viscous_term: delfin_core::ViscousTerm::Corrected,
            ..Default::default()
        }),
        Box::new(Hydrostatic {
            nx: 16,
            disc_radius: 0.15,
            disc_free: true,
            disc_density: 2.0,
            ..Default::default()
        }),
        Box::new(Swimmer {
            nx: 30,
            cycles: 0.3,
            length: 3.0,
            width: 1.0,
            start: 1.3,
            free_sway: true,
            free_yaw: true,
            ..Default::default()
        }),
        Box::new(SwimmerFixed {
            nx: 30,
            cycles: 0.2,
            length: Some(3.0),
            width: 1.0,
            start: 1.3,
            speed: 0.3,
            ..Default::default()
        }),
    ];
    for preset in presets {
        let setup = preset.setup().unwrap();
        let count = pool.install(|| {
            let mut sim = Simulation::with_boundary(
                setup.parameters,
                setup.fluid,
                setup.boundary,
                setup.domain,
            )
            .unwrap();
            sim.resort_interval = 5;
            for _ in 0..12 {
                sim.step(f64::INFINITY).unwrap();
            }
            ALLOCATIONS.store(0, Ordering::SeqCst);
            COUNTING.store(true, Ordering::SeqCst);
            for _ in 0..20 {
                sim.step(f64::INFINITY).unwrap();
            }
            COUNTING.store(false, Ordering::SeqCst);
            ALLOCATIONS.load(Ordering::SeqCst)
        });
        assert_eq!(
            count,
            0,
            "{} allocated {count} times in 20 steps",
            preset.name()
        );
    }
}
