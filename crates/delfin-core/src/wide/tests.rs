//! Every vector path against the portable one, operation by operation, bit for bit.

use super::*;

use crate::lanes::SPECIAL_VALUES as VALUES;

fn same_bits(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// Lane `l` of the left operand and of the right one, for a shift `k` through the values.
fn operands(k: usize) -> ([f64; MAX_LANES], [f64; MAX_LANES]) {
    let n = VALUES.len();
    (
        std::array::from_fn(|l| VALUES[(k + l) % n]),
        std::array::from_fn(|l| VALUES[(k * 5 + 3 * l + 1) % n]),
    )
}

/// Each operation of `V`, lane by lane against the scalar operation.
fn check_path<V: Wide>() {
    let w = 2 * V::GROUP;
    let check = |got: V, want: &dyn Fn(usize) -> f64, what: &str| {
        let g = got.to_array();
        for l in 0..w {
            assert!(
                same_bits(g[l], want(l)),
                "{} {what} lane {l}: {} against {}",
                V::NAME,
                g[l],
                want(l)
            );
        }
    };
    for k in 0..VALUES.len() * VALUES.len() {
        let (a, b) = operands(k);
        let (x, y) = (V::from_fn(|l| a[l]), V::from_fn(|l| b[l]));
        check(x + y, &|l| a[l] + b[l], "add");
        check(x - y, &|l| a[l] - b[l], "sub");
        check(x * y, &|l| a[l] * b[l], "mul");
        check(x / y, &|l| a[l] / b[l], "div");
        check(-x, &|l| -a[l], "neg");
        check(x.sqrt(), &|l| a[l].sqrt(), "sqrt");
        check(x.max(y), &|l| if a[l] > b[l] { a[l] } else { b[l] }, "max");
        check(x.max(V::splat(0.0)), &|l| a[l].max(0.0), "max 0");
        let two = V::splat(2.0);
        check(
            x.where_greater(y, two),
            &|l| if a[l] > b[l] { 2.0 } else { 0.0 },
            ">",
        );
        check(
            x.where_less(y, two),
            &|l| if a[l] < b[l] { 2.0 } else { 0.0 },
            "<",
        );
        let mask = (k % 256) as u8;
        check(
            x.replaced(mask, 9.5),
            &|l| if mask & (1 << l) != 0 { 9.5 } else { a[l] },
            "replaced",
        );
        check(
            V::per_destination(|d| a[(3 * d) % MAX_LANES]),
            &|l| a[(3 * (l / 2)) % MAX_LANES],
            "per destination",
        );
        let sums = x.sums();
        for d in 0..V::GROUP {
            assert!(same_bits(sums[d], a[2 * d] + a[2 * d + 1]), "sums");
        }
        check(V::splat(a[0]), &|_| a[0], "splat");
    }
}

#[test]
fn every_path_gives_the_scalar_bits() {
    check_path::<Portable>();
    check_path::<F64x2>();
    #[cfg(target_arch = "x86_64")]
    {
        if Path::Avx2.available() {
            // SAFETY: AVX2 (and so AVX) is present
            unsafe { avx2_checks() };
        }
        if Path::Avx512.available() {
            // SAFETY: AVX-512F is present
            unsafe { avx512_checks() };
        }
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn avx2_checks() {
    check_path::<Avx2>();
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn avx512_checks() {
    check_path::<Avx512>();
}

/// The steps visit every neighbour of every destination once, in list order, two per
/// destination per step, and pad the rest.
fn check_steps<V: Wide>() {
    let lists: Vec<Vec<u32>> = vec![
        (10..17).collect(),
        vec![],
        (20..24).collect(),
        (30..41).collect(),
    ];
    for skip in 0..lists.len() {
        let mut group: [&[u32]; MAX_GROUP] = [&[]; MAX_GROUP];
        for d in 0..V::GROUP {
            group[d] = &lists[(skip + d) % lists.len()];
        }
        let mut seen = vec![Vec::new(); V::GROUP];
        let mut steps = 0;
        for (lanes, pad) in Steps::<V, 2>::of(&group, 41) {
            let idx = lanes.idx;
            for l in 0..2 * V::GROUP {
                let (d, e) = (l / 2, l % 2);
                match group[d].get(2 * steps + e) {
                    Some(&j) => {
                        assert_eq!(pad & (1 << l), 0);
                        assert_eq!(idx[l], j as usize);
                        seen[d].push(j);
                    }
                    None => {
                        assert_ne!(pad & (1 << l), 0);
                        assert_eq!(idx[l], 0);
                    }
                }
            }
            steps += 1;
        }
        let longest = group[..V::GROUP].iter().map(|l| l.len()).max().unwrap();
        assert_eq!(steps, longest.div_ceil(2));
        for d in 0..V::GROUP {
            assert_eq!(seen[d], group[d]);
        }
    }
}

#[test]
fn steps_cover_each_list_in_order() {
    check_steps::<Portable>();
    check_steps::<F64x2>();
    #[cfg(target_arch = "x86_64")]
    {
        check_steps::<Avx2>();
        check_steps::<Avx512>();
    }
}

#[test]
#[should_panic(expected = "a neighbour index past the sources")]
fn steps_refuse_an_index_past_the_sources() {
    let list = [3u32, 7, 12];
    let group: [&[u32]; MAX_GROUP] = [&list, &[], &[], &[]];
    let _ = Steps::<F64x2, 2>::of(&group, 12);
}

#[test]
fn sources_gather_each_lane() {
    let a: Vec<f64> = (0..20).map(|j| j as f64 * 0.5).collect();
    let v: Vec<[f64; 2]> = (0..20).map(|j| [j as f64, -(j as f64)]).collect();
    let list = [4u32, 9, 17];
    let group: [&[u32]; MAX_GROUP] = [&list, &list, &list, &list];
    let (sa, sv) = (Source::new(&a, 20), Source::new(&v, 20));
    for (lanes, _) in Steps::<Portable, 2>::of(&group, 20) {
        let g = sa.at::<Portable>(&lanes).to_array();
        let gv = sv.at::<Portable>(&lanes, 1).to_array();
        for l in 0..2 {
            assert_eq!(g[l], a[lanes.idx[l]]);
            assert_eq!(gv[l], v[lanes.idx[l]][1]);
        }
    }
}

#[test]
fn paths_are_named_and_detected() {
    for p in Path::ALL {
        assert_eq!(Path::from_name(p.name()), Some(p));
    }
    assert_eq!(Path::from_name("avx1024"), None);
    assert!(Path::Portable.available());
    assert!(Path::detected().available());
}
