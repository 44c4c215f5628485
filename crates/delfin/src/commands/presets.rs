//! `delfin presets`: every registered case with its one-line description.

use delfin_cases::registry::CASES;

/// Prints every case and its description.
pub fn run() {
    for e in CASES {
        println!("{:<14} {}", e.name, e.description);
    }
}
