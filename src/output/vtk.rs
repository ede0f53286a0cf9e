//! VTK particle files (.vtu, XML unstructured grid of vertices, data raw binary appended after
//! the XML header) that ParaView, VisIt and meshio open: temperature, phase, velocity, density, pressure and peak
//! temperature per particle. Evaporated particles are left out.

use crate::error::Result;
use crate::state::Snapshot;
use std::io::Write;
use std::path::Path;

/// Phase codes written to the `phase` array.
pub const PHASE_SOLID: u8 = 0;
pub const PHASE_LIQUID: u8 = 1;
pub const PHASE_GAS: u8 = 2;
pub const PHASE_RESOLIDIFIED: u8 = 3;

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

/// One data array of the file: its name, VTK type, components, and bytes per value.
struct Array {
    name: &'static str,
    ty: &'static str,
    components: usize,
    size: usize,
}

const fn array(name: &'static str, ty: &'static str, components: usize, size: usize) -> Array {
    Array {
        name,
        ty,
        components,
        size,
    }
}

/// Where the arrays go: the time as field data, the points, the cells (one vertex per
/// particle), the point data.
const TIME: Array = array("TimeValue", "Float64", 1, 8);
const POINTS: Array = array("Points", "Float32", 3, 4);
const CELLS: [Array; 3] = [
    array("connectivity", "UInt32", 1, 4),
    array("offsets", "UInt32", 1, 4),
    array("types", "UInt8", 1, 1),
];
const POINT_DATA: [Array; 9] = [
    array("temperature", "Float32", 1, 4),
    array("phase", "UInt8", 1, 1),
    array("velocity", "Float32", 3, 4),
    array("density", "Float32", 1, 4),
    array("pressure", "Float32", 1, 4),
    array("peak_temperature", "Float32", 1, 4),
    array("liquid_fraction", "Float32", 1, 4),
    array("body", "UInt8", 1, 1),
    array("refine", "UInt8", 1, 1),
];

/// Writes the present particles of `s` to `path`; `t_boil` per material decides what is gas.
/// The XML header names every array with its offset into one raw appended block, which is then
/// streamed array by array through a buffer: no copy of the data is held in memory.
pub fn write(path: &Path, s: &Snapshot, t_boil: &[f64], time: f64) -> Result<()> {
    let idx: Vec<usize> = (0..s.len()).filter(|&i| !s.removed(i)).collect();
    let n = idx.len();
    // Each array in the appended block: a UInt64 byte count, then its bytes.
    let mut offset = 0u64;
    let mut tag = |a: &Array, count: usize| {
        let t = format!(
            "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" offset=\"{offset}\"/>\n",
            a.ty, a.name, a.components
        );
        offset += 8 + (count * a.components * a.size) as u64;
        t
    };
    let mut x = String::new();
    x += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n";
    x += "<FieldData>\n";
    x += &tag(&TIME, 1);
    x += "</FieldData>\n";
    x += &format!("<Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\">\n<Points>\n");
    x += &tag(&POINTS, n);
    x += "</Points>\n<Cells>\n";
    for a in &CELLS {
        x += &tag(a, n);
    }
    x += "</Cells>\n<PointData Scalars=\"temperature\" Vectors=\"velocity\">\n";
    for a in &POINT_DATA {
        x += &tag(a, n);
    }
    x += "</PointData>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
    super::write_atomic_with(path, |w| {
        w.write_all(x.as_bytes())?;
        let count = |w: &mut dyn Write, a: &Array, values: usize| {
            w.write_all(&((values * a.components * a.size) as u64).to_le_bytes())
        };
        let f32s = |w: &mut dyn Write, v: &mut dyn Iterator<Item = f64>| -> std::io::Result<()> {
            for x in v {
                w.write_all(&(x as f32).to_le_bytes())?;
            }
            Ok(())
        };
        count(w, &TIME, 1)?;
        w.write_all(&time.to_le_bytes())?;
        count(w, &POINTS, n)?;
        f32s(w, &mut idx.iter().flat_map(|&i| s.pos[i]))?;
        count(w, &CELLS[0], n)?;
        for k in 0..n as u32 {
            w.write_all(&k.to_le_bytes())?;
        }
        count(w, &CELLS[1], n)?;
        for k in 1..=n as u32 {
            w.write_all(&k.to_le_bytes())?;
        }
        count(w, &CELLS[2], n)?;
        w.write_all(&vec![1u8; n])?;
        for a in &POINT_DATA {
            count(w, a, n)?;
            match a.name {
                "temperature" => f32s(w, &mut idx.iter().map(|&i| s.temperature[i]))?,
                "phase" => {
                    let p: Vec<u8> = idx
                        .iter()
                        .map(|&i| phase(s, i, t_boil[s.material(i)]))
                        .collect();
                    w.write_all(&p)?
                }
                "velocity" => f32s(w, &mut idx.iter().flat_map(|&i| s.velocity[i]))?,
                "density" => f32s(w, &mut idx.iter().map(|&i| s.density[i]))?,
                "pressure" => f32s(w, &mut idx.iter().map(|&i| s.pressure[i]))?,
                "peak_temperature" => f32s(w, &mut idx.iter().map(|&i| s.peak[i]))?,
                "liquid_fraction" => f32s(w, &mut idx.iter().map(|&i| s.liquid_fraction[i]))?,
                "body" => {
                    let b: Vec<u8> = idx.iter().map(|&i| s.body(i) as u8).collect();
                    w.write_all(&b)?
                }
                "refine" => {
                    let l: Vec<u8> = idx.iter().map(|&i| s.level(i) as u8).collect();
                    w.write_all(&l)?
                }
                other => unreachable!("no writer for VTK array {other}"),
            }
        }
        w.write_all(b"\n</AppendedData>\n</VTKFile>\n")
    })
}
