//! `documentation/index.html` of the FMU: every variable with its unit and meaning, from the
//! variable table.

use super::model_description::escape;
use super::variables::{Causality, VARIABLES};
use std::fmt::Write;

pub fn index_html() -> String {
    let mut html =
        String::from("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>SloshingTank</title></head><body>\n");
    html.push_str("<h1>SloshingTank</h1>\n<p>");
    html.push_str(&escape(env!("CARGO_PKG_DESCRIPTION")));
    html.push_str(
        ". Forces and moments act on the tank, in the tank's axes (x along the length, y across, z up). \
         Inputs are held over each communication step, or ramped linearly when input derivatives are set. \
         A step that goes unstable or gets a non-finite input returns fmi2Discard and sets the fmi2Terminated status; \
         the outputs are those of the last good state.</p>\n",
    );
    for (causality, title) in
        [(Causality::Parameter, "Parameters"), (Causality::Input, "Inputs"), (Causality::Output, "Outputs")]
    {
        // Writing to a String cannot fail.
        let _ = writeln!(
            html,
            "<h2>{title}</h2>\n<table border=\"1\">\n<tr><th>name</th><th>type</th><th>unit</th><th>start</th><th>meaning</th></tr>"
        );
        for v in VARIABLES.iter().filter(|v| v.causality == causality) {
            let _ = writeln!(
                html,
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                v.name,
                v.type_name(),
                v.unit.unwrap_or("-"),
                escape(&v.start().unwrap_or_default()),
                escape(v.description)
            );
        }
        html.push_str("</table>\n");
    }
    html.push_str("</body></html>\n");
    html
}
