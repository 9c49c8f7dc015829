//! Names of a study's variants and their run directories.

use babble_schemas::sha256_hex;

/// Every combination of the varied values, the first key varying slowest.
pub(super) fn grid(vary: &[(String, Vec<String>)]) -> Vec<Vec<(String, String)>> {
    let mut out = vec![Vec::new()];
    for (key, values) in vary {
        out = out
            .into_iter()
            .flat_map(|prefix: Vec<(String, String)>| {
                values.iter().map(move |v| {
                    let mut p = prefix.clone();
                    p.push((key.clone(), v.clone()));
                    p
                })
            })
            .collect();
    }
    out
}

/// `key=value` pairs joined by `,`; `base` when nothing is varied.
pub fn variant_name(settings: &[(String, String)]) -> String {
    if settings.is_empty() {
        return "base".into();
    }
    settings.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join(",")
}

/// A variant as a directory name: characters other than letters, digits and
/// `._=,+-` are percent-encoded, so values such as `[1, 2]` or a path stay one name.
/// A name longer than [`MAX_DIR_NAME`] bytes (file systems allow 255) keeps its first
/// part and ends in a hash of the whole variant, so it stays unique.
pub fn dir_name(variant: &str) -> String {
    let full = encoded(variant);
    if full.len() <= MAX_DIR_NAME {
        return full;
    }
    let mut cut = MAX_DIR_NAME - 18;
    while !full.is_char_boundary(cut) {
        cut -= 1;
    }
    format!("{}~{}", &full[..cut], &sha256_hex(variant.as_bytes())[..16])
}

/// The longest variant directory name kept whole.
pub const MAX_DIR_NAME: usize = 120;

fn encoded(variant: &str) -> String {
    let mut out = String::new();
    for (i, c) in variant.chars().enumerate() {
        // A leading dot would hide the directory (or make `..`).
        if c.is_ascii_alphanumeric() || "=,+-".contains(c) || (c == '.' && i > 0) || (c == '_' && i > 0) {
            out.push(c);
        } else {
            let mut buf = [0u8; 4];
            for b in c.encode_utf8(&mut buf).bytes() {
                out.push_str(&format!("%{b:02X}"));
            }
        }
    }
    out
}
