//! Outputs: pictures and plots (PNG), and how files are written.

pub mod canvas;
pub mod colormap;
pub mod pictures;
pub mod plot;
pub mod slices;
pub mod vtk;

/// Writes a file so that a reader never sees it half written: a temporary file beside it,
/// flushed to disk, then renamed over the old one.
pub fn write_atomic(path: &std::path::Path, bytes: &[u8]) -> crate::Result<()> {
    use std::io::Write;
    let io = |e: std::io::Error| crate::Error::Io {
        path: path.display().to_string(),
        source: e,
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.tmp"));
    let mut f = std::fs::File::create(&tmp).map_err(io)?;
    f.write_all(bytes).map_err(io)?;
    f.sync_all().map_err(io)?;
    drop(f);
    std::fs::rename(&tmp, path).map_err(io)
}
