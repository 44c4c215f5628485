//! Tests of the zero-force search.

use super::*;

fn search(f: impl Fn(f64) -> f64, low: f64, high: f64, runs: usize) -> Search {
    zero_force(|u| Ok::<f64, ()>(f(u)), low, high, 1e-6, runs).unwrap()
}

#[test]
fn the_search_finds_a_zero_inside_its_bracket() {
    // a thrust that falls with speed like a drag ∝ U²: zero at √0.3
    let s = search(|u| 0.3 - u * u, 0.1, 1.0, 12);
    let z = s.zero.unwrap();
    assert!((z - 0.3f64.sqrt()).abs() < 1e-6, "{z}");
    let (a, b) = s.bracket.unwrap();
    assert!(a <= z && z <= b);
    assert!(s.samples.len() <= 12);
    // the same from the other side
    let s = search(|u| u * u - 0.3, 0.1, 1.0, 12);
    assert!((s.zero.unwrap() - 0.3f64.sqrt()).abs() < 1e-6);
}

#[test]
fn the_run_budget_is_kept_and_the_estimate_stays_in_the_bracket() {
    let s = search(|u| (0.4 - u).powi(3) + 0.01 * (0.4 - u), 0.0, 2.0, 4);
    assert_eq!(s.samples.len(), 4);
    let (a, b) = s.bracket.unwrap();
    let z = s.zero.unwrap();
    assert!(a <= z && z <= b, "{a} {z} {b}");
}

#[test]
fn the_estimate_interpolates_the_forces_measured_at_the_bracket_ends() {
    // the Illinois step halves a kept end's force to choose the next speed; the final
    // estimate must use the forces measured there (the Re = 500 towed search, whose
    // settled forces were +0.00125 at 0.19 and −0.00013 at 0.2011 after four runs)
    let measured = [
        (0.19, 1.25194e-3),
        (0.25, -4.73836e-3),
        (0.20254, -8.21647e-5),
    ];
    let mut k = 0;
    let s = zero_force(
        |u: f64| {
            let f = measured.get(k).map_or(-1.31722e-4, |&(v, f)| {
                assert!((u - v).abs() < 1e-3, "{u} {v}");
                f
            });
            k += 1;
            Ok::<f64, ()>(f)
        },
        0.19,
        0.25,
        1e-6,
        4,
    )
    .unwrap();
    assert_eq!(s.samples.len(), 4);
    let (a, b) = s.bracket.unwrap();
    let force_at = |u: f64| s.samples.iter().find(|x| x.speed == u).unwrap().force;
    let (fa, fb) = (force_at(a), force_at(b));
    assert!(fa * fb < 0.0);
    let expected = a - fa * (b - a) / (fb - fa);
    assert!(
        (s.zero.unwrap() - expected).abs() < 1e-12,
        "{:?} {expected}",
        s.zero
    );
    // and for an analytic force stopped by its budget after Illinois steps
    for runs in 3..8 {
        let s = search(|u| (0.4 - u).powi(3) + 0.01 * (0.4 - u), 0.0, 2.0, runs);
        let (a, b) = s.bracket.unwrap();
        let force_at = |u: f64| s.samples.iter().find(|x| x.speed == u).unwrap().force;
        let (fa, fb) = (force_at(a), force_at(b));
        let expected = if fa == fb {
            0.5 * (a + b)
        } else {
            a - fa * (b - a) / (fb - fa)
        };
        assert!((s.zero.unwrap() - expected).abs() < 1e-12, "{runs} runs");
    }
}

#[test]
fn no_sign_change_gives_no_zero() {
    let s = search(|u| -0.1 - u, 0.1, 1.0, 6);
    assert_eq!(s.zero, None);
    assert_eq!(s.samples.len(), 2);
    let s = search(|_| f64::NAN, 0.1, 1.0, 6);
    assert_eq!(s.zero, None);
}

#[test]
fn the_single_crossing_needs_exactly_one_sign_change() {
    let at = |pairs: &[(f64, f64)]| -> Vec<Sample> {
        pairs
            .iter()
            .map(|&(speed, force)| Sample { speed, force })
            .collect()
    };
    // out of order, one change between 0.2 (+0.001) and 0.25 (−0.004): zero at 0.21
    let z = single_crossing(&at(&[(0.25, -0.004), (0.1, 0.008), (0.2, 0.001)])).unwrap();
    assert!((z - 0.21).abs() < 1e-12, "{z}");
    // noise that changes sign twice, no change at all, or too few samples: no zero
    assert_eq!(
        single_crossing(&at(&[
            (0.1, 0.01),
            (0.2, -0.001),
            (0.21, 0.001),
            (0.3, -0.01)
        ])),
        None
    );
    assert_eq!(single_crossing(&at(&[(0.1, 0.01), (0.2, 0.001)])), None);
    assert_eq!(single_crossing(&at(&[(0.1, 0.01)])), None);
    // a failed run (NaN) is left out
    let z = single_crossing(&at(&[(0.1, 0.01), (0.15, f64::NAN), (0.3, -0.01)])).unwrap();
    assert!((z - 0.2).abs() < 1e-12);
}

#[test]
fn a_linear_force_is_solved_at_once() {
    let s = search(|u| 0.5 - u, 0.1, 1.0, 6);
    assert!((s.zero.unwrap() - 0.5).abs() < 1e-12);
    assert_eq!(s.samples.len(), 3);
}
