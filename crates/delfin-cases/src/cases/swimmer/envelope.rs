//! The swimmer's amplitude envelope as a case key (docs/theory.md §14.3): the
//! paper's `h_max a1(ξ)` (Sun, Colagrossi & Zhang 2018, TAML 8:115, Eq. 4, after Yang et al.
//! 2008) or a quadratic `c0 + c1 ξ + c2 ξ²` (the carangiform and anguilliform families:
//! Videler & Hess 1984, JEB 109:209; Kern & Koumoutsakos 2006, JEB 209:4841), scaled so that
//! `h_max` stays the tail's half-amplitude.

use super::kinematics::Envelope;
use crate::case::checks::check_range;
use crate::ParameterError;

/// What the `envelope` key takes.
pub const ENVELOPES: &str = "paper (h_max a1(ξ), the paper's Eq. 4) or quadratic (envelope_c0 + envelope_c1 ξ + envelope_c2 ξ², scaled to h_max at the tail)";

/// The quadratic envelope's default shape `(c0, c1, c2)`: `h_max ξ²`.
pub const ENVELOPE_C: [f64; 3] = [0.0, 0.0, 1.0];

/// Checks the envelope keys shared by both set-ups and returns `A(ξ)` on a unit chord: the
/// paper's `h_max a1(ξ)`, or `h_max (c0 + c1 ξ + c2 ξ²)/(c0 + c1 + c2)`, so that `h_max` stays
/// the tail's half-amplitude (and the Strouhal number's) and published shapes can be entered
/// with their own scale (Videler & Hess's carangiform `0.02 − 0.0825 ξ + 0.1625 ξ²` with
/// `h_max = 0.1`; Kern & Koumoutsakos's anguilliform `0.03125 + ξ` with `h_max = 0.125`).
pub fn envelope(name: &str, h_max: f64, c: [f64; 3]) -> Result<Envelope, ParameterError> {
    match name {
        "paper" if c == ENVELOPE_C => Ok(Envelope::Paper { h_max, l: 1.0 }),
        "paper" => Err(ParameterError {
            field: "envelope",
            value: name.into(),
            allowed: "quadratic where envelope_c0, envelope_c1 or envelope_c2 is set (the paper's envelope has no coefficients)",
        }),
        "quadratic" => {
            for (field, v) in ["envelope_c0", "envelope_c1", "envelope_c2"].iter().zip(c) {
                check_range(field, v, -1000.0, 1000.0, "-1000 to 1000")?;
            }
            let tail = c[0] + c[1] + c[2];
            if tail.abs() <= 1e-12 {
                return Err(ParameterError {
                    field: "envelope_c2",
                    value: crate::case::error::number(c[2]),
                    allowed: "a value for which envelope_c0 + envelope_c1 + envelope_c2 (the shape at the tail, scaled to h_max) is not 0",
                });
            }
            let s = h_max / tail;
            let e = Envelope::Quadratic {
                c0: s * c[0],
                c1: s * c[1],
                c2: s * c[2],
            };
            let reach = largest_amplitude(&e);
            if reach > 0.2 + 1e-12 {
                return Err(ParameterError {
                    field: "envelope",
                    value: format!("quadratic, largest |A| {} L on the chord", crate::case::error::number(reach)),
                    allowed: "an envelope whose half-amplitude stays within 0.2 body lengths along the chord",
                });
            }
            Ok(e)
        }
        _ => Err(ParameterError {
            field: "envelope",
            value: crate::case::error::short_value(name.to_string()),
            allowed: ENVELOPES,
        }),
    }
}

/// The largest `|A(ξ)|` on the unit chord: at an end or at a quadratic's vertex.
pub fn largest_amplitude(e: &Envelope) -> f64 {
    let vertex = match *e {
        Envelope::Quadratic { c1, c2, .. } if c2 != 0.0 => (-c1 / (2.0 * c2)).clamp(0.0, 1.0),
        _ => 0.0,
    };
    [0.0, 1.0, vertex]
        .iter()
        .map(|&x| e.at(x).0.abs())
        .fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_quadratic_envelope_is_scaled_to_h_max_at_the_tail() {
        // Kern & Koumoutsakos's anguilliform envelope, entered with its own scale
        let e = envelope("quadratic", 0.125, [0.03125, 1.0, 0.0]).unwrap();
        assert!((e.at(1.0).0 - 0.125).abs() < 1e-15);
        assert!((e.at(0.0).0 - 0.125 * 0.03125 / 1.03125).abs() < 1e-15);
        // Videler & Hess's carangiform shape: 0.02 − 0.0825 ξ + 0.1625 ξ², 0.1 at the tail
        let e = envelope("quadratic", 0.1, [0.02, -0.0825, 0.1625]).unwrap();
        for &xi in &[0.0, 0.3, 0.7, 1.0] {
            let want = 0.02 - 0.0825 * xi + 0.1625 * xi * xi;
            assert!((e.at(xi).0 - want).abs() < 1e-15, "{xi}");
        }
        // its smallest value lies inside the chord; the largest is the tail's
        assert!((largest_amplitude(&e) - 0.1).abs() < 1e-15);
        assert_eq!(
            envelope("paper", 0.083, ENVELOPE_C).unwrap(),
            Envelope::Paper {
                h_max: 0.083,
                l: 1.0
            }
        );
    }

    #[test]
    fn the_largest_amplitude_finds_an_inner_maximum() {
        // 0.05 + ξ − ξ², 0.05 at the tail, scaled to 0.02 there: 0.3 × 0.4 at ξ = 0.5
        let e = envelope("quadratic", 0.02, [0.05, 1.0, -1.0]).unwrap();
        assert!((largest_amplitude(&e) - 0.12).abs() < 1e-15);
        assert!((e.at(1.0).0 - 0.02).abs() < 1e-15);
        let too_far = envelope("quadratic", 0.05, [0.05, 2.0, -2.0]).unwrap_err();
        assert_eq!(too_far.field, "envelope");
    }

    #[test]
    fn bad_envelope_keys_are_refused_with_their_field() {
        assert_eq!(
            envelope("anguilliform", 0.1, ENVELOPE_C).unwrap_err().field,
            "envelope"
        );
        assert_eq!(
            envelope("paper", 0.1, [0.1, 0.0, 1.0]).unwrap_err().field,
            "envelope"
        );
        assert_eq!(
            envelope("quadratic", 0.1, [1.0, -1.0, 0.0])
                .unwrap_err()
                .field,
            "envelope_c2"
        );
        assert_eq!(
            envelope("quadratic", 0.1, [f64::NAN, 0.0, 1.0])
                .unwrap_err()
                .field,
            "envelope_c0"
        );
        assert_eq!(
            envelope("quadratic", 0.1, [0.0, 1e4, 1.0])
                .unwrap_err()
                .field,
            "envelope_c1"
        );
    }
}
