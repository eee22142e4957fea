//! Reading a walk CSV (the [`Recorder`]'s own format, or fmpy's) back into a [`Recorder`],
//! with errors that name the file, the line and what is wrong: a truncated or hand-edited
//! file must not become a blank page.

use std::path::Path;

use crate::error::Error;
use crate::master::record::Recorder;

/// Reads `path` (see [`parse`]).
pub fn read(path: &Path) -> Result<Recorder, Error> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(format!("reading walk CSV {}", path.display()), e))?;
    parse(&bytes, path)
}

/// Parses a CSV with a `time,<column>,...` header and one row of numbers per sample, times
/// increasing, and the columns the viewer needs ([`super::required_columns`]). `path` names
/// the text in errors.
pub fn parse(bytes: &[u8], path: &Path) -> Result<Recorder, Error> {
    let error = |line: Option<u64>, message: String| Error::Csv { path: path.to_owned(), line, message };
    let mut reader = ::csv::ReaderBuilder::new().has_headers(true).flexible(true).from_reader(bytes);
    let header = reader.headers().map_err(|e| error(Some(1), format!("unreadable header: {e}")))?.clone();
    if header.is_empty() || (header.len() == 1 && header[0].trim().is_empty()) {
        return Err(error(None, "the file is empty (no header line)".into()));
    }
    if header[0].trim() != "time" {
        return Err(error(Some(1), format!("the first column is {:?}, not \"time\": not a CSV written by `orchestrator simulate` or fmpy", &header[0])));
    }
    let columns: Vec<String> = header.iter().skip(1).map(|c| c.trim().to_owned()).collect();
    if let Some(twice) = columns.iter().enumerate().find_map(|(i, c)| columns[..i].contains(c).then_some(c)) {
        return Err(error(Some(1), format!("the column {twice:?} appears twice")));
    }
    let missing = super::missing_columns(&Recorder::from_rows(columns.clone(), Vec::new()));
    if !missing.is_empty() {
        return Err(error(Some(1), format!("no column {} (the viewer needs a walk recorded from the walking system)", missing.join(", "))));
    }
    let width = header.len();
    let mut rows = Vec::new();
    let mut previous_time = f64::NEG_INFINITY;
    for record in reader.records() {
        let record = record.map_err(|e| error(e.position().map(|p| p.line()), format!("unreadable row: {e}")))?;
        let line = record.position().map(|p| p.line());
        if record.len() != width {
            return Err(error(
                line,
                format!("{} values where the header has {width} columns (a truncated or damaged file?)", record.len()),
            ));
        }
        for (k, field) in record.iter().enumerate() {
            let name = if k == 0 { "time" } else { &columns[k - 1] };
            let value: f64 = field
                .trim()
                .parse()
                .map_err(|_| error(line, format!("column {name:?}: {field:?} is not a number (a truncated or damaged file?)")))?;
            rows.push(value);
        }
        let time = rows[rows.len() - width];
        if !(time.is_finite() && time > previous_time) {
            return Err(error(line, format!("time {time} does not come after the previous row's {previous_time}")));
        }
        previous_time = time;
    }
    if rows.len() < 2 * width {
        return Err(error(None, format!("{} data rows: a walk to show needs at least two", rows.len() / width)));
    }
    Ok(Recorder::from_rows(columns, rows))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header() -> String {
        let mut names = vec!["time".to_owned()];
        names.extend(crate::viewer::required_columns());
        names.join(",")
    }

    fn row(time: f64) -> String {
        let n = crate::viewer::required_columns().len();
        std::iter::once(time.to_string()).chain((0..n).map(|_| "1e0".to_owned())).collect::<Vec<_>>().join(",")
    }

    fn message(text: &str) -> String {
        parse(text.as_bytes(), Path::new("runs/x/walk.csv")).map(|_| ()).expect_err("an error").to_string()
    }

    #[test]
    fn reads_rows_back() {
        let text = format!("{}\n{}\n{}\n", header(), row(0.0), row(0.001));
        let recorder = parse(text.as_bytes(), Path::new("walk.csv")).expect("parsed");
        assert_eq!(recorder.len(), 2);
        assert_eq!(recorder.times(), [0.0, 0.001]);
        assert_eq!(recorder.series("pelvis.x"), Some(vec![1.0, 1.0]));
    }

    #[test]
    fn names_file_line_and_fault() {
        let good = format!("{}\n{}\n{}\n", header(), row(0.0), row(0.001));
        // Truncated mid-row: fewer values on the last line.
        let cut = &good[..good.len() - 10];
        let m = message(cut);
        assert!(m.contains("runs/x/walk.csv, line 3") && m.contains("where the header has"), "{m}");
        // A value cut inside its number.
        let m = message(&format!("{}\n{}\n{}", header(), row(0.0), row(0.001).replace(",1e0,", ",1e,")));
        assert!(m.contains("line 3") && m.contains("\"1e\" is not a number"), "{m}");
        let m = message("");
        assert!(m.contains("runs/x/walk.csv: the file is empty"), "{m}");
        let m = message("t,x\n0,1\n");
        assert!(m.contains("line 1") && m.contains("not \"time\""), "{m}");
        let m = message("time,pelvis.x\n0,1\n");
        assert!(m.contains("line 1") && m.contains("no column pelvis.y"), "{m}");
        let m = message(&format!("{}\n{}\n{}\n", header(), row(0.1), row(0.1)));
        assert!(m.contains("line 3") && m.contains("does not come after"), "{m}");
        let m = message(&format!("{}\n{}\n", header(), row(0.0)));
        assert!(m.contains("1 data rows"), "{m}");
    }
}
