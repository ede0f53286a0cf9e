//! Finding the line of a key path ("beam.power", "body[1].min") in a TOML text, for messages.

/// 1-based line of the deepest item of `path` present in `text`.
pub fn line_of(text: &str, path: &str) -> Option<usize> {
    let doc = toml_edit::Document::parse(text).ok()?;
    let mut item: &toml_edit::Item = doc.as_item();
    let mut span = None;
    for seg in segments(path) {
        let next = match seg {
            Seg::Key(k) => item.get(k.as_str()),
            Seg::Index(i) => item.get(i),
        };
        match next {
            Some(n) => {
                if let Some(s) = n.span() {
                    span = Some(s);
                } else if let Some(t) = n.as_table() {
                    span = t.span().or(span);
                }
                item = n;
            }
            None => break,
        }
    }
    let start = span?.start;
    Some(text[..start.min(text.len())].matches('\n').count() + 1)
}

/// 1-based line of a byte offset.
pub fn line_of_offset(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

enum Seg {
    Key(String),
    Index(usize),
}

fn segments(path: &str) -> Vec<Seg> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let mut rest = part;
        if let Some(b) = rest.find('[') {
            if b > 0 {
                out.push(Seg::Key(rest[..b].to_owned()));
            }
            rest = &rest[b..];
            while let Some(stripped) = rest.strip_prefix('[') {
                let e = stripped.find(']').unwrap_or(stripped.len());
                if let Ok(i) = stripped[..e].parse() {
                    out.push(Seg::Index(i));
                }
                rest = stripped.get(e + 1..).unwrap_or("");
            }
        } else if !rest.is_empty() {
            out.push(Seg::Key(rest.to_owned()));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn finds_lines() {
        let t = "[domain]\nmin = [0, 0, 0]\n\n[beam]\npower = -5\n\n[[body]]\nmin = 1\n[[body]]\nmin = 2\n";
        assert_eq!(line_of(t, "beam.power"), Some(5));
        assert_eq!(line_of(t, "body[1].min"), Some(10));
        assert_eq!(line_of(t, "domain.min[2]"), Some(2));
    }
}
