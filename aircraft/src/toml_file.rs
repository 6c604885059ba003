//! Reading a TOML data file: an error names the file and, for a parse error (an unknown key
//! among them), the line.

use serde::de::DeserializeOwned;
use std::path::Path;

/// TOML text into `T`; `origin` names the text in the message.
pub fn parse<T: DeserializeOwned>(text: &str, origin: &str) -> Result<T, String> {
    toml::from_str(text).map_err(|e| {
        let line = e
            .span()
            .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1)
            .unwrap_or(0);
        format!("{origin}: line {line}: {}", e.message())
    })
}

/// A TOML file into `T`.
pub fn read<T: DeserializeOwned>(path: &Path) -> Result<T, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    parse(&text, &path.display().to_string())
}
