//! Recording variables at every communication point and writing them as CSV.
//!
//! The CSV is the one fmpy writes and reads: a header line `time,<name>,<name>,...` and one
//! row per communication point. Column names are the plain FMI variable names when they are
//! unique among the recorded columns (as in fmpy's output for one FMU), otherwise
//! `<instance>.<variable>`. Numbers are written with Rust's shortest round-trip formatting
//! (`{:e}`), so parsing them back gives the same `f64` bit for bit.

use std::collections::HashMap;
use std::io::Write;
use std::path::Path;

use crate::error::SlaveError;
use crate::master::slave::Slave;
use crate::master::{Exchange, Flow, Observer};
use crate::system::{Endpoint, ResolvedSystem};

/// Records chosen Real variables at every communication point.
#[derive(Debug, Clone)]
pub struct Recorder {
    columns: Vec<String>,
    /// (slave index, value references, first column) per slave with recorded variables.
    groups: Vec<(usize, Vec<u32>, usize)>,
    buffer: Vec<f64>,
    /// Row-major: time then the columns.
    rows: Vec<f64>,
}

impl Recorder {
    /// Records `endpoints` of `system` (e.g. `system.record`).
    pub fn new(system: &ResolvedSystem, endpoints: &[Endpoint]) -> Self {
        let plain: Vec<&str> = endpoints
            .iter()
            .map(|e| system.fmus[e.fmu].interface.variables[e.variable].name.as_str())
            .collect();
        let mut counts: HashMap<&str, usize> = HashMap::new();
        for name in &plain {
            *counts.entry(name).or_default() += 1;
        }
        let columns = endpoints
            .iter()
            .zip(&plain)
            .map(|(e, name)| {
                if counts[name] == 1 {
                    (*name).to_owned()
                } else {
                    system.qualified_name(*e)
                }
            })
            .collect();
        // Keep the columns in the requested order; group consecutive ones of one slave.
        let mut groups: Vec<(usize, Vec<u32>, usize)> = Vec::new();
        for (column, e) in endpoints.iter().enumerate() {
            let vr = system.fmus[e.fmu].interface.variables[e.variable].value_reference;
            match groups.last_mut() {
                Some((fmu, refs, _)) if *fmu == e.fmu => refs.push(vr),
                _ => groups.push((e.fmu, vec![vr], column)),
            }
        }
        Recorder {
            columns,
            groups,
            buffer: vec![0.0; endpoints.len()],
            rows: Vec::new(),
        }
    }

    /// A recording read back (e.g. from its CSV): `rows` row-major, time then `columns`,
    /// each row `columns.len() + 1` values long. It observes nothing: it only answers
    /// [`Recorder::series`] and the like.
    pub fn from_rows(columns: Vec<String>, rows: Vec<f64>) -> Self {
        assert_eq!(rows.len() % (columns.len() + 1), 0, "rows of {} values", columns.len() + 1);
        Recorder {
            buffer: Vec::new(),
            groups: Vec::new(),
            columns,
            rows,
        }
    }

    /// Column names without `time`.
    pub fn columns(&self) -> &[String] {
        &self.columns
    }

    /// Number of rows recorded.
    pub fn len(&self) -> usize {
        self.rows.len() / (self.columns.len() + 1)
    }

    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// Row `i`: time, then the columns.
    pub fn row(&self, i: usize) -> &[f64] {
        let width = self.columns.len() + 1;
        &self.rows[i * width..(i + 1) * width]
    }

    /// The time series of one column (by name), or `None`.
    pub fn series(&self, column: &str) -> Option<Vec<f64>> {
        let index = self.columns.iter().position(|c| c == column)?;
        Some((0..self.len()).map(|i| self.row(i)[index + 1]).collect())
    }

    /// The recorded times (s).
    pub fn times(&self) -> Vec<f64> {
        (0..self.len()).map(|i| self.row(i)[0]).collect()
    }

    /// Forgets every row (the columns stay).
    pub fn clear(&mut self) {
        self.rows.clear();
    }

    /// Writes the CSV (see the module documentation).
    pub fn write_csv(&self, path: &Path) -> std::io::Result<()> {
        let file = std::fs::File::create(path)?;
        let mut out = std::io::BufWriter::new(file);
        self.write_csv_to(&mut out)?;
        out.flush()
    }

    pub fn write_csv_to(&self, out: &mut impl Write) -> std::io::Result<()> {
        write!(out, "time")?;
        for column in &self.columns {
            write!(out, ",{}", quote(column))?;
        }
        writeln!(out)?;
        for i in 0..self.len() {
            let row = self.row(i);
            for (j, value) in row.iter().enumerate() {
                if j > 0 {
                    write!(out, ",")?;
                }
                write!(out, "{value:e}")?;
            }
            writeln!(out)?;
        }
        Ok(())
    }
}

/// Quotes a column name if it contains a comma or a quote (structured names may contain
/// brackets, which need no quoting).
fn quote(name: &str) -> String {
    if name.contains([',', '"']) {
        format!("\"{}\"", name.replace('"', "\"\""))
    } else {
        name.to_owned()
    }
}

impl Observer for Recorder {
    fn observe(&mut self, time: f64, slaves: &mut [Box<dyn Slave>], _exchange: &Exchange<'_>) -> Result<Flow, SlaveError> {
        for (fmu, refs, first) in &self.groups {
            let slice = &mut self.buffer[*first..*first + refs.len()];
            slaves[*fmu].get_real(refs, slice)?;
        }
        self.rows.push(time);
        self.rows.extend_from_slice(&self.buffer);
        Ok(Flow::Continue)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::master::tests::oscillator_system;
    use crate::master::Master;

    #[test]
    fn csv_round_trips_bit_for_bit() {
        let (system, slaves) = oscillator_system(0.01, 0.3);
        let mut recorder = Recorder::new(&system, &system.record);
        let mut master = Master::new(&system, slaves).expect("master");
        master.initialize(&[]).expect("init");
        master.run(&mut recorder);
        assert_eq!(recorder.len(), 31);
        // Default record: mass.x, mass.v, spring.force; names are unique, so unqualified.
        assert_eq!(recorder.columns(), ["x", "v", "force"]);
        let mut text = Vec::new();
        recorder.write_csv_to(&mut text).expect("write");
        let text = String::from_utf8(text).expect("utf8");
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("time,x,v,force"));
        for (i, line) in lines.enumerate() {
            let parsed: Vec<f64> = line.split(',').map(|s| s.parse().expect("number")).collect();
            assert_eq!(parsed.as_slice(), recorder.row(i), "row {i}");
        }
        let x = recorder.series("x").expect("x");
        assert_eq!(x[0], 1.0);
        assert!(x[30] < 1.0);
    }

    #[test]
    fn duplicate_names_are_qualified() {
        let (system, _) = oscillator_system(0.01, 0.3);
        // mass.x (output) and spring.x (input) share the plain name "x".
        let endpoints = [
            system.endpoint(0, "x").expect("mass.x"),
            system.endpoint(1, "x").expect("spring.x"),
        ];
        let recorder = Recorder::new(&system, &endpoints);
        assert_eq!(recorder.columns(), ["mass.x", "spring.x"]);
    }
}
