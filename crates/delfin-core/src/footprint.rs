//! Memory held by arrays, measured from their capacities (what the allocator handed out), so
//! that the memory per particle that benchmarks report is a measurement, not a count by hand.

/// Bytes allocated for `v`: its capacity times the element size.
pub fn bytes<T>(v: &Vec<T>) -> usize {
    v.capacity() * std::mem::size_of::<T>()
}
