//! FNV-1a (Fowler–Noll–Vo, 64-bit), the crate's one non-cryptographic hash: the GUID of a
//! model description and the digest of a mechanism file ([`fnv1a_128`]: two 64-bit hashes with
//! different offset bases), and the checksum of a serialized FMU state ([`fnv1a_64`]).
//! Imports nothing of the crate.

/// The 64-bit FNV offset basis.
pub const OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;

/// The second offset basis of [`fnv1a_128`].
const OFFSET_BASIS_2: u64 = 0x6c62_272e_07bb_0142;

/// The 64-bit FNV prime.
const PRIME: u64 = 0x0000_0100_0000_01b3;

/// The 64-bit FNV-1a hash of `bytes` from `offset` ([`OFFSET_BASIS`] for the standard one).
pub fn fnv1a_64(bytes: &[u8], offset: u64) -> u64 {
    let mut h = offset;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(PRIME);
    }
    h
}

/// The 128-bit hash used for GUIDs and content digests: the 64-bit FNV-1a from
/// [`OFFSET_BASIS`] (high half) and from a second offset basis (low half).
pub fn fnv1a_128(bytes: &[u8]) -> u128 {
    (u128::from(fnv1a_64(bytes, OFFSET_BASIS)) << 64) | u128::from(fnv1a_64(bytes, OFFSET_BASIS_2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_standard_test_vectors() {
        // Source: the FNV reference (Landon Curt Noll), FNV-1a 64-bit of "" and "a".
        assert_eq!(fnv1a_64(b"", OFFSET_BASIS), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a_64(b"a", OFFSET_BASIS), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a_128(b"a") >> 64, 0xaf63_dc4c_8601_ec8c);
    }
}
