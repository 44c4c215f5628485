//! Lid-driven cavity reference profiles of Ghia, Ghia & Shin (1982), J. Comput. Phys.
//! 48:387–411, Table I (u on the vertical centre line) and Table II (v on the horizontal
//! centre line), for Re = 100, 400 and 1000.
//!
//! Unit square cavity, lid y = 1 moving in +x at U = 1. The values are embedded from
//! `data/ghia1982.csv` exactly as printed in the paper, including the Re = 400 entry
//! v(x = 0.9063) = −0.23827 of Table II, which breaks the smooth trend of its neighbours and is
//! widely believed to be a misprint; compare with care near that point.

/// The embedded table: `#` comment lines, then the header `profile,coord,re100,re400,re1000`.
const DATA: &str = include_str!("../../../data/ghia1982.csv");

/// Which centre-line profile of the cavity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GhiaProfile {
    /// Horizontal velocity u on the vertical centre line x = 0.5, as a function of y (Table I).
    U,
    /// Vertical velocity v on the horizontal centre line y = 0.5, as a function of x (Table II).
    V,
}

impl GhiaProfile {
    /// The profile's label in the data file's `profile` column.
    fn label(self) -> &'static str {
        match self {
            GhiaProfile::U => "u",
            GhiaProfile::V => "v",
        }
    }
}

/// Ghia et al.'s profile `profile` at Reynolds number `re`, as `(coord, value)` pairs sorted by
/// increasing coordinate (y for [`GhiaProfile::U`], x for [`GhiaProfile::V`]).
///
/// # Errors
/// If the table has no column for `re`; the message lists the available Reynolds numbers
/// (100, 400, 1000).
pub fn ghia(profile: GhiaProfile, re: u32) -> Result<Vec<(f64, f64)>, String> {
    let mut lines = DATA
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'));
    let header: Vec<&str> = lines
        .next()
        .ok_or("ghia1982.csv: no header line")?
        .split(',')
        .collect();
    if header.len() < 3 || header[0] != "profile" || header[1] != "coord" {
        return Err(format!("ghia1982.csv: unexpected header {header:?}"));
    }
    let available: Vec<u32> = header[2..]
        .iter()
        .map(|h| {
            h.strip_prefix("re")
                .and_then(|r| r.parse().ok())
                .ok_or_else(|| format!("ghia1982.csv: bad column name {h:?}"))
        })
        .collect::<Result<_, _>>()?;
    let Some(column) = available.iter().position(|&r| r == re).map(|i| i + 2) else {
        let list: Vec<String> = available.iter().map(u32::to_string).collect();
        return Err(format!(
            "no Ghia et al. (1982) data for Re = {re}; available: {}",
            list.join(", ")
        ));
    };
    let mut points = Vec::new();
    for line in lines {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != header.len() {
            return Err(format!("ghia1982.csv: malformed line {line:?}"));
        }
        if fields[0] != profile.label() {
            continue;
        }
        let number = |s: &str| {
            s.parse::<f64>()
                .map_err(|e| format!("ghia1982.csv: {e} in line {line:?}"))
        };
        points.push((number(fields[1])?, number(fields[column])?));
    }
    points.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(points)
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL: [u32; 3] = [100, 400, 1000];

    fn value_at(points: &[(f64, f64)], coord: f64) -> f64 {
        points
            .iter()
            .find(|p| (p.0 - coord).abs() < 1e-12)
            .unwrap_or_else(|| panic!("no point at {coord}"))
            .1
    }

    #[test]
    fn seventeen_points_per_profile_sorted_in_the_unit_interval() {
        for profile in [GhiaProfile::U, GhiaProfile::V] {
            for re in ALL {
                let p = ghia(profile, re).unwrap();
                assert_eq!(p.len(), 17, "{profile:?} Re={re}");
                assert!(p.windows(2).all(|w| w[0].0 < w[1].0));
                assert_eq!(p.first().unwrap().0, 0.0);
                assert_eq!(p.last().unwrap().0, 1.0);
            }
        }
    }

    #[test]
    fn wall_values() {
        for re in ALL {
            let u = ghia(GhiaProfile::U, re).unwrap();
            assert_eq!(u.first().unwrap().1, 0.0, "u(0) = 0, Re={re}");
            assert_eq!(u.last().unwrap().1, 1.0, "u(1) = 1 on the lid, Re={re}");
            let v = ghia(GhiaProfile::V, re).unwrap();
            assert_eq!(v.first().unwrap().1, 0.0);
            assert_eq!(v.last().unwrap().1, 0.0);
        }
    }

    #[test]
    fn interior_values_from_the_tables() {
        // Table I, centre of the cavity and the Re = 100 minimum.
        let u100 = ghia(GhiaProfile::U, 100).unwrap();
        assert_eq!(value_at(&u100, 0.5), -0.20581);
        assert_eq!(value_at(&u100, 0.4531), -0.21090);
        let u1000 = ghia(GhiaProfile::U, 1000).unwrap();
        assert_eq!(value_at(&u1000, 0.1719), -0.38289);
        // Table II.
        let v400 = ghia(GhiaProfile::V, 400).unwrap();
        assert_eq!(value_at(&v400, 0.8594), -0.44993);
        let v1000 = ghia(GhiaProfile::V, 1000).unwrap();
        assert_eq!(value_at(&v1000, 0.9063), -0.51550);
        assert_eq!(value_at(&v1000, 0.1563), 0.37095);
    }

    #[test]
    fn unknown_reynolds_number_lists_the_available_ones() {
        let e = ghia(GhiaProfile::U, 3200).unwrap_err();
        assert!(e.contains("3200") && e.contains("100, 400, 1000"), "{e}");
    }
}
