//! The byte format of a serialized FMU state.
//!
//! ```text
//! magic "STEWFMU\0" | format version u16 | model state version u16 | GUID length u16 | GUID
//!     | payload length u32 | payload | CRC-32 u32
//! ```
//! The format version is the framework's (this header and the instance's snapshot); the
//! model state version is the model's own ([`crate::fmi::Model::STATE_VERSION`]), bumped
//! by the model when its serialized fields change.
//! All integers little-endian. The payload is the instance snapshot in `postcard`
//! (a compact, stable serde format); the CRC covers everything before it, so a
//! truncated, corrupted or foreign state is refused with a reason instead of being
//! half-loaded.

use serde::{de::DeserializeOwned, Serialize};

const MAGIC: &[u8; 8] = b"STEWFMU\0";
/// Bump when the header or the instance's snapshot changes; older states are then refused.
/// 2: the snapshot records its interface type (Co-Simulation or Model Exchange) first.
/// 3, 4: changes of the plant's fields, numbered here before models had their own version.
/// 5: the model's own state version follows this one. States of format 4 still load, as
/// model state version 1 (the layouts of every model then).
pub const FORMAT_VERSION: u16 = 5;

#[derive(Debug, Clone, PartialEq)]
pub enum StateError {
    Truncated,
    NotAnFmuState,
    Version(u16),
    ModelVersion(u16, u16),
    ForeignModel(String),
    Checksum,
    Payload(String),
}

impl std::fmt::Display for StateError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StateError::Truncated => write!(f, "the serialized state is truncated"),
            StateError::NotAnFmuState => write!(f, "the bytes are not a serialized FMU state of this project"),
            StateError::Version(v) => {
                write!(f, "the state has format version {v}; this FMU reads version {FORMAT_VERSION} (save the state again with this build)")
            }
            StateError::ModelVersion(found, reads) => write!(
                f,
                "the state has model state version {found}; this FMU's model reads version {reads} (save the state again with this build)"
            ),
            StateError::ForeignModel(guid) => write!(f, "the state belongs to another model (GUID {guid})"),
            StateError::Checksum => write!(f, "the state is corrupted (checksum mismatch)"),
            StateError::Payload(why) => write!(f, "the state's payload cannot be read: {why}"),
        }
    }
}

pub fn serialize<T: Serialize>(guid: &str, model_version: u16, snapshot: &T) -> Result<Vec<u8>, StateError> {
    let payload = postcard::to_allocvec(snapshot).map_err(|e| StateError::Payload(e.to_string()))?;
    let mut bytes = Vec::with_capacity(payload.len() + guid.len() + 24);
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&model_version.to_le_bytes());
    bytes.extend_from_slice(&(guid.len() as u16).to_le_bytes());
    bytes.extend_from_slice(guid.as_bytes());
    bytes.extend_from_slice(&(payload.len() as u32).to_le_bytes());
    bytes.extend_from_slice(&payload);
    let crc = crc32fast::hash(&bytes);
    bytes.extend_from_slice(&crc.to_le_bytes());
    Ok(bytes)
}

/// Reads a little-endian prefix off the front of a byte slice.
struct Reader<'a>(&'a [u8]);

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], StateError> {
        if self.0.len() < n {
            return Err(StateError::Truncated);
        }
        let (head, tail) = self.0.split_at(n);
        self.0 = tail;
        Ok(head)
    }

    fn u16(&mut self) -> Result<u16, StateError> {
        Ok(u16::from_le_bytes(self.take(2)?.try_into().expect("two bytes")))
    }

    fn u32(&mut self) -> Result<u32, StateError> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("four bytes")))
    }
}

pub fn deserialize<T: DeserializeOwned>(guid: &str, model_version: u16, bytes: &[u8]) -> Result<T, StateError> {
    let mut r = Reader(bytes);
    if r.take(MAGIC.len()).map_err(|_| StateError::NotAnFmuState)? != MAGIC {
        return Err(StateError::NotAnFmuState);
    }
    let version = r.u16()?;
    let found_model_version = match version {
        FORMAT_VERSION => r.u16()?,
        // Format 4 had no model version; its layouts are every model's version 1.
        4 => 1,
        other => return Err(StateError::Version(other)),
    };
    let guid_len = r.u16()? as usize;
    let state_guid = String::from_utf8_lossy(r.take(guid_len)?).into_owned();
    let payload_len = r.u32()? as usize;
    let payload = r.take(payload_len)?;
    let covered = bytes.len() - r.0.len();
    let crc = r.u32()?;
    if crc != crc32fast::hash(&bytes[..covered]) {
        return Err(StateError::Checksum);
    }
    if state_guid != guid {
        return Err(StateError::ForeignModel(state_guid));
    }
    if found_model_version != model_version {
        return Err(StateError::ModelVersion(found_model_version, model_version));
    }
    if !r.0.is_empty() {
        return Err(StateError::Payload(format!("{} bytes after the checksum", r.0.len())));
    }
    postcard::from_bytes(payload).map_err(|e| StateError::Payload(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    const GUID: &str = "{00000000-0000-5000-8000-000000000000}";

    fn sample() -> Vec<u8> {
        serialize(GUID, 7, &(1.5f64, vec![1u32, 2, 3], Some("text".to_string()))).unwrap()
    }

    #[test]
    fn round_trip_is_exact() {
        let back: (f64, Vec<u32>, Option<String>) = deserialize(GUID, 7, &sample()).unwrap();
        assert_eq!(back, (1.5, vec![1, 2, 3], Some("text".to_string())));
    }

    #[test]
    fn every_truncation_is_refused() {
        let bytes = sample();
        for n in 0..bytes.len() {
            let r: Result<(f64, Vec<u32>, Option<String>), _> = deserialize(GUID, 7, &bytes[..n]);
            assert!(r.is_err(), "truncated to {n} bytes was accepted");
        }
    }

    #[test]
    fn every_single_bit_flip_is_refused() {
        let bytes = sample();
        for k in 0..bytes.len() * 8 {
            let mut bad = bytes.clone();
            bad[k / 8] ^= 1 << (k % 8);
            let r: Result<(f64, Vec<u32>, Option<String>), _> = deserialize(GUID, 7, &bad);
            assert!(r.is_err(), "bit {k} flipped was accepted");
        }
    }

    #[test]
    fn foreign_model_and_version_are_named() {
        let other = serialize("{other}", 7, &1.0f64).unwrap();
        assert_eq!(deserialize::<f64>(GUID, 7, &other), Err(StateError::ForeignModel("{other}".into())));
        let mut future = serialize(GUID, 7, &1.0f64).unwrap();
        future[8] = 9;
        assert_eq!(deserialize::<f64>(GUID, 7, &future), Err(StateError::Version(9)));
        let newer_model = serialize(GUID, 8, &1.0f64).unwrap();
        assert_eq!(deserialize::<f64>(GUID, 7, &newer_model), Err(StateError::ModelVersion(8, 7)));
        assert!(StateError::ModelVersion(8, 7).to_string().contains("model state version 8"));
        // A state of format 4 (no model version field) reads as model version 1.
        let mut old = MAGIC.to_vec();
        old.extend_from_slice(&4u16.to_le_bytes());
        old.extend_from_slice(&(GUID.len() as u16).to_le_bytes());
        old.extend_from_slice(GUID.as_bytes());
        let payload = postcard::to_allocvec(&2.5f64).unwrap();
        old.extend_from_slice(&(payload.len() as u32).to_le_bytes());
        old.extend_from_slice(&payload);
        let crc = crc32fast::hash(&old);
        old.extend_from_slice(&crc.to_le_bytes());
        assert_eq!(deserialize::<f64>(GUID, 1, &old), Ok(2.5));
        assert_eq!(deserialize::<f64>(GUID, 2, &old), Err(StateError::ModelVersion(1, 2)));
    }
}
