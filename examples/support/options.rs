//! Command-line pieces the examples share.

/// `--param NAME=VALUE`: an FMU parameter by name and its value.
pub fn parse_parameter(text: &str) -> Result<(String, f64), String> {
    let (name, value) = text.split_once('=').ok_or_else(|| format!("{text}: expected NAME=VALUE"))?;
    let value = value.trim().parse::<f64>().map_err(|e| format!("{text}: {e}"))?;
    Ok((name.trim().to_string(), value))
}
