//! The envelope of a serialized FMU state (fmi2SerializeFMUstate): a header that names the
//! format, the FMU and the payload's length and checksum, then the payload. Reading checks every
//! header field against what this FMU writes and the checksum against the payload, so a stream
//! that was truncated, doubled, cut from another FMU or changed in any byte is refused before
//! its payload is parsed.
//!
//! Layout, integers little-endian:
//!
//! | offset   | bytes | field                                              |
//! |----------|-------|----------------------------------------------------|
//! | 0        | 8     | magic `DSFMUST\0`                                  |
//! | 8        | 4     | format version (u32), [`VERSION`]                  |
//! | 12       | 4     | length g of the GUID (u32)                         |
//! | 16       | g     | the FMU's GUID, UTF-8                              |
//! | 16 + g   | 8     | length n of the payload (u64)                      |
//! | 24 + g   | 4     | CRC-32/IEEE of the payload (u32)                   |
//! | 28 + g   | n     | payload                                            |
//!
//! Version 2 (before this envelope) was the magic, the version and the payload; version 3 the
//! envelope around the layout before the model's state became one value (Model::save); version
//! 4 the layout before the stick law's memories and the autodriller input; version 5 the layout
//! before the mud motor's flow and the autodriller's modes.

use std::fmt;

/// The first bytes of every serialized state of this workspace's FMUs (the GUID tells them
/// apart).
pub const MAGIC: &[u8; 8] = b"DSFMUST\0";
/// The format version written and the only one read.
pub const VERSION: u32 = 6;

/// What did not match when reading a serialized state.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FormatError {
    /// Shorter than the magic, or another magic: not a state of this FMU (`model`) at all.
    NotAState {
        /// The model's name.
        model: &'static str,
    },
    /// Another format version.
    Version {
        /// The version in the stream.
        found: u32,
    },
    /// Another FMU's GUID.
    Guid {
        /// What the stream holds.
        found: String,
        /// This FMU's GUID.
        expected: String,
    },
    /// The stream ends inside the header.
    TruncatedHeader {
        /// The stream's length.
        len: usize,
        /// The length the header needs.
        needed: usize,
    },
    /// The payload length in the header against the bytes that follow the header.
    Size {
        /// The header's payload length.
        declared: u64,
        /// The bytes after the header.
        present: usize,
    },
    /// The payload's CRC-32 is not the header's.
    Checksum {
        /// The header's CRC.
        stored: u32,
        /// The payload's CRC.
        computed: u32,
    },
}

impl fmt::Display for FormatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FormatError::NotAState { model } => write!(f, "not a serialized {model} state"),
            FormatError::Version { found } => write!(
                f,
                "format version mismatch: the state is version {found}, this FMU reads version \
                 {VERSION}"
            ),
            FormatError::Guid { found, expected } => write!(
                f,
                "GUID mismatch: the state is of the FMU with GUID {found}, this FMU's GUID is \
                 {expected}"
            ),
            FormatError::TruncatedHeader { len, needed } => write!(
                f,
                "size mismatch: {len} bytes end inside the header, which needs {needed}"
            ),
            FormatError::Size { declared, present } => write!(
                f,
                "size mismatch: the header declares a payload of {declared} bytes, {present} \
                 bytes follow it"
            ),
            FormatError::Checksum { stored, computed } => write!(
                f,
                "checksum mismatch: the header's CRC-32 is {stored:#010x}, the payload's is \
                 {computed:#010x}"
            ),
        }
    }
}

/// Header length for a GUID of `guid_len` bytes.
const fn header_len(guid_len: usize) -> usize {
    MAGIC.len() + 4 + 4 + guid_len + 8 + 4
}

/// A serialized state: the header for `guid`, then what `payload` writes.
pub fn encode(guid: &str, payload: impl FnOnce(&mut Vec<u8>)) -> Vec<u8> {
    let head = header_len(guid.len());
    let mut out = Vec::with_capacity(head + 4096);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    // Length and checksum, filled in once the payload is written.
    out.extend_from_slice(&[0; 12]);
    payload(&mut out);
    let n = (out.len() - head) as u64;
    let crc = crc32(&out[head..]);
    out[head - 12..head - 4].copy_from_slice(&n.to_le_bytes());
    out[head - 4..head].copy_from_slice(&crc.to_le_bytes());
    out
}

/// The payload of a serialized state written by this FMU (`model`, same version and `guid`),
/// checked against its length and checksum.
pub fn decode<'a>(
    model: &'static str,
    guid: &str,
    bytes: &'a [u8],
) -> Result<&'a [u8], FormatError> {
    if bytes.len() < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
        return Err(FormatError::NotAState { model });
    }
    // The header's field of n bytes at offset `at`.
    let field = |at: usize, n: usize| {
        bytes.get(at..at + n).ok_or(FormatError::TruncatedHeader {
            len: bytes.len(),
            needed: at + n,
        })
    };
    let u32_at = |at| field(at, 4).map(|b| u32::from_le_bytes(b.try_into().expect("4 bytes")));
    let version = u32_at(8)?;
    if version != VERSION {
        return Err(FormatError::Version { found: version });
    }
    let guid_len = u32_at(12)? as usize;
    if guid_len != guid.len() {
        // The length may be garbage: show what would be the GUID's first bytes.
        let end = bytes.len().min(16 + guid_len.min(guid.len()));
        return Err(FormatError::Guid {
            found: format!(
                "of {guid_len} bytes, starting {:?}",
                String::from_utf8_lossy(&bytes[16.min(end)..end])
            ),
            expected: guid.to_string(),
        });
    }
    let found = field(16, guid_len)?;
    if found != guid.as_bytes() {
        return Err(FormatError::Guid {
            found: String::from_utf8_lossy(found).into_owned(),
            expected: guid.to_string(),
        });
    }
    let head = header_len(guid_len);
    let declared = u64::from_le_bytes(field(head - 12, 8)?.try_into().expect("8 bytes"));
    let stored = u32_at(head - 4)?;
    let payload = &bytes[head..];
    if declared != payload.len() as u64 {
        return Err(FormatError::Size {
            declared,
            present: payload.len(),
        });
    }
    let computed = crc32(payload);
    if computed != stored {
        return Err(FormatError::Checksum { stored, computed });
    }
    Ok(payload)
}

// CRC-32/IEEE (the CRC of zlib, PNG and Ethernet: reflected polynomial 0xEDB88320, initial value
// and final xor 0xFFFFFFFF), slicing-by-16 over tables built at compile time. Written here rather
// than taken from a crate: it is a few lines and the project keeps its dependencies few. It
// catches every error burst of up to 32 bits (so any change within 4 consecutive bytes, e.g. one
// digit), every change of two bits in a stream of up to 512 MB, and any other change except
// with probability 2⁻³²; it guards against damage, not against forgery.
const POLY: u32 = 0xEDB8_8320;

/// TABLES[0] is the bytewise table; TABLES[k][b] is the CRC of byte b followed by k zero bytes.
const TABLES: [[u32; 256]; 16] = {
    let mut t = [[0u32; 256]; 16];
    let mut i = 0;
    while i < 256 {
        let mut c = i as u32;
        let mut k = 0;
        while k < 8 {
            c = if c & 1 != 0 { POLY ^ (c >> 1) } else { c >> 1 };
            k += 1;
        }
        t[0][i] = c;
        i += 1;
    }
    let mut k = 1;
    while k < 16 {
        let mut i = 0;
        while i < 256 {
            let prev = t[k - 1][i];
            t[k][i] = (prev >> 8) ^ t[0][(prev & 0xFF) as usize];
            i += 1;
        }
        k += 1;
    }
    t
};

/// CRC-32/IEEE of `bytes`.
pub fn crc32(bytes: &[u8]) -> u32 {
    let t = &TABLES;
    let mut c = !0u32;
    let mut chunks = bytes.chunks_exact(16);
    for w in &mut chunks {
        // Byte i of the block (the CRC folded into the first four) through table 15 − i.
        let mut x = 0;
        for (i, &b) in w.iter().enumerate() {
            let b = if i < 4 { b ^ (c >> (8 * i)) as u8 } else { b };
            x ^= t[15 - i][b as usize];
        }
        c = x;
    }
    for &x in chunks.remainder() {
        c = t[0][((c ^ u32::from(x)) & 0xFF) as usize] ^ (c >> 8);
    }
    !c
}

#[cfg(test)]
mod tests {
    use super::*;

    const GUID: &str = "{3f9d1c64-8a27-4e5b-b1f0-6c2e9d7a4b85}";

    fn sample() -> Vec<u8> {
        encode(GUID, |out| {
            out.extend_from_slice(br#"{"time":0.125,"q":[1.5,-2.25,3e-7]}"#)
        })
    }

    #[test]
    fn crc32_check_values() {
        // The slicing agrees with the bytewise definition at every length and alignment.
        let bitwise = |bytes: &[u8]| {
            let mut c = !0u32;
            for &x in bytes {
                c ^= u32::from(x);
                for _ in 0..8 {
                    c = if c & 1 != 0 { POLY ^ (c >> 1) } else { c >> 1 };
                }
            }
            !c
        };
        let data: Vec<u8> = (0..300u32)
            .map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8)
            .collect();
        for start in 0..8 {
            for end in start..data.len() {
                assert_eq!(crc32(&data[start..end]), bitwise(&data[start..end]));
            }
        }
        // The catalogue's check value of CRC-32/ISO-HDLC (= IEEE), and two more from zlib.
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(crc32(b""), 0);
        assert_eq!(
            crc32(b"The quick brown fox jumps over the lazy dog"),
            0x414F_A339
        );
    }

    #[test]
    fn round_trip_and_layout() {
        let bytes = sample();
        let payload = br#"{"time":0.125,"q":[1.5,-2.25,3e-7]}"#;
        assert_eq!(decode("Drillstring", GUID, &bytes).unwrap(), payload);
        assert_eq!(bytes.len(), header_len(GUID.len()) + payload.len());
        assert_eq!(&bytes[..8], MAGIC);
        assert_eq!(bytes[8..12], VERSION.to_le_bytes());
        assert_eq!(bytes[12..16], 38u32.to_le_bytes());
        assert_eq!(&bytes[16..54], GUID.as_bytes());
        assert_eq!(bytes[54..62], (payload.len() as u64).to_le_bytes());
        assert_eq!(bytes[62..66], crc32(payload).to_le_bytes());
        // An empty payload is a valid stream too.
        let empty = encode(GUID, |_| {});
        assert_eq!(decode("Drillstring", GUID, &empty).unwrap(), b"");
    }

    #[test]
    fn every_changed_byte_is_refused() {
        let bytes = sample();
        for i in 0..bytes.len() {
            for flip in [0x01u8, 0x80, 0xFF] {
                let mut bad = bytes.clone();
                bad[i] ^= flip;
                assert!(
                    decode("Drillstring", GUID, &bad).is_err(),
                    "byte {i} xor {flip:#x} accepted"
                );
            }
        }
        // A digit changed into another in the payload: the checksum names it.
        let at = bytes.windows(5).position(|w| w == b"0.125").unwrap() + 2;
        let mut bad = bytes.clone();
        bad[at] = b'7';
        assert!(matches!(
            decode("Drillstring", GUID, &bad),
            Err(FormatError::Checksum { .. })
        ));
    }

    #[test]
    fn each_mismatch_says_what() {
        let bytes = sample();
        let msg = |b: &[u8]| decode("Drillstring", GUID, b).unwrap_err().to_string();
        // Every truncation.
        for n in 0..bytes.len() {
            let m = msg(&bytes[..n]);
            let expected = if n < 8 {
                "not a serialized"
            } else {
                "size mismatch"
            };
            assert!(m.contains(expected), "truncated to {n}: {m}");
        }
        // Doubled.
        let doubled = [bytes.clone(), bytes.clone()].concat();
        assert!(msg(&doubled).contains("size mismatch"), "{}", msg(&doubled));
        assert!(msg(&doubled).contains(&format!("{} bytes follow", 2 * bytes.len() - 66)));
        // Another FMU's GUID, of the same length and of another length.
        let other = encode("{00000000-0000-0000-0000-000000000000}", |o| o.push(b'1'));
        assert!(msg(&other).contains("GUID mismatch"), "{}", msg(&other));
        assert!(msg(&other).contains("{00000000-0000-0000-0000-000000000000}"));
        let short = encode("{1234}", |o| o.push(b'1'));
        assert!(msg(&short).contains("GUID mismatch"), "{}", msg(&short));
        // Version 2: magic, version, then the JSON.
        let mut v2 = MAGIC.to_vec();
        v2.extend_from_slice(&2u32.to_le_bytes());
        v2.extend_from_slice(br#"{"phase":"StepComplete"}"#);
        assert_eq!(
            msg(&v2),
            format!(
                "format version mismatch: the state is version 2, this FMU reads version {VERSION}"
            )
        );
        // Not ours at all.
        assert_eq!(
            msg(b"NOTSTATE and more"),
            "not a serialized Drillstring state"
        );
        // A checksum mismatch names both values.
        let mut bad = bytes.clone();
        let last = bad.len() - 1;
        bad[last] ^= 1;
        let m = msg(&bad);
        assert!(
            m.starts_with("checksum mismatch: the header's CRC-32 is 0x"),
            "{m}"
        );
    }
}
