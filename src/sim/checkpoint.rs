//! Checkpoints: everything a run carries from step to step, written so that `ebweld run CASE
//! --out DIR --resume` continues where it stopped. A file is
//!
//! ```text
//! "EBWELDCK" | u32 header length | header (JSON) | u32 state length | CPU state (JSON)
//!            | u32 buffers | per buffer: u16 name length, name, u64 byte length, bytes
//!            | u64 FNV-1a of everything before it
//! ```
//!
//! all little-endian. The header holds the format version, a hash of the resolved case (after
//! `--set`), the particle count and the adapter; a file with another case, count or a newer
//! format, a bad checksum or a short read is refused, never loaded. Files are written atomically
//! and the newest two kept.

use super::Simulation;
use crate::error::{Error, Result};
use crate::gpu::{buffer, Gpu};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

pub const FORMAT_VERSION: u32 = 1;
const MAGIC: &[u8; 8] = b"EBWELDCK";
/// Checkpoints kept in a run's directory.
const KEEP: usize = 2;

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Header {
    pub format: u32,
    /// FNV-1a of the resolved case, hex
    pub case_hash: String,
    pub particles: u32,
    pub adapter: String,
    /// simulated time (s)
    pub time: f64,
    pub sequence: u64,
}

/// What a checkpoint keeps of the CPU side: the simulation's counters (flattened, so the
/// file's fields are the counters' own), the probes' series so far and the heat solve's last
/// iteration count.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Counters {
    #[serde(flatten)]
    pub sim: super::Counters,
    pub probes: Vec<super::probes::ProbeSeries>,
    pub heat_last_iterations: u32,
}

/// A checkpoint in memory: the counters, the run loop's own state (opaque here) and the GPU
/// arrays by name.
pub struct Checkpoint {
    pub header: Header,
    pub counters: Counters,
    pub run: serde_json::Value,
    pub buffers: Vec<(String, Vec<u8>)>,
}

/// FNV-1a, 64 bit.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf29ce484222325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x100000001b3);
    }
    h
}

/// The case as resolved (after `--set`): a checkpoint continues only the case it came from.
pub fn case_hash(case: &crate::case::Case) -> String {
    let spec = serde_json::to_vec(&case.spec).unwrap();
    format!("{:016x}", fnv1a(&spec))
}

impl Simulation {
    /// The GPU arrays a checkpoint holds: the particle state and the clock with its ledgers.
    fn persistent(&self) -> Vec<(&'static str, &wgpu::Buffer)> {
        let mut v = self.state.persistent();
        v.push(("sim", &self.heat.sim));
        v
    }

    /// Reads everything a checkpoint holds.
    pub fn checkpoint(
        &self,
        gpu: &Gpu,
        case_hash: &str,
        sequence: u64,
        run: serde_json::Value,
    ) -> Checkpoint {
        let buffers = self
            .persistent()
            .into_iter()
            .map(|(name, b)| {
                let words: Vec<u32> = buffer::read(gpu, b, 0, b.size() / 4);
                (name.to_owned(), bytemuck::cast_slice(&words).to_vec())
            })
            .collect();
        Checkpoint {
            header: Header {
                format: FORMAT_VERSION,
                case_hash: case_hash.to_owned(),
                particles: self.state.n,
                adapter: gpu.describe(),
                time: self.counters.time,
                sequence,
            },
            counters: Counters {
                sim: self.counters.clone(),
                probes: self.probes.series.clone(),
                heat_last_iterations: self.heat.last_iterations(),
            },
            run,
            buffers,
        }
    }

    /// Puts a checkpoint's state back (the simulation was made from the same case).
    pub fn restore(&mut self, gpu: &Gpu, c: &Checkpoint) -> Result<()> {
        for (name, b) in self.persistent() {
            let bytes = c
                .buffers
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, v)| v)
                .ok_or_else(|| bad(format!("it holds no {name:?} array")))?;
            if bytes.len() as u64 != b.size() {
                return Err(bad(format!(
                    "its {name:?} array is {} bytes, this run's {}",
                    bytes.len(),
                    b.size()
                )));
            }
            gpu.queue.write_buffer(b, 0, bytes);
        }
        let k = &c.counters;
        self.counters = k.sim.clone();
        self.probes.series = k.probes.clone();
        self.heat.set_last_iterations(k.heat_last_iterations);
        // The surface correction and pair conductances follow from the restored state.
        self.heat_geometry = super::Geometry::Stale;
        if let Some(flow) = &mut self.flow {
            // Moved particles: sort and list them afresh (the one step where a resumed flow run
            // differs from an uninterrupted one: the sum order of the next steps).
            self.nb.rebuild(gpu, None);
            flow.after_rebuild(crate::flow::FlowInputs::new(
                gpu,
                &self.state,
                &self.nb,
                &self.heat,
            ));
        }
        Ok(())
    }
}

fn bad(why: String) -> Error {
    Error::Invalid {
        key: "checkpoint".into(),
        reason: why,
        line: None,
    }
}

impl Checkpoint {
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::new();
        out.extend_from_slice(MAGIC);
        let blob = |out: &mut Vec<u8>, b: &[u8]| {
            out.extend_from_slice(&(b.len() as u32).to_le_bytes());
            out.extend_from_slice(b);
        };
        blob(&mut out, &serde_json::to_vec(&self.header).unwrap());
        let state = serde_json::json!({"counters": self.counters, "run": self.run});
        blob(&mut out, &serde_json::to_vec(&state).unwrap());
        out.extend_from_slice(&(self.buffers.len() as u32).to_le_bytes());
        for (name, bytes) in &self.buffers {
            out.extend_from_slice(&(name.len() as u16).to_le_bytes());
            out.extend_from_slice(name.as_bytes());
            out.extend_from_slice(&(bytes.len() as u64).to_le_bytes());
            out.extend_from_slice(bytes);
        }
        let sum = fnv1a(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// Parses and checks a checkpoint file's bytes against the case it should continue.
    pub fn from_bytes(bytes: &[u8], case_hash: &str, particles: u32) -> Result<Checkpoint> {
        if bytes.len() < MAGIC.len() + 8 || &bytes[..MAGIC.len()] != MAGIC {
            return Err(bad("not an ebweld checkpoint (no EBWELDCK header)".into()));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        if fnv1a(body) != u64::from_le_bytes(sum.try_into().unwrap()) {
            return Err(bad(
                "its checksum does not match: the file is damaged or cut short".into(),
            ));
        }
        let mut r = Reader {
            b: body,
            at: MAGIC.len(),
        };
        let header: Header = serde_json::from_slice(r.blob()?)
            .map_err(|e| bad(format!("unreadable header: {e}")))?;
        if header.format > FORMAT_VERSION {
            return Err(bad(format!(
                "written in format {} by a newer ebweld; this one reads format {FORMAT_VERSION}",
                header.format
            )));
        }
        if header.format != FORMAT_VERSION {
            return Err(bad(format!(
                "format {} is not {FORMAT_VERSION}",
                header.format
            )));
        }
        if header.case_hash != case_hash {
            return Err(bad(
                "it is from another case (or other --set values): the case text differs".into(),
            ));
        }
        if header.particles != particles {
            return Err(bad(format!(
                "it holds {} particles, the case {particles}",
                header.particles
            )));
        }
        #[derive(Deserialize)]
        struct State {
            counters: Counters,
            run: serde_json::Value,
        }
        let state: State =
            serde_json::from_slice(r.blob()?).map_err(|e| bad(format!("unreadable state: {e}")))?;
        let count = u32::from_le_bytes(r.take(4)?.try_into().unwrap());
        let mut buffers = Vec::new();
        for _ in 0..count {
            let len = u16::from_le_bytes(r.take(2)?.try_into().unwrap()) as usize;
            let name = String::from_utf8(r.take(len)?.to_vec())
                .map_err(|_| bad("a buffer name is not text".into()))?;
            let len = u64::from_le_bytes(r.take(8)?.try_into().unwrap()) as usize;
            buffers.push((name, r.take(len)?.to_vec()));
        }
        Ok(Checkpoint {
            header,
            counters: state.counters,
            run: state.run,
            buffers,
        })
    }
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8]> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.b.len())
            .ok_or_else(|| bad("cut short".into()))?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn blob(&mut self) -> Result<&'a [u8]> {
        let n = u32::from_le_bytes(self.take(4)?.try_into().unwrap()) as usize;
        self.take(n)
    }
}

fn file_name(sequence: u64) -> String {
    format!("checkpoint_{sequence:06}.ebck")
}

/// The checkpoint files in `dir`, newest first.
pub fn list(dir: &Path) -> Vec<(u64, PathBuf)> {
    let mut v: Vec<(u64, PathBuf)> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            let seq = name
                .strip_prefix("checkpoint_")?
                .strip_suffix(".ebck")?
                .parse()
                .ok()?;
            Some((seq, e.path()))
        })
        .collect();
    v.sort_by_key(|e| std::cmp::Reverse(e.0));
    v
}

/// Writes `c` into `dir` atomically and removes all but the newest two.
pub fn write(dir: &Path, c: &Checkpoint) -> Result<PathBuf> {
    let path = dir.join(file_name(c.header.sequence));
    crate::output::write_atomic(&path, &c.to_bytes())?;
    for (_, old) in list(dir).into_iter().skip(KEEP) {
        let _ = std::fs::remove_file(old);
    }
    Ok(path)
}

/// Writes `c` as `dir/name`, outside the rotation (`--resume` does not pick it).
pub fn write_named(dir: &Path, name: &str, c: &Checkpoint) -> Result<PathBuf> {
    let path = dir.join(name);
    crate::output::write_atomic(&path, &c.to_bytes())?;
    Ok(path)
}

/// The newest checkpoint in `dir` that is valid for this case; the reasons the others were
/// refused when none is.
pub fn newest_valid(dir: &Path, case_hash: &str, particles: u32) -> Result<(PathBuf, Checkpoint)> {
    let mut why = Vec::new();
    for (_, p) in list(dir) {
        let loaded = std::fs::read(&p)
            .map_err(|e| bad(format!("cannot read it: {e}")))
            .and_then(|b| Checkpoint::from_bytes(&b, case_hash, particles));
        match loaded {
            Ok(c) => return Ok((p, c)),
            Err(e) => {
                eprintln!("warning: {} refused: {e}", p.display());
                why.push(format!("{}: {e}", p.display()));
            }
        }
    }
    Err(Error::Invalid {
        key: "--resume".into(),
        reason: if why.is_empty() {
            format!("no checkpoint in {}", dir.display())
        } else {
            format!(
                "no valid checkpoint in {}: {}",
                dir.display(),
                why.join("; ")
            )
        },
        line: None,
    })
}
