//! The process-wide registry of live instances: the one piece of global state of this
//! layer.
//!
//! It holds only addresses (and the model type behind each), no model data, and is
//! consulted ONLY by `fmi2Instantiate` (insert) and `fmi2FreeInstance` (remove), so that a
//! second `fmi2FreeInstance` of the same pointer is recognised and ignored instead of
//! freeing memory twice. The hot path (`fmi2DoStep`, get, set) never touches it and stays
//! lock-free; a pointer that was already freed passed to those functions is undefined
//! behaviour, as in every FMU. Limitation: once freed, an address may be reused by a later
//! `fmi2Instantiate`, after which a stale free of the old pointer would free the new instance.

use std::any::TypeId;
use std::collections::BTreeMap;
use std::sync::{Mutex, MutexGuard};

static LIVE_INSTANCES: Mutex<BTreeMap<usize, TypeId>> = Mutex::new(BTreeMap::new());

fn live() -> MutexGuard<'static, BTreeMap<usize, TypeId>> {
    // The map is consistent after any panic (single insert/remove), so poisoning is ignored.
    LIVE_INSTANCES.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Record a freshly boxed instance of model type `model`.
pub(crate) fn register(address: usize, model: TypeId) {
    live().insert(address, model);
}

/// Remove `address` if it is a live instance of model type `model`; false if it is not
/// (never instantiated here, already freed, or another model's instance).
pub(crate) fn unregister(address: usize, model: TypeId) -> bool {
    let mut live = live();
    match live.get(&address) {
        Some(&registered) if registered == model => {
            live.remove(&address);
            true
        }
        _ => false,
    }
}

/// Number of live instances in this process (all model types), for tests and diagnostics.
pub fn live_instances() -> usize {
    live().len()
}
