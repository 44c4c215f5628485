//! The 32-bit Mersenne Twister MT19937 (Matsumoto & Nishimura 1998, ACM TOMACS 8:3) with
//! numpy's legacy `RandomState` conventions: `seed(s)` is `init_genrand(s)` and
//! `random_sample()` is the 53-bit double `(a >> 5, b >> 6) → (a·2²⁶ + b)/2⁵³`. Used for the
//! Taylor–Green perturbation so that delfin and PySPH's example start from the same particles.

/// MT19937 generator state.
pub struct Mt19937 {
    state: [u32; 624],
    index: usize,
}

impl Mt19937 {
    /// `init_genrand(seed)`.
    pub fn new(seed: u32) -> Self {
        let mut state = [0u32; 624];
        state[0] = seed;
        for i in 1..624 {
            state[i] = 1_812_433_253u32
                .wrapping_mul(state[i - 1] ^ (state[i - 1] >> 30))
                .wrapping_add(i as u32);
        }
        Mt19937 { state, index: 624 }
    }

    fn twist(&mut self) {
        for i in 0..624 {
            let y = (self.state[i] & 0x8000_0000) | (self.state[(i + 1) % 624] & 0x7fff_ffff);
            let mut v = self.state[(i + 397) % 624] ^ (y >> 1);
            if y & 1 != 0 {
                v ^= 0x9908_b0df;
            }
            self.state[i] = v;
        }
        self.index = 0;
    }

    /// Next 32-bit output.
    pub fn next_u32(&mut self) -> u32 {
        if self.index >= 624 {
            self.twist();
        }
        let mut y = self.state[self.index];
        self.index += 1;
        y ^= y >> 11;
        y ^= (y << 7) & 0x9d2c_5680;
        y ^= (y << 15) & 0xefc6_0000;
        y ^ (y >> 18)
    }

    /// A double uniform in [0, 1) with 53 random bits (numpy's `random_sample`).
    pub fn next_f64(&mut self) -> f64 {
        let a = (self.next_u32() >> 5) as f64;
        let b = (self.next_u32() >> 6) as f64;
        (a * 67_108_864.0 + b) / 9_007_199_254_740_992.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_outputs() {
        // init_genrand(5489) is the reference implementation's default; its first output is
        // 3499211612 and its 10000th is 4123659995 (the C++ std::mt19937 conformance value).
        let mut g = Mt19937::new(5489);
        assert_eq!(g.next_u32(), 3_499_211_612);
        for _ in 1..9999 {
            g.next_u32();
        }
        assert_eq!(g.next_u32(), 4_123_659_995);
        // numpy: np.random.seed(1); np.random.random_sample() == 0.417022004702574
        let mut n = Mt19937::new(1);
        assert!((n.next_f64() - 0.417_022_004_702_574).abs() < 1e-15);
    }
}
