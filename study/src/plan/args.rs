//! The study's command-line lists: `--seeds`, `--vary`, `--variant`.

use crate::StudyError;

/// `--seeds`: `A..B` (inclusive), a list `1,2,5`, or both (`1..4,9`).
pub fn parse_seeds(text: &str) -> Result<Vec<u64>, StudyError> {
    let bad = |m: String| StudyError::Request(format!("--seeds {text}: {m}"));
    let mut seeds = Vec::new();
    for part in text.split(',').map(str::trim) {
        if part.is_empty() {
            return Err(bad("an empty item; give A..B or a list such as 1,2,5".into()));
        }
        let number =
            |s: &str| s.trim().parse::<u64>().map_err(|_| bad(format!("`{s}` is not a seed (a whole number ≥ 0)")));
        if let Some((a, b)) = part.split_once("..") {
            let (a, b) = (number(a)?, number(b.trim_start_matches('='))?);
            if b < a {
                return Err(bad(format!("{part}: the range is empty (give A..B with A ≤ B)")));
            }
            if b - a >= 100_000 {
                return Err(bad(format!("{part}: more than 100 000 seeds")));
            }
            seeds.extend(a..=b);
        } else {
            seeds.push(number(part)?);
        }
    }
    let mut sorted = seeds.clone();
    sorted.sort_unstable();
    if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        return Err(bad(format!("seed {} is given twice", w[0])));
    }
    Ok(seeds)
}

/// `--vary KEY=V1,V2,…`. Commas inside brackets, braces or quotes belong to a value,
/// so `cma-babbling.goals=[1,2],[3]` has two values.
pub fn parse_vary(text: &str) -> Result<(String, Vec<String>), StudyError> {
    let bad = |m: String| StudyError::Request(format!("--vary {text}: {m}"));
    let (key, values) = text.split_once('=').ok_or_else(|| bad("give KEY=V1,V2,… (e.g. gmm-fit.n_init=1,5)".into()))?;
    let key = key.trim();
    if key.is_empty() {
        return Err(bad("no key before `=`".into()));
    }
    if values.trim().is_empty() {
        return Err(bad(format!("no values after `=`; give {key}=V1,V2")));
    }
    let items = split_outside(values, ',', "value").map_err(|e| bad(e.to_string()))?;
    let mut sorted = items.clone();
    sorted.sort();
    if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        return Err(bad(format!("value {} is given twice", w[0])));
    }
    Ok((key.to_string(), items))
}

/// `--variant KEY=V;KEY=V…`: one variant setting several keys (`;` inside brackets or
/// quotes belongs to a value); `base` for the pipeline as it is.
pub fn parse_variant(text: &str) -> Result<Vec<(String, String)>, StudyError> {
    let bad = |m: String| StudyError::Request(format!("--variant {text}: {m}"));
    if text.trim() == "base" {
        return Ok(Vec::new());
    }
    let mut out: Vec<(String, String)> = Vec::new();
    for item in split_outside(text, ';', "item").map_err(|e| bad(e.to_string()))? {
        let (k, v) = item.split_once('=').ok_or_else(|| bad(format!("`{item}`: give KEY=VALUE")))?;
        let (k, v) = (k.trim(), v.trim());
        if k.is_empty() || v.is_empty() {
            return Err(bad(format!("`{item}`: give KEY=VALUE")));
        }
        if out.iter().any(|(key, _)| key == k) {
            return Err(bad(format!("{k} is set twice")));
        }
        out.push((k.to_string(), v.to_string()));
    }
    Ok(out)
}

/// A list that does not split into items.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
enum SplitError {
    #[error("a closing bracket without its opening one")]
    Unopened,
    #[error("unbalanced brackets or quotes")]
    Unbalanced,
    /// An empty item between two separators (`what`: item, value).
    #[error("an empty {what} between `{sep}`s")]
    Empty { what: &'static str, sep: char },
}

/// `text` split at `sep` outside brackets, braces and quotes (`what` names an item).
fn split_outside(text: &str, sep: char, what: &'static str) -> Result<Vec<String>, SplitError> {
    let (mut depth, mut quote) = (0i32, None::<char>);
    let mut items = vec![String::new()];
    for c in text.chars() {
        match (quote, c) {
            (Some(q), c) if c == q => quote = None,
            (Some(_), _) => {}
            (None, '"' | '\'') => quote = Some(c),
            (None, '[' | '{') => depth += 1,
            (None, ']' | '}') => {
                depth -= 1;
                if depth < 0 {
                    return Err(SplitError::Unopened);
                }
            }
            (None, c) if c == sep && depth == 0 => {
                items.push(String::new());
                continue;
            }
            _ => {}
        }
        items.last_mut().expect("never empty").push(c);
    }
    if depth != 0 || quote.is_some() {
        return Err(SplitError::Unbalanced);
    }
    let items: Vec<String> = items.into_iter().map(|s| s.trim().to_string()).collect();
    if items.iter().any(String::is_empty) {
        return Err(SplitError::Empty { what, sep });
    }
    Ok(items)
}
