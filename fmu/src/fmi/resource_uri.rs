//! The resource location of fmi2Instantiate: a `file:` URI (`file:///abs/path`, `file:/abs/path`,
//! `file://localhost/abs/path`), percent-encoded, to a directory.

use std::path::PathBuf;

pub fn to_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("resource location '{uri}' is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // authority: empty or localhost
        let (host, p) = match after.find('/') {
            Some(i) => (&after[..i], &after[i..]),
            None => (after, ""),
        };
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location '{uri}' names a remote host '{host}'"
            ));
        }
        p
    } else {
        rest
    };
    let decoded = percent_decode(path)
        .ok_or_else(|| format!("resource location '{uri}' has a bad percent escape"))?;
    if decoded.is_empty() {
        return Err(format!("resource location '{uri}' has no path"));
    }
    Ok(PathBuf::from(decoded))
}

fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_the_uri_forms_importers_send() {
        assert_eq!(
            to_path("file:///tmp/a%20b/resources").unwrap(),
            PathBuf::from("/tmp/a b/resources")
        );
        assert_eq!(to_path("file:/tmp/x").unwrap(), PathBuf::from("/tmp/x"));
        assert_eq!(
            to_path("file://localhost/tmp/x/").unwrap(),
            PathBuf::from("/tmp/x/")
        );
        assert!(to_path("http://example.org/x").is_err());
        assert!(to_path("file://server/x").is_err());
        assert!(to_path("file:///bad%zz").is_err());
    }
}
