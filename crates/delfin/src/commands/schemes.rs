//! `delfin schemes`: the scheme names, one a line.

use delfin_core::schemes::SchemeKind;

/// Prints every scheme name.
pub fn run() {
    for k in SchemeKind::ALL {
        println!("{}", k.name());
    }
}
