//! `report.html`: one self-contained page per run, sweep or convergence study, that opens in any
//! browser with no network: the case, the answers with their estimated errors where known, the
//! pictures and plots embedded as base64 PNG data.

use crate::error::{Error, Result};
use base64::Engine;
use std::path::Path;

/// A page being built: sections of tables, pictures and notes.
pub struct Report {
    title: String,
    body: String,
}

/// Escapes text for HTML.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

impl Report {
    pub fn new(title: &str) -> Report {
        Report {
            title: title.to_owned(),
            body: String::new(),
        }
    }

    pub fn heading(&mut self, text: &str) {
        self.body += &format!("<h2>{}</h2>\n", esc(text));
    }

    pub fn paragraph(&mut self, text: &str) {
        self.body += &format!("<p>{}</p>\n", esc(text));
    }

    /// A table of rows, the first row its header.
    pub fn table(&mut self, rows: &[Vec<String>]) {
        let Some((head, rest)) = rows.split_first() else {
            return;
        };
        self.body += "<table>\n<tr>";
        for h in head {
            self.body += &format!("<th>{}</th>", esc(h));
        }
        self.body += "</tr>\n";
        for r in rest {
            self.body += "<tr>";
            for c in r {
                self.body += &format!("<td>{}</td>", esc(c));
            }
            self.body += "</tr>\n";
        }
        self.body += "</table>\n";
    }

    /// Preformatted text (the report line, a case file).
    pub fn text_block(&mut self, text: &str) {
        self.body += &format!("<pre>{}</pre>\n", esc(text));
    }

    /// The PNG at `path`, embedded, with a caption; nothing if the file is not there.
    pub fn picture(&mut self, path: &Path, caption: &str) -> Result<()> {
        if !path.exists() {
            return Ok(());
        }
        let bytes = std::fs::read(path).map_err(|e| Error::Io {
            path: path.display().to_string(),
            source: e,
        })?;
        let data = base64::engine::general_purpose::STANDARD.encode(bytes);
        self.body += &format!(
            "<figure><img alt=\"{c}\" src=\"data:image/png;base64,{data}\"><figcaption>{c}</figcaption></figure>\n",
            c = esc(caption)
        );
        Ok(())
    }

    /// The page.
    pub fn html(&self) -> String {
        format!(
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{t}</title>\n<style>\n{STYLE}</style>\n</head>\n<body>\n<h1>{t}</h1>\n{b}<footer>ebweld {v}</footer>\n</body>\n</html>\n",
            t = esc(&self.title),
            b = self.body,
            v = env!("CARGO_PKG_VERSION")
        )
    }

    /// Writes the page to `path` (atomically).
    pub fn write(&self, path: &Path) -> Result<()> {
        super::write_atomic(path, self.html().as_bytes())
    }
}

const STYLE: &str = "body { font-family: sans-serif; margin: 2em; max-width: 1400px; color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 1.5em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.5em 0; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; }
th { background: #f0f0f0; }
figure { display: inline-block; margin: 0.5em; vertical-align: top; }
figcaption { font-size: 0.9em; color: #555; }
pre { background: #f7f7f7; padding: 0.6em; overflow-x: auto; font-size: 0.85em; }
footer { margin-top: 2em; font-size: 0.8em; color: #888; }
";

#[cfg(test)]
mod tests {
    #[test]
    fn text_is_escaped_and_pictures_embedded() {
        let dir = std::env::temp_dir().join("ebweld_report_test");
        std::fs::create_dir_all(&dir).unwrap();
        let png = dir.join("a.png");
        let c = crate::output::canvas::Canvas::new(4, 3, [10, 20, 30]);
        c.save(&png).unwrap();
        let mut r = super::Report::new("a < b");
        r.table(&[vec!["k".into(), "v".into()], vec!["x".into(), "<1>".into()]]);
        r.picture(&png, "side").unwrap();
        r.picture(&dir.join("missing.png"), "none").unwrap();
        let html = r.html();
        assert!(html.contains("<title>a &lt; b</title>"));
        assert!(html.contains("<td>&lt;1&gt;</td>"));
        assert!(html.contains("src=\"data:image/png;base64,iVBORw0KGgo"));
        assert_eq!(html.matches("<img").count(), 1);
    }
}
