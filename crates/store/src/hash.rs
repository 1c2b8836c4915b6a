//! Every hash the framework stores: the seed derivation (stable across platforms,
//! releases and thread counts), the stable 64-bit hash of keys, and SHA-256 of contents.

use sha2::{Digest, Sha256};

/// FNV-1a's 64-bit offset basis: the hash of the empty input.
pub const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// FNV-1a, 64 bit, continued from `h` ([`FNV_OFFSET`] to start): a fixed, documented hash
/// (std's `DefaultHasher` may change between releases, so it cannot derive reproducible
/// seeds).
pub fn fnv1a(mut h: u64, bytes: &[u8]) -> u64 {
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// SplitMix64's finaliser: spreads the hash over all 64 bits.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A stable 64-bit hash of `bytes` (FNV-1a, then SplitMix64's finaliser): the same on
/// every platform and release, for keys stored in files.
pub fn stable_hash(bytes: &[u8]) -> u64 {
    mix(fnv1a(FNV_OFFSET, bytes))
}

/// The seed of one run: a hash of the master seed, the problem (label and resolved
/// parameters), the optimiser (label and resolved parameters) and the repetition.
/// Each part is length-prefixed, so no two different tuples share an encoding.
///
/// ```
/// use optbench_store::hash::derive_seed;
/// let a = derive_seed(1, "sphere", "{}", "random", "{}", 0);
/// assert_ne!(a, derive_seed(1, "sphere", "{}", "random", "{}", 1));
/// assert_ne!(a, derive_seed(2, "sphere", "{}", "random", "{}", 0));
/// ```
pub fn derive_seed(
    master: u64,
    problem: &str,
    problem_params: &str,
    optimizer: &str,
    optimizer_params: &str,
    rep: u32,
) -> u64 {
    let mut h = fnv1a(FNV_OFFSET, &master.to_le_bytes());
    for part in [problem, problem_params, optimizer, optimizer_params] {
        h = fnv1a(h, &(part.len() as u64).to_le_bytes());
        h = fnv1a(h, part.as_bytes());
    }
    mix(fnv1a(h, &rep.to_le_bytes()))
}

/// SHA-256 of `bytes` as 64 lower-case hex digits.
///
/// ```
/// // FIPS 180-4 test vector.
/// assert_eq!(
///     optbench_store::hash::sha256_hex(b"abc"),
///     "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
/// );
/// ```
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// SHA-256 fed piece by piece, for a hash of contents that are never one buffer (the
/// inputs of an export: see the report's exports).
///
/// ```
/// let mut h = optbench_store::hash::Sha256Stream::default();
/// h.update(b"a");
/// h.update(b"bc");
/// assert_eq!(h.hex(), optbench_store::hash::sha256_hex(b"abc"));
/// ```
#[derive(Debug, Clone, Default)]
pub struct Sha256Stream(Sha256);

impl Sha256Stream {
    /// Feeds `bytes`.
    pub fn update(&mut self, bytes: &[u8]) {
        self.0.update(bytes);
    }

    /// Feeds `bytes` prefixed with their length (so no two sequences of parts share an
    /// encoding).
    pub fn part(&mut self, bytes: &[u8]) {
        self.0.update((bytes.len() as u64).to_le_bytes());
        self.0.update(bytes);
    }

    /// The hash as 64 lower-case hex digits.
    pub fn hex(self) -> String {
        self.0
            .finalize()
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Value-stability pin: changing the derivation changes every published result. The
    /// expected value was computed by an independent Python transcription of the
    /// documented scheme (FNV-1a 64 over the length-prefixed little-endian parts, then
    /// SplitMix64's finaliser).
    #[test]
    fn derivation_is_pinned() {
        assert_eq!(
            derive_seed(
                1,
                "sphere?dim=5",
                "{\"dim\":5}",
                "random",
                "{\"batch\":100,\"max_iter\":null}",
                0
            ),
            883_939_417_914_281_311
        );
        // FNV-1a of the empty input is the offset basis (the published test vector).
        assert_eq!(fnv1a(0xcbf2_9ce4_8422_2325, b""), 0xcbf2_9ce4_8422_2325);
        // FNV-1a 64 of "a" = 0xaf63dc4c8601ec8c (published test vector).
        assert_eq!(fnv1a(0xcbf2_9ce4_8422_2325, b"a"), 0xaf63_dc4c_8601_ec8c);
        // SplitMix64 with state 0 first output = 0xe220a8397b1dcdaf (reference vector):
        // the output is mix(state + golden gamma).
        assert_eq!(mix(0x9e37_79b9_7f4a_7c15), 0xe220_a839_7b1d_cdaf);
    }
}
