//! Reading a data file: TOML parsed with the file, line and field named on error, a check run
//! on what was read, positive values required. Below every model that reads a file.

use crate::ModelError;
use std::path::Path;

/// Parses a TOML text into `T`, naming the file, line and field on error.
pub fn parse_toml<T: serde::de::DeserializeOwned>(
    path: &Path,
    text: &str,
) -> Result<T, ModelError> {
    toml::from_str(text).map_err(|e| {
        let line = e
            .span()
            .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
        let msg = e.message().to_string();
        match line {
            Some(l) => ModelError::parse(path, format!("line {l}: {msg}")),
            None => ModelError::parse(path, msg),
        }
    })
}

pub fn read_toml<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T, ModelError> {
    let text = std::fs::read_to_string(path).map_err(|source| ModelError::Io {
        path: path.to_owned(),
        source,
    })?;
    parse_toml(path, &text)
}

/// Reads a configuration file and checks it with `validate`, naming the file on either error.
pub fn load_validated<T: serde::de::DeserializeOwned>(
    path: &Path,
    validate: impl Fn(&T) -> Result<(), String>,
) -> Result<T, ModelError> {
    let cfg: T = read_toml(path)?;
    validate(&cfg).map_err(|m| ModelError::parse(path, m))?;
    Ok(cfg)
}

/// Every named value must be a finite positive number.
pub fn require_positive(fields: &[(&str, f64)]) -> Result<(), String> {
    match fields.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
        Some((name, v)) => Err(format!("field '{name}' must be a positive number, got {v}")),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A bad field names its file, its line and itself.
    #[test]
    fn toml_errors_name_the_line_and_the_field() {
        #[derive(Debug, serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        #[allow(dead_code)]
        struct T {
            a: f64,
            b: f64,
        }
        let e = parse_toml::<T>(Path::new("s.toml"), "a = 1.0\nb = \"x\"\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("s.toml") && e.contains("line 2"), "{e}");
        let e = parse_toml::<T>(Path::new("s.toml"), "a = 1.0\nb = 2.0\nc = 3.0\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3") && e.contains("`c`"), "{e}");
    }
}
