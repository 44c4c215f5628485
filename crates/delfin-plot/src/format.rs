//! Number formatting for axis ticks and value labels.

/// Unicode superscript digits for exponents.
fn superscript(n: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut s = String::new();
    if n < 0 {
        s.push('⁻');
    }
    for c in n.unsigned_abs().to_string().chars() {
        s.push(DIGITS[c as usize - '0' as usize]);
    }
    s
}

/// Uses a typographic minus sign.
fn minus(s: String) -> String {
    match s.strip_prefix('-') {
        Some(rest) => format!("−{rest}"),
        None => s,
    }
}

/// Removes trailing zeros (and a trailing point) from a decimal string.
fn trim(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        s
    }
}

/// Smallest number of decimals that shows `step` exactly (at most 12).
fn decimals_for(step: f64) -> usize {
    let step = step.abs();
    if step == 0.0 || !step.is_finite() {
        return 0;
    }
    (0..=12)
        .find(|&d| {
            let scaled = step * 10f64.powi(d as i32);
            (scaled - scaled.round()).abs() <= 1e-6 * scaled
        })
        .unwrap_or(12)
}

/// `m×10ⁿ` with at most `decimals` mantissa decimals (trailing zeros trimmed);
/// `10ⁿ` when the mantissa is one.
fn scientific(v: f64, decimals: usize) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let mut e = v.abs().log10().floor() as i32;
    let mut m = v / 10f64.powi(e);
    let r = 10f64.powi(decimals as i32);
    m = (m * r).round() / r;
    if m.abs() >= 10.0 {
        m /= 10.0;
        e += 1;
    }
    let ms = trim(format!("{m:.decimals$}"));
    match ms.as_str() {
        "1" => format!("10{}", superscript(e)),
        "-1" => format!("−10{}", superscript(e)),
        _ => format!("{}×10{}", minus(ms), superscript(e)),
    }
}

/// Labels for the evenly spaced ticks of a linear axis, consistent in their
/// number of decimals.
#[derive(Debug, Clone, Copy)]
pub(super) struct LinearTicks {
    step: f64,
    decimals: usize,
    sci: bool,
}

impl LinearTicks {
    /// Chooses a format for the given tick positions.
    pub(super) fn new(ticks: &[f64]) -> Self {
        let max_abs = ticks.iter().fold(0.0f64, |m, t| m.max(t.abs()));
        let step = match ticks {
            [a, b, ..] => (b - a).abs(),
            _ => max_abs.max(1.0),
        };
        let sci = max_abs >= 1e5 || (max_abs > 0.0 && max_abs < 1e-3);
        Self {
            step,
            decimals: decimals_for(step),
            sci,
        }
    }

    /// The label of tick `v`.
    pub(super) fn label(&self, v: f64) -> String {
        // Snap to the tick grid to hide rounding noise (0.30000000000000004).
        let v = if self.step > 0.0 {
            (v / self.step).round() * self.step
        } else {
            v
        };
        if v == 0.0 && self.sci {
            return "0".into();
        }
        if self.sci {
            let e = v.abs().log10().floor() as i32;
            scientific(v, decimals_for(self.step / 10f64.powi(e)).min(6))
        } else {
            minus(format!("{:.*}", self.decimals, v + 0.0))
        }
    }
}

/// Label of a tick on a logarithmic axis.
pub(super) fn log_tick(v: f64) -> String {
    scientific(v, 2)
}

/// A value printed with about four significant digits.
pub(super) fn value_label(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if (1e-3..1e5).contains(&a) {
        let d = (3 - a.log10().floor() as i32).max(0) as usize;
        minus(trim(format!("{v:.d$}")))
    } else {
        scientific(v, 3)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_ticks() {
        let f = LinearTicks::new(&[0.0, 0.5, 1.0]);
        assert_eq!(f.label(0.5), "0.5");
        assert_eq!(f.label(1.0), "1.0");
        assert_eq!(f.label(0.0), "0.0");
        assert_eq!(f.label(-0.0), "0.0");
        assert_eq!(
            LinearTicks::new(&[0.1, 0.2, 0.3]).label(0.30000000000000004),
            "0.3"
        );
        assert_eq!(LinearTicks::new(&[-20.0, 0.0, 20.0]).label(-20.0), "−20");
        let small = LinearTicks::new(&[0.0, 2e-4, 4e-4]);
        assert_eq!(small.label(4e-4), "4×10⁻⁴");
        assert_eq!(LinearTicks::new(&[1e5, 2e5]).label(1e5), "10⁵");
    }

    #[test]
    fn log_and_values() {
        assert_eq!(log_tick(1e-3), "10⁻³");
        assert_eq!(log_tick(1.0), "10⁰");
        assert_eq!(log_tick(2e-3), "2×10⁻³");
        assert_eq!(value_label(1234.5678), "1235");
        assert_eq!(value_label(0.012345), "0.01235");
        assert_eq!(value_label(2.5), "2.5");
        assert_eq!(value_label(-3.0), "−3");
        assert_eq!(value_label(1.5e-7), "1.5×10⁻⁷");
        assert_eq!(value_label(1.23456e6), "1.235×10⁶");
        assert_eq!(value_label(9.99996e5), "10⁶");
    }
}
