//! Setting numeric keys of a case file by path ("beam.power", "body[1].initial_temperature",
//! "beam.start[0]"), keeping the rest of the file as written.

use crate::error::{Error, Result};

enum Seg {
    Key(String),
    Index(usize),
}

fn segments(path: &str) -> Result<Vec<Seg>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (name, mut rest) = match part.find('[') {
            Some(b) => (&part[..b], &part[b..]),
            None => (part, ""),
        };
        if name.is_empty() {
            return Err(Error::invalid(path, "empty key in the path"));
        }
        out.push(Seg::Key(name.to_owned()));
        while let Some(r) = rest.strip_prefix('[') {
            let e = r
                .find(']')
                .ok_or_else(|| Error::invalid(path, "unclosed ["))?;
            let i = r[..e]
                .parse()
                .map_err(|_| Error::invalid(path, format!("bad index {:?}", &r[..e])))?;
            out.push(Seg::Index(i));
            rest = &r[e + 1..];
        }
    }
    Ok(out)
}

/// Keys whose values are counts (integers in the case file).
const INTEGER_KEYS: [&str; 5] = [
    "refine",
    "max_iterations",
    "nonlinear_passes",
    "heat_every",
    "image_width",
];

/// The case text with the numeric key at `path` set to `value` (created if its table exists).
pub fn set(text: &str, path: &str, value: f64) -> Result<String> {
    use toml_edit::{DocumentMut, Item, Value};
    let mut doc: DocumentMut = text
        .parse()
        .map_err(|e: toml_edit::TomlError| Error::invalid("case", e.to_string()))?;
    let segs = segments(path)?;
    let mut item: &mut Item = doc.as_item_mut();
    let last = segs.len() - 1;
    for (k, seg) in segs.iter().enumerate() {
        let next = match seg {
            Seg::Key(key) => {
                let table = item.as_table_like_mut().ok_or_else(|| {
                    Error::invalid(path, format!("{key:?} is not inside a table"))
                })?;
                if table.get(key).is_none() && k == last {
                    // A key the case leaves out takes the type the case file gives it.
                    if INTEGER_KEYS.contains(&key.as_str()) && value.fract() == 0.0 {
                        table.insert(key, toml_edit::value(value as i64));
                    } else {
                        table.insert(key, toml_edit::value(value));
                    }
                    return Ok(doc.to_string());
                }
                table
                    .get_mut(key)
                    .ok_or_else(|| Error::invalid(path, format!("no key {key:?} in the case")))?
            }
            Seg::Index(i) => match item {
                Item::ArrayOfTables(a) => {
                    let t = a
                        .get_mut(*i)
                        .ok_or_else(|| Error::invalid(path, format!("no element {i}")))?;
                    // Arrays of tables hold tables: continue from one as an item.
                    let rest: Vec<String> = segs[k + 1..]
                        .iter()
                        .map(|s| match s {
                            Seg::Key(n) => n.clone(),
                            Seg::Index(i) => format!("[{i}]"),
                        })
                        .collect();
                    let sub = rest.join(".").replace(".[", "[");
                    let mut inner = DocumentMut::new();
                    *inner.as_table_mut() = t.clone();
                    let changed = set(&inner.to_string(), &sub, value)?;
                    let parsed: DocumentMut = changed.parse().unwrap();
                    *t = parsed.as_table().clone();
                    return Ok(doc.to_string());
                }
                Item::Value(Value::Array(a)) => {
                    if k != last {
                        return Err(Error::invalid(path, "only numbers can be set in arrays"));
                    }
                    let slot = a
                        .get_mut(*i)
                        .ok_or_else(|| Error::invalid(path, format!("no element {i}")))?;
                    if slot.as_float().is_none() && slot.as_integer().is_none() {
                        return Err(Error::invalid(path, "is not a number"));
                    }
                    *slot = Value::from(value);
                    return Ok(doc.to_string());
                }
                _ => return Err(Error::invalid(path, "is not an array")),
            },
        };
        item = next;
    }
    match item {
        // An integer key stays an integer when the value is whole.
        Item::Value(v) if v.as_integer().is_some() && value.fract() == 0.0 => {
            *v = Value::from(value as i64);
            Ok(doc.to_string())
        }
        Item::Value(v) if v.as_float().is_some() || v.as_integer().is_some() => {
            *v = Value::from(value);
            Ok(doc.to_string())
        }
        _ => Err(Error::invalid(path, "is not a number in the case")),
    }
}

/// The case text with every "KEY=VALUE" of `sets` (as `--set` gives them) applied in order.
pub fn apply_sets(mut text: String, sets: &[String]) -> Result<String> {
    for kv in sets {
        text = match word_set(kv) {
            Some((k, w)) => set_word(&text, k, w)?,
            None => {
                let (k, v) = parse_set(kv)?;
                set(&text, &k, v)?
            }
        };
    }
    Ok(text)
}

/// "KEY=WORD" with a word for a value (`flow.model=metal`, `numerics.time_scheme=bdf2`): a
/// lowercase letter, then lowercase letters, digits and underscores, never a number.
fn word_set(kv: &str) -> Option<(&str, &str)> {
    let (k, v) = kv.split_once('=')?;
    let v = v.trim();
    let word = v.starts_with(|c: char| c.is_ascii_lowercase())
        && v.chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
    word.then_some((k.trim(), v))
}

/// The case text with the word key `TABLE.KEY` set to the string `word`, or the boolean for
/// `true` and `false` (the table created if missing); the solver's own checks judge the word.
pub fn set_word(text: &str, path: &str, word: &str) -> Result<String> {
    use toml_edit::{DocumentMut, Item, Table};
    let mut doc: DocumentMut = text
        .parse()
        .map_err(|e: toml_edit::TomlError| Error::invalid("case", e.to_string()))?;
    let Some((table, key)) = path
        .split_once('.')
        .filter(|(t, k)| !t.is_empty() && !k.is_empty() && !k.contains('.') && !path.contains('['))
    else {
        return Err(Error::invalid(
            path,
            "a word value needs a key TABLE.KEY (for example flow.model=metal)",
        ));
    };
    let root = doc.as_table_mut();
    if root.get(table).is_none() {
        root.insert(table, Item::Table(Table::new()));
    }
    let t = root[table]
        .as_table_like_mut()
        .ok_or_else(|| Error::invalid(path, format!("{table:?} is not a table")))?;
    // true and false are TOML's booleans (output.slices=false), every other word a string.
    let v = match word {
        "true" => toml_edit::value(true),
        "false" => toml_edit::value(false),
        w => toml_edit::value(w),
    };
    t.insert(key, v);
    Ok(doc.to_string())
}

/// Parses "KEY=VALUE" (`--set`) into the key and its number.
pub fn parse_set(kv: &str) -> Result<(String, f64)> {
    let (key, value) = kv
        .split_once('=')
        .ok_or_else(|| Error::invalid("--set", format!("{kv:?} is not KEY=VALUE")))?;
    let value: f64 = value
        .trim()
        .parse()
        .map_err(|_| Error::invalid("--set", format!("{value:?} in {kv:?} is not a number")))?;
    Ok((key.trim().to_owned(), value))
}

/// Parses "key=lo:hi:n" (sweep) or "key=lo:hi" (tune) into (key, lo, hi, n).
pub fn parse_vary(spec: &str, with_count: bool) -> Result<(String, f64, f64, usize)> {
    let bad = |why: &str| Error::invalid("--vary", format!("{spec:?}: {why}"));
    let (key, range) = spec
        .split_once('=')
        .ok_or_else(|| bad("expected KEY=LO:HI"))?;
    let parts: Vec<&str> = range.split(':').collect();
    let want = if with_count { 3 } else { 2 };
    if parts.len() != want {
        return Err(bad(if with_count {
            "expected KEY=LO:HI:N"
        } else {
            "expected KEY=LO:HI"
        }));
    }
    let num = |s: &str| {
        s.trim()
            .parse::<f64>()
            .map_err(|_| bad(&format!("{s:?} is not a number")))
    };
    let (lo, hi) = (num(parts[0])?, num(parts[1])?);
    let n = if with_count {
        parts[2]
            .trim()
            .parse::<usize>()
            .ok()
            .filter(|&n| n >= 1)
            .ok_or_else(|| bad("the count must be a whole number >= 1"))?
    } else {
        2
    };
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(bad("bounds must be finite"));
    }
    Ok((key.trim().to_owned(), lo, hi, n))
}

#[cfg(test)]
mod tests {
    use super::*;
    const T: &str = "[beam]\npower = 100.0\nstart = [1.0, 2.0]\n\n[[body]]\nmin = [0.0, 0.0, 0.0]\ninitial_temperature = 300.0\n\n[[body]]\ninitial_temperature = 400.0\n";
    #[test]
    fn sets_keys() {
        let s = set(T, "beam.power", 250.0).unwrap();
        assert!(s.contains("power = 250.0"), "{s}");
        let s = set(T, "beam.start[1]", 5.0).unwrap();
        assert!(s.contains("start = [1.0, 5.0]"), "{s}");
        let s = set(T, "body[1].initial_temperature", 500.0).unwrap();
        let v: toml::Table = s.parse().unwrap();
        assert_eq!(v["body"][1]["initial_temperature"].as_float(), Some(500.0));
        assert_eq!(v["body"][0]["initial_temperature"].as_float(), Some(300.0));
        let s = set(T, "beam.speed", 0.01).unwrap();
        assert!(s.contains("speed = 0.01"));
        assert!(set(T, "nothere.x", 1.0).is_err());
    }

    #[test]
    fn sets_words_and_booleans() {
        let s = apply_sets(
            T.to_owned(),
            &[
                "flow.model=metal".into(),
                "output.slices=false".into(),
                "numerics.time_scheme=bdf2".into(),
                "numerics.dx=2e-4".into(),
            ],
        )
        .unwrap();
        let v: toml::Table = s.parse().unwrap();
        assert_eq!(v["flow"]["model"].as_str(), Some("metal"));
        assert_eq!(v["numerics"]["time_scheme"].as_str(), Some("bdf2"));
        assert_eq!(v["numerics"]["dx"].as_float(), Some(2e-4));
        assert_eq!(v["output"]["slices"].as_bool(), Some(false));
    }
}
