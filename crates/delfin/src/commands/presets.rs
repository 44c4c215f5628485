//! `delfin presets`: the wall-case presets with one-line descriptions.

use delfin_cases::walls::presets::PRESETS;

/// Prints every preset and its description.
pub fn run() {
    for (name, description) in PRESETS {
        println!("{name:<12} {description}");
    }
}
