//! Reading a TOML data file: an error names the file and, for a parse error (an unknown key
//! among them), the line.

use serde::de::DeserializeOwned;
use std::path::Path;

/// TOML text into `T`; `origin` names the text in the message.
pub fn parse<T: DeserializeOwned>(text: &str, origin: &str) -> Result<T, String> {
    toml::from_str(text).map_err(|e| {
        let line = e.span().map_or(0, |s| line(text, s.start));
        format!("{origin}: line {line}: {}", e.message())
    })
}

/// The line (from 1) of byte `offset` in `text`.
pub fn line(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// A TOML file into `T`.
pub fn read<T: DeserializeOwned>(path: &Path) -> Result<T, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    parse(&text, &path.display().to_string())
}
