//! Writing a viewer page: the template `assets/viewer.html` with the style sheet, the scripts
//! and the data (one JSON blob) inlined, so that the page needs no network and no server.

use std::path::Path;

use super::Page;
use crate::error::Error;

const TEMPLATE: &str = include_str!("assets/viewer.html");
const STYLE: &str = include_str!("assets/viewer.css");
/// Loaded first, on its own: it records errors even when `viewer.js` cannot run at all.
const ERRORS: &str = include_str!("assets/errors.js");
const SCRIPT: &str = include_str!("assets/viewer.js");

/// `text` safe inside HTML text and attribute values.
fn escape_html(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The page's HTML.
pub fn render(page: &Page) -> Result<String, Error> {
    let data = serde_json::to_string(page).map_err(|e| Error::Usage(format!("viewer data: {e}")))?;
    // "</" would end the <script> element early ("</script>" in a label); "<\/" is the same
    // JSON string.
    let data = data.replace("</", "<\\/");
    // The data goes in last, so that nothing in it is read as a placeholder.
    Ok(TEMPLATE
        .replace("{{title}}", &escape_html(&page.title))
        .replace("{{style}}", STYLE)
        .replace("{{errors}}", ERRORS)
        .replace("{{script}}", SCRIPT)
        .replace("{{data}}", &data))
}

/// Writes the page to `path`.
pub fn write(path: &Path, page: &Page) -> Result<(), Error> {
    let html = render(page)?;
    std::fs::write(path, html).map_err(|e| Error::io(format!("writing {}", path.display()), e))
}
