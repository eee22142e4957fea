//! The run directory's writer thread.
//!
//! A checkpoint after every iteration is two `fsync`s and about 260 KB of JSON for the default
//! 60 × 72 swarm: some 3 ms, during which the evaluation threads of a synchronous swarm would
//! all wait (about 3 % of the default optimisation's wall time on two cores, and so of its
//! speed-up). The [`Recorder`] writes them on a thread of its own while the next batch is
//! evaluated. Records are written in the order they are handed over, each atomically (see
//! [`crate::run_dir`]); at most one waits while another is being written, so the files on disk
//! are never more than one iteration behind, and a resume from them is bit-identical as before.

use std::sync::mpsc::{self, SyncSender};
use std::thread::{Scope, ScopedJoinHandle};

use crate::error::{PsoError, Result};
use crate::run_dir::{BestRecord, Checkpoint, RunDir};

/// A file for the run directory.
pub(crate) enum Record {
    Checkpoint(Box<Checkpoint>),
    Best(Box<BestRecord>),
}

/// Writes [`Record`]s into a run directory on a scoped thread.
pub(crate) struct Recorder<'scope> {
    sender: Option<SyncSender<Record>>,
    writer: Option<ScopedJoinHandle<'scope, Result<()>>>,
    dir: RunDir,
}

impl<'scope> Recorder<'scope> {
    /// Starts the writer thread inside `scope`.
    pub(crate) fn start<'env>(scope: &'scope Scope<'scope, 'env>, dir: RunDir) -> Self {
        // One record may wait while another is written; a third hand-over blocks until the
        // writer catches up, so a slow disk slows the run instead of filling memory.
        let (sender, records) = mpsc::sync_channel::<Record>(1);
        let target = dir.clone();
        let writer = scope.spawn(move || {
            for record in records {
                match record {
                    Record::Checkpoint(checkpoint) => target.write_checkpoint(&*checkpoint)?,
                    Record::Best(best) => target.write_best(&best)?,
                }
            }
            Ok(())
        });
        Recorder {
            sender: Some(sender),
            writer: Some(writer),
            dir,
        }
    }

    /// Hands `record` to the writer. If the writer has stopped on an error, returns that error
    /// (the record is not written).
    pub(crate) fn submit(&mut self, record: Record) -> Result<()> {
        match &self.sender {
            Some(sender) if sender.send(record).is_ok() => Ok(()),
            // The writer returned early, i.e. a write failed: report why.
            _ => self.finish(),
        }
    }

    /// Waits until every record handed over is written; the first write error, if any.
    pub(crate) fn finish(&mut self) -> Result<()> {
        // Closing the channel ends the writer's loop once it has drained it.
        self.sender = None;
        match self.writer.take() {
            None => Ok(()),
            Some(writer) => writer.join().unwrap_or_else(|_| {
                Err(PsoError::io(
                    self.dir.path(),
                    std::io::Error::other("the run directory's writer thread panicked"),
                ))
            }),
        }
    }
}
