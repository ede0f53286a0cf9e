//! VTK particle files (.vtu, XML unstructured grid of vertices, data base64-encoded inline)
//! that ParaView and VisIt open: temperature, phase, velocity, density, pressure and peak
//! temperature per particle. Evaporated particles are left out.

use crate::error::Result;
use crate::state::Snapshot;
use std::path::Path;

/// Phase codes written to the `phase` array.
pub const PHASE_SOLID: u8 = 0;
pub const PHASE_LIQUID: u8 = 1;
pub const PHASE_GAS: u8 = 2;
pub const PHASE_RESOLIDIFIED: u8 = 3;

fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(A[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// A binary DataArray: a UInt32 byte count, then the data, base64-encoded together.
fn array(name: &str, ty: &str, components: usize, data: &[u8]) -> String {
    let mut raw = (data.len() as u32).to_le_bytes().to_vec();
    raw.extend_from_slice(data);
    format!(
        "<DataArray type=\"{ty}\" Name=\"{name}\" NumberOfComponents=\"{components}\" format=\"binary\">\n{}\n</DataArray>\n",
        base64(&raw)
    )
}

fn f32s(v: impl Iterator<Item = f64>) -> Vec<u8> {
    v.flat_map(|x| (x as f32).to_le_bytes()).collect()
}

/// The phase of particle i.
pub fn phase(s: &Snapshot, i: usize, t_boil: f64) -> u8 {
    if s.temperature[i] > t_boil && s.mobile(i) {
        PHASE_GAS
    } else if s.liquid_fraction[i] >= 0.5 && s.mobile(i) {
        PHASE_LIQUID
    } else if s.fused(i) {
        PHASE_RESOLIDIFIED
    } else {
        PHASE_SOLID
    }
}

/// Writes the present particles of `s` to `path`; `t_boil` per material decides what is gas.
pub fn write(path: &Path, s: &Snapshot, t_boil: &[f64], time: f64) -> Result<()> {
    let idx: Vec<usize> = (0..s.len()).filter(|&i| !s.removed(i)).collect();
    let n = idx.len();
    let mut x = String::new();
    x += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt32\">\n<UnstructuredGrid>\n";
    x += "<FieldData>\n";
    x += &array("TimeValue", "Float64", 1, &time.to_le_bytes());
    x += "</FieldData>\n";
    x += &format!("<Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\">\n<Points>\n");
    x += &array(
        "Points",
        "Float32",
        3,
        &f32s(idx.iter().flat_map(|&i| s.pos[i])),
    );
    x += "</Points>\n<Cells>\n";
    let conn: Vec<u8> = (0..n as u32).flat_map(|k| k.to_le_bytes()).collect();
    let offs: Vec<u8> = (1..=n as u32).flat_map(|k| k.to_le_bytes()).collect();
    x += &array("connectivity", "UInt32", 1, &conn);
    x += &array("offsets", "UInt32", 1, &offs);
    x += &array("types", "UInt8", 1, &vec![1u8; n]);
    x += "</Cells>\n<PointData Scalars=\"temperature\" Vectors=\"velocity\">\n";
    x += &array(
        "temperature",
        "Float32",
        1,
        &f32s(idx.iter().map(|&i| s.temperature[i])),
    );
    let phases: Vec<u8> = idx
        .iter()
        .map(|&i| phase(s, i, t_boil[s.material(i)]))
        .collect();
    x += &array("phase", "UInt8", 1, &phases);
    x += &array(
        "velocity",
        "Float32",
        3,
        &f32s(idx.iter().flat_map(|&i| s.velocity[i])),
    );
    x += &array(
        "density",
        "Float32",
        1,
        &f32s(idx.iter().map(|&i| s.density[i])),
    );
    x += &array(
        "pressure",
        "Float32",
        1,
        &f32s(idx.iter().map(|&i| s.pressure[i])),
    );
    x += &array(
        "peak_temperature",
        "Float32",
        1,
        &f32s(idx.iter().map(|&i| s.peak[i])),
    );
    x += &array(
        "liquid_fraction",
        "Float32",
        1,
        &f32s(idx.iter().map(|&i| s.liquid_fraction[i])),
    );
    let body: Vec<u8> = idx.iter().map(|&i| s.body(i) as u8).collect();
    x += &array("body", "UInt8", 1, &body);
    x += "</PointData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    super::write_atomic(path, x.as_bytes())
}

#[cfg(test)]
mod tests {
    #[test]
    fn base64_known_values() {
        assert_eq!(super::base64(b"Man"), "TWFu");
        assert_eq!(super::base64(b"Ma"), "TWE=");
        assert_eq!(super::base64(b"M"), "TQ==");
        assert_eq!(super::base64(b""), "");
    }
}
