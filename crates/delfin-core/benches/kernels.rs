//! Kernel evaluation cost.
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use delfin_core::{Kernel, QuinticSpline, WendlandC2};

fn kernels(c: &mut Criterion) {
    let radii: Vec<f64> = (0..1024).map(|k| k as f64 * 0.004).collect();
    c.bench_function("wendland_c2_2d_value_and_derivative_x1024", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &r in &radii {
                let (w, d) = <WendlandC2 as Kernel<2>>::value_and_derivative(black_box(r), 1.0);
                s += w + d;
            }
            s
        })
    });
    c.bench_function("quintic_2d_value_and_derivative_x1024", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &r in &radii {
                let (w, d) =
                    <QuinticSpline as Kernel<2>>::value_and_derivative(black_box(r * 0.75), 1.0);
                s += w + d;
            }
            s
        })
    });
}

criterion_group!(benches, kernels);
criterion_main!(benches);
