//! The computational box: bounds and periodicity per axis, minimum-image displacements.

use crate::vector::Vector;

/// An axis-aligned box, periodic or open along each axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Domain<const D: usize> {
    /// Lower corner.
    pub lower: Vector<D>,
    /// Upper corner.
    pub upper: Vector<D>,
    /// Periodicity per axis.
    pub periodic: [bool; D],
}

impl<const D: usize> Domain<D> {
    /// A box periodic along every axis.
    pub fn periodic(lower: Vector<D>, upper: Vector<D>) -> Self {
        Domain {
            lower,
            upper,
            periodic: [true; D],
        }
    }

    /// Edge lengths.
    pub fn length(&self) -> Vector<D> {
        let mut l = [0.0; D];
        for k in 0..D {
            l[k] = self.upper[k] - self.lower[k];
        }
        l
    }

    /// `r_ij = r_i − r_j` with the minimum-image convention along periodic axes.
    #[inline(always)]
    pub fn displacement(&self, a: &Vector<D>, b: &Vector<D>) -> Vector<D> {
        let mut d = [0.0; D];
        for k in 0..D {
            let mut v = a[k] - b[k];
            if self.periodic[k] {
                // Both points lie in the box, so |v| < l and one conditional shift gives the
                // minimum image; written as selects so the pair loop stays branch-free (and
                // without a libm `round` call on targets lacking SSE4.1).
                let l = self.upper[k] - self.lower[k];
                let half = 0.5 * l;
                v -= if v > half { l } else { 0.0 };
                v += if v < -half { l } else { 0.0 };
            }
            d[k] = v;
        }
        d
    }

    /// Wraps a position back into the box along periodic axes.
    #[inline(always)]
    pub fn wrap(&self, x: &mut Vector<D>) {
        for k in 0..D {
            if self.periodic[k] {
                let l = self.upper[k] - self.lower[k];
                let mut v = x[k] - self.lower[k];
                v -= l * floor(v / l);
                // floor can leave v == l for tiny negative inputs
                if v >= l {
                    v -= l;
                }
                x[k] = self.lower[k] + v;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn minimum_image_and_wrap() {
        let d = Domain::periodic([0.0, 0.0], [1.0, 2.0]);
        let r = d.displacement(&[0.05, 0.1], &[0.95, 1.9]);
        assert!((r[0] - 0.1).abs() < 1e-15 && (r[1] - 0.2).abs() < 1e-15);
        let mut x = [-0.25, 2.5];
        d.wrap(&mut x);
        assert!((x[0] - 0.75).abs() < 1e-15 && (x[1] - 0.5).abs() < 1e-15);
        let mut y = [-1e-18, 0.0];
        d.wrap(&mut y);
        assert!(y[0] >= 0.0 && y[0] < 1.0);
    }
}

/// `x.floor()`, bit for bit (signed zeros, infinities and NaN included), without the C
/// library's call that generic x86-64 makes for it: truncation by the integer conversion,
/// one down where that rounded up.
#[inline(always)]
fn floor(x: f64) -> f64 {
    // below 2^52 in magnitude, where a value can have a fraction at all
    if x.abs() < 4_503_599_627_370_496.0 {
        let t = x as i64 as f64;
        let f = if t > x { t - 1.0 } else { t };
        // floor keeps the sign of a zero (−0.0 and −0.3 → −0.0 and −1.0, +0.3 → +0.0)
        if f == 0.0 {
            f.copysign(x)
        } else {
            f
        }
    } else {
        // integers already, or infinite, or NaN
        x.floor()
    }
}

#[cfg(test)]
mod floor_tests {
    #[test]
    fn floor_gives_the_bits_of_f64_floor() {
        let mut values = vec![
            0.0,
            -0.0,
            0.3,
            -0.3,
            1.0,
            -1.0,
            -1.5,
            2.5,
            1e-300,
            -1e-300,
            f64::MIN_POSITIVE,
            4_503_599_627_370_495.5,
            -4_503_599_627_370_495.5,
            4_503_599_627_370_496.0,
            1e300,
            -1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        let mut seed = 1u64;
        for _ in 0..10_000 {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
            values.push((u - 0.5) * 64.0);
            values.push(f64::from_bits(seed));
        }
        for x in values {
            let (a, b) = (super::floor(x), x.floor());
            assert!(
                a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
                "floor({x:e}): {a:e} against {b:e}"
            );
        }
    }
}
