//! The byte format of a serialized FMU state: portable and versioned, so that a state
//! written by one build is either read exactly or refused with the reason.
//!
//! Layout, all little-endian: magic `ROVFMUST` (8 bytes), format version (u32), GUID
//! length (u32) and GUID bytes, state-machine state (u8), flags (u8: model present,
//! outputs current, on-demand outputs current, stop time defined, model exchange), time,
//! start time and
//! stop time (f64), number of values (u32) and the values (f64), number of model-state
//! numbers (u32) and those (f64).

pub const MAGIC: &[u8; 8] = b"ROVFMUST";
pub const VERSION: u32 = 1;

/// An instance's state in plain numbers, as it is written and read.
#[derive(Debug, Clone, PartialEq)]
pub struct SavedInstance {
    pub state: u8,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub values: Vec<f64>,
    /// The model's own state (see `Model::save_state`), if the model had been built.
    pub model: Option<Vec<f64>>,
    pub outputs_current: bool,
    pub derivatives_current: bool,
    /// Taken from a model-exchange instance (else co-simulation, as in states written
    /// before model exchange existed).
    pub model_exchange: bool,
}

pub fn to_bytes(guid: &str, s: &SavedInstance) -> Vec<u8> {
    let model = s.model.as_deref().unwrap_or(&[]);
    let mut out = Vec::with_capacity(64 + guid.len() + 8 * (s.values.len() + model.len()));
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.push(s.state);
    let flags = s.model.is_some() as u8
        | (s.outputs_current as u8) << 1
        | (s.derivatives_current as u8) << 2
        | (s.stop_time.is_some() as u8) << 3
        | (s.model_exchange as u8) << 4;
    out.push(flags);
    for x in [s.time, s.start_time, s.stop_time.unwrap_or(0.0)] {
        out.extend_from_slice(&x.to_le_bytes());
    }
    for block in [&s.values[..], model] {
        out.extend_from_slice(&(block.len() as u32).to_le_bytes());
        for x in block {
            out.extend_from_slice(&x.to_le_bytes());
        }
    }
    out
}

/// Reads bytes without ever reading past the end.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len()).ok_or_else(|| {
            format!(
                "truncated: {what} needs {n} bytes at offset {}, the state has {}",
                self.at,
                self.bytes.len()
            )
        })?;
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }
    fn u8(&mut self, what: &str) -> Result<u8, String> {
        Ok(self.take(1, what)?[0])
    }
    fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4, what)?.try_into().expect("4 bytes")))
    }
    fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take(8, what)?.try_into().expect("8 bytes")))
    }
    fn f64s(&mut self, what: &str) -> Result<Vec<f64>, String> {
        let n = self.u32(what)? as usize;
        if n > (self.bytes.len() - self.at) / 8 {
            return Err(format!("truncated: {what} claims {n} numbers, more than the state holds"));
        }
        (0..n).map(|_| self.f64(what)).collect()
    }
}

/// Decodes a state of the model with `guid` and `n_values` variables.
pub fn from_bytes(guid: &str, n_values: usize, bytes: &[u8]) -> Result<SavedInstance, String> {
    let mut r = Reader { bytes, at: 0 };
    if r.take(8, "magic")? != MAGIC {
        return Err("not a serialized state of this FMU family (bad magic)".into());
    }
    let version = r.u32("format version")?;
    if version != VERSION {
        return Err(format!("format version {version}, this build reads version {VERSION}"));
    }
    let guid_len = r.u32("GUID length")? as usize;
    let stored_guid = r.take(guid_len, "GUID")?;
    if stored_guid != guid.as_bytes() {
        return Err(format!(
            "the state belongs to GUID {}, this FMU is {guid}",
            String::from_utf8_lossy(stored_guid)
        ));
    }
    let state = r.u8("state")?;
    let flags = r.u8("flags")?;
    if flags & !0b1_1111 != 0 {
        return Err(format!("unknown flags {flags:#x}"));
    }
    let (time, start_time, stop) = (r.f64("time")?, r.f64("start time")?, r.f64("stop time")?);
    if !(time.is_finite() && start_time.is_finite() && stop.is_finite()) {
        return Err("non-finite time in the state".into());
    }
    let values = r.f64s("values")?;
    if values.len() != n_values {
        return Err(format!("{} values, this FMU has {n_values} variables", values.len()));
    }
    let model = r.f64s("model state")?;
    if r.at != bytes.len() {
        return Err(format!("{} bytes left over after the state", bytes.len() - r.at));
    }
    let has_model = flags & 1 != 0;
    if !has_model && !model.is_empty() {
        return Err("model state present although no model was saved".into());
    }
    Ok(SavedInstance {
        state,
        time,
        start_time,
        stop_time: (flags & 8 != 0).then_some(stop),
        values,
        model: has_model.then_some(model),
        outputs_current: flags & 2 != 0,
        derivatives_current: flags & 4 != 0,
        model_exchange: flags & 16 != 0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> SavedInstance {
        SavedInstance {
            state: 2,
            time: 1.5,
            start_time: 0.0,
            stop_time: Some(20.0),
            values: vec![1.0, -2.5, 3.25],
            model: Some(vec![0.1, 0.2]),
            outputs_current: true,
            derivatives_current: false,
            model_exchange: true,
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let bytes = to_bytes("{g}", &sample());
        assert_eq!(from_bytes("{g}", 3, &bytes), Ok(sample()));
    }

    #[test]
    fn every_truncation_and_foreign_state_is_refused() {
        let bytes = to_bytes("{g}", &sample());
        for n in 0..bytes.len() {
            assert!(from_bytes("{g}", 3, &bytes[..n]).is_err(), "truncated to {n}");
        }
        assert!(from_bytes("{h}", 3, &bytes).unwrap_err().contains("GUID"));
        assert!(from_bytes("{g}", 4, &bytes).is_err());
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(from_bytes("{g}", 3, &longer).unwrap_err().contains("left over"));
        let mut bad = bytes.clone();
        bad[0] ^= 1;
        assert!(from_bytes("{g}", 3, &bad).unwrap_err().contains("magic"));
        let mut newer = bytes;
        newer[8] = 2;
        assert!(from_bytes("{g}", 3, &newer).unwrap_err().contains("version"));
    }
}
