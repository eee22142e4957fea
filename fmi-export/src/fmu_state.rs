//! FMU states (`fmi2GetFMUstate` and friends): a snapshot is a clone of the model plus the
//! layer's [`LayerState`]; serialized, it is a magic prefix followed by JSON carrying the
//! model identifier and GUID, both checked when it is read back.

use std::any::TypeId;

use serde::{Deserialize, Serialize};

use crate::instance::{Instance, LayerState};
use crate::FmuModel;

/// Marks a live [`Snapshot`] (a cheap guard against a pointer that is not one).
const SNAPSHOT_TAG: u64 = 0x4558_4f46_4d49_3253; // "EXOFMI2S"

/// Prefix of every serialized FMU state, so a foreign byte vector is refused at once.
pub(crate) const SERIAL_MAGIC: &[u8; 16] = b"exo-gait-fmi2st\n";
/// Version of the envelope after the magic (the layer's own fields). The model's part has
/// its own version, [`FmuModel::STATE_LAYOUT`].
const SERIAL_FORMAT: u32 = 1;

/// What `fmi2GetFMUstate` hands out as `fmi2FMUstate`. `#[repr(C)]` so that the tag and
/// the model type, read through a pointer of any `Snapshot<N>`, lie at the same place.
#[repr(C)]
pub struct Snapshot<M: FmuModel> {
    header: SnapshotHeader,
    pub(crate) layer: LayerState,
    pub(crate) model: M,
    /// Serialized bytes, cached between `fmi2SerializedFMUstateSize` and
    /// `fmi2SerializeFMUstate` (the importer calls both on an unchanged snapshot).
    pub(crate) serialized: Option<Vec<u8>>,
}

/// The model-independent start of every [`Snapshot`].
#[repr(C)]
struct SnapshotHeader {
    tag: u64,
    model_type: TypeId,
}

impl SnapshotHeader {
    fn of<M: 'static>() -> Self {
        SnapshotHeader { tag: SNAPSHOT_TAG, model_type: TypeId::of::<M>() }
    }
}

/// Why a snapshot or a byte vector was refused.
#[derive(Debug, thiserror::Error)]
pub enum StateError {
    #[error("the pointer is not an FMU state of model `{0}` (wrong pointer, or already freed)")]
    NotASnapshot(&'static str),
    #[error("the bytes are not a serialized FMU state of this layer (bad magic prefix)")]
    BadMagic,
    #[error("serialized FMU state format {found} is not the supported format {SERIAL_FORMAT}")]
    BadFormat { found: u32 },
    #[error(
        "serialized FMU state of `{model}` has state layout {found}; this build reads layout {expected} \
         (the state was saved by another version of the FMU)"
    )]
    WrongLayout { model: &'static str, found: u32, expected: u32 },
    #[error("serialized FMU state belongs to model `{found}`, not `{expected}`")]
    WrongModel { found: String, expected: &'static str },
    #[error("serialized FMU state has GUID {found}, this FMU has {expected}")]
    WrongGuid { found: String, expected: String },
    #[error("serialized FMU state is unreadable: {0}")]
    Json(#[from] serde_json::Error),
}

#[derive(Serialize)]
struct EnvelopeOut<'a, M> {
    format: u32,
    model_identifier: &'a str,
    state_layout: u32,
    guid: &'a str,
    layer: &'a LayerState,
    model: &'a M,
}

/// The header alone, read first so that a mismatch gets a clear message rather than a
/// model parse error.
#[derive(Deserialize)]
struct Header {
    format: u32,
    model_identifier: String,
    /// Absent in states written before the field existed: layout 1.
    #[serde(default = "first_layout")]
    state_layout: u32,
    guid: String,
}

fn first_layout() -> u32 {
    1
}

#[derive(Deserialize)]
struct EnvelopeIn<M> {
    layer: LayerState,
    model: M,
}

impl<M: FmuModel> Snapshot<M> {
    pub(crate) fn capture(instance: &Instance<M>) -> Self {
        Snapshot {
            header: SnapshotHeader::of::<M>(),
            layer: instance.layer,
            model: instance.model.clone(),
            serialized: None,
        }
    }

    /// Overwrite an existing snapshot in place (`fmi2GetFMUstate` with `*FMUstate != NULL`),
    /// reusing the model's allocations through `clone_from`.
    pub(crate) fn recapture(&mut self, instance: &Instance<M>) {
        self.layer = instance.layer;
        self.model.clone_from(&instance.model);
        self.serialized = None;
    }

    /// Borrow the snapshot behind an importer's pointer, checking the tag and model type.
    ///
    /// # Safety
    /// `pointer` must be non-null and point to readable memory of at least a `Snapshot`
    /// header; in practice, a pointer this layer handed out and that was not freed.
    pub(crate) unsafe fn from_pointer<'a>(pointer: *mut std::ffi::c_void) -> Result<&'a mut Self, StateError> {
        // SAFETY: `Snapshot` is repr(C) and starts with a `SnapshotHeader` for every M.
        let header = unsafe { &*(pointer as *const SnapshotHeader) };
        if header.tag != SNAPSHOT_TAG || header.model_type != TypeId::of::<M>() {
            return Err(StateError::NotASnapshot(M::MODEL_IDENTIFIER));
        }
        // SAFETY: the tag and type say this is a live Snapshot<M>.
        Ok(unsafe { &mut *(pointer as *mut Self) })
    }

    /// Free a snapshot handed out earlier, clearing its tag first so that a second free of
    /// the same pointer is caught by [`Snapshot::from_pointer`] as long as the memory has
    /// not been reused.
    pub(crate) fn destroy(mut self: Box<Self>) {
        // Volatile: a plain store right before deallocation may be optimised away.
        // SAFETY: the field is valid and aligned; we own the box.
        unsafe { std::ptr::write_volatile(&mut self.header.tag, 0) };
        drop(self);
    }

    pub(crate) fn serialize(&mut self, guid: &str) -> Result<&[u8], StateError> {
        if self.serialized.is_none() {
            let mut bytes = SERIAL_MAGIC.to_vec();
            serde_json::to_writer(
                &mut bytes,
                &EnvelopeOut {
                    format: SERIAL_FORMAT,
                    model_identifier: M::MODEL_IDENTIFIER,
                    state_layout: M::STATE_LAYOUT,
                    guid,
                    layer: &self.layer,
                    model: &self.model,
                },
            )?;
            self.serialized = Some(bytes);
        }
        Ok(self.serialized.as_deref().unwrap_or_default())
    }

    pub(crate) fn deserialize(bytes: &[u8], guid: &str) -> Result<(LayerState, M), StateError> {
        let json = bytes.strip_prefix(SERIAL_MAGIC.as_slice()).ok_or(StateError::BadMagic)?;
        let header: Header = serde_json::from_slice(json)?;
        if header.format != SERIAL_FORMAT {
            return Err(StateError::BadFormat { found: header.format });
        }
        if header.model_identifier != M::MODEL_IDENTIFIER {
            return Err(StateError::WrongModel { found: header.model_identifier, expected: M::MODEL_IDENTIFIER });
        }
        if header.state_layout != M::STATE_LAYOUT {
            return Err(StateError::WrongLayout {
                model: M::MODEL_IDENTIFIER,
                found: header.state_layout,
                expected: M::STATE_LAYOUT,
            });
        }
        if header.guid != guid {
            return Err(StateError::WrongGuid { found: header.guid, expected: guid.to_string() });
        }
        let envelope: EnvelopeIn<M> = serde_json::from_slice(json)?;
        Ok((envelope.layer, envelope.model))
    }

    pub(crate) fn from_parts(layer: LayerState, model: M) -> Self {
        Snapshot { header: SnapshotHeader::of::<M>(), layer, model, serialized: None }
    }
}
