use super::*;
use proptest::prelude::*;

fn brute_force<const D: usize>(x: &[Vector<D>], domain: &Domain<D>, radius: f64) -> Vec<Vec<u32>> {
    (0..x.len())
        .map(|i| {
            let mut v: Vec<u32> = (0..x.len())
                .filter(|&j| {
                    j != i
                        && crate::vector::norm2(&domain.displacement(&x[i], &x[j]))
                            < radius * radius
                })
                .map(|j| j as u32)
                .collect();
            v.sort_unstable();
            v
        })
        .collect()
}

fn check<const D: usize>(x: &[Vector<D>], domain: &Domain<D>, radius: f64) {
    let mut grid = CellGrid::default();
    grid.build(x, domain, radius).unwrap();
    let mut list = NeighbourList::default();
    list.build(x, x, &grid, domain, radius, true);
    let reference = brute_force(x, domain, radius);
    for i in 0..x.len() {
        let mut got = list.of(i).to_vec();
        got.sort_unstable();
        assert_eq!(got, reference[i], "particle {i}");
    }
    // the grid ordering is a permutation
    let mut order = grid.ordering().to_vec();
    order.sort_unstable();
    assert_eq!(order, (0..x.len() as u32).collect::<Vec<_>>());
}

fn lattice(n: usize, l: f64) -> Vec<[f64; 2]> {
    let dx = l / n as f64;
    let mut x = Vec::new();
    for j in 0..n {
        for i in 0..n {
            x.push([(i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx]);
        }
    }
    x
}

#[test]
fn lattice_periodic_counts() {
    let x = lattice(20, 1.0);
    let d = Domain::periodic([0.0, 0.0], [1.0, 1.0]);
    check(&x, &d, 0.16);
    // every particle on a periodic lattice has the same count
    let mut grid = CellGrid::default();
    grid.build(&x, &d, 0.16).unwrap();
    let mut list = NeighbourList::default();
    list.build(&x, &x, &grid, &d, 0.16, true);
    let c0 = list.of(0).len();
    assert!((0..x.len()).all(|i| list.of(i).len() == c0));
}

#[test]
fn small_periodic_box_two_cells() {
    // two cells per axis: neighbour cells must not be visited twice
    let x = lattice(6, 1.0);
    let d = Domain::periodic([0.0, 0.0], [1.0, 1.0]);
    check(&x, &d, 0.45);
    assert!(CellGrid::default().build(&x, &d, 0.6).is_err());
}

#[test]
fn open_box_3d() {
    let mut x = Vec::new();
    for k in 0..6 {
        for j in 0..6 {
            for i in 0..6 {
                let f = (i * 7 + j * 13 + k * 29) as f64 * 0.0137 % 0.05;
                x.push([
                    i as f64 * 0.1 + f,
                    j as f64 * 0.1 - f,
                    k as f64 * 0.1 + 0.5 * f,
                ]);
            }
        }
    }
    let d = Domain {
        lower: [0.0; 3],
        upper: [1.0; 3],
        periodic: [false; 3],
    };
    check(&x, &d, 0.17);
    // a periodic box holds its particles: wrap the few that lie just outside it
    let dp = Domain::periodic([0.0; 3], [0.6; 3]);
    for p in x.iter_mut() {
        dp.wrap(p);
    }
    check(&x, &dp, 0.17);
}

#[test]
fn verlet_skin_rebuilds_only_when_needed() {
    let mut x = lattice(16, 1.0);
    let d = Domain::periodic([0.0, 0.0], [1.0, 1.0]);
    let mut s = NeighbourSearch::new(0.15, 0.04);
    assert!(s.update(&x, &d).unwrap());
    x[3][0] += 0.019;
    assert!(!s.update(&x, &d).unwrap());
    x[3][0] += 0.002;
    assert!(s.update(&x, &d).unwrap());
    assert_eq!(s.builds(), 2);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn random_periodic_2d(points in prop::collection::vec((0.0f64..1.0, 0.0f64..2.0), 1..300), radius in 0.05f64..0.5) {
        let x: Vec<[f64; 2]> = points.into_iter().map(|(a, b)| [a, b]).collect();
        let d = Domain::periodic([0.0, 0.0], [1.0, 2.0]);
        check(&x, &d, radius);
    }

    #[test]
    fn perturbed_lattice_open_2d(seed in prop::collection::vec((-0.5f64..0.5, -0.5f64..0.5), 144), radius in 0.05f64..0.3) {
        let mut x = lattice(12, 1.0);
        for (p, (a, b)) in x.iter_mut().zip(seed) {
            p[0] += a / 12.0;
            p[1] += b / 12.0;
        }
        let d = Domain { lower: [0.0, 0.0], upper: [1.0, 1.0], periodic: [false, true] };
        check(&x, &d, radius);
    }

    #[test]
    fn random_periodic_3d(points in prop::collection::vec((0.0f64..1.0, 0.0f64..1.0, 0.0f64..1.0), 1..200), radius in 0.1f64..0.45) {
        let x: Vec<[f64; 3]> = points.into_iter().map(|(a, b, c)| [a, b, c]).collect();
        let d = Domain::periodic([0.0; 3], [1.0; 3]);
        check(&x, &d, radius);
    }
}

#[test]
fn a_list_rebuilt_from_its_rows_walks_the_same_pairs() {
    // an open box: the counts differ near the edges, so the rows have different lengths
    let x = lattice(12, 1.0);
    let d = Domain {
        lower: [0.0, 0.0],
        upper: [1.0, 1.0],
        periodic: [false, false],
    };
    let mut grid = CellGrid::default();
    grid.build(&x, &d, 0.2).unwrap();
    let mut list = NeighbourList::default();
    list.build(&x, &x, &grid, &d, 0.2, true);
    let counts: Vec<u32> = (0..list.len()).map(|i| list.of(i).len() as u32).collect();
    let rows: Vec<u32> = (0..list.len()).flat_map(|i| list.of(i).to_vec()).collect();
    assert!(counts.iter().min() < counts.iter().max());
    let rebuilt = NeighbourList::from_rows(&counts, &rows);
    assert_eq!(rebuilt.len(), list.len());
    assert_eq!(rebuilt.pairs(), list.pairs());
    assert!((0..list.len()).all(|i| rebuilt.of(i) == list.of(i)));
}
