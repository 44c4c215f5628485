//! Number formatting shared by the text writers.

/// Formats `x` so that parsing the text gives back exactly `x`, keeping it short:
/// plain decimal (`{}`) for ordinary magnitudes, scientific (`{:e}`) for very
/// small or very large ones (where `{}` would print hundreds of digits).
/// Non-finite values print as `NaN`, `inf` and `-inf`.
pub(crate) fn fmt_roundtrip(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || !x.is_finite() || (1e-5..1e16).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::fmt_roundtrip;

    #[test]
    fn short_and_exact() {
        assert_eq!(fmt_roundtrip(0.5), "0.5");
        assert_eq!(fmt_roundtrip(1.0), "1");
        assert_eq!(fmt_roundtrip(-0.0), "-0");
        assert_eq!(fmt_roundtrip(1e-300), "1e-300");
        assert_eq!(fmt_roundtrip(2.5e20), "2.5e20");
        assert_eq!(fmt_roundtrip(f64::NAN), "NaN");
        for x in [
            0.1,
            1.0 / 3.0,
            1e-5,
            9.99e-6,
            1e16,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
        ] {
            assert_eq!(fmt_roundtrip(x).parse::<f64>().unwrap(), x);
        }
    }
}
