//! The variable table: one row per FMI variable, with its metadata and an accessor into
//! the model. Both the C layer (get/set by value reference) and the model-description
//! writer read this one table.

/// FMI 2.0 `causality`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 `variability`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// `<DefaultExperiment>` attributes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// Where a value of type `T` lives inside the model `M`.
///
/// Most FMI variables are plain fields (an input, an output the model writes in its step, a
/// parameter): [`Access::Field`], made by [`field!`](crate::field), is read and written by the
/// layer directly at a fixed offset, with no call, which keeps `fmi2GetReal`/`fmi2SetReal` at
/// a few instructions per value. A value that needs code to be reached (computed on demand,
/// behind an `Option` or a `Vec`) is [`Access::Computed`]: a closure, which may capture.
pub enum Access<M, T> {
    Field(Field<M, T>),
    Computed(Box<dyn Fn(&mut M) -> &mut T + Send + Sync>),
}

impl<M, T> Access<M, T> {
    /// The value inside `model`.
    #[inline(always)]
    pub fn get_mut<'m>(&self, model: &'m mut M) -> &'m mut T {
        match self {
            Access::Field(field) => field.get_mut(model),
            Access::Computed(f) => f(model),
        }
    }
}

/// A field of type `T` stored inline in `M` (no pointer between them), by its byte offset.
/// Built only by [`field!`](crate::field), which takes the offset from `core::mem::offset_of!`
/// (struct fields only: the compiler refuses a path through an enum, a `Box` or a `Vec`),
/// checks array indices against the array's length, and takes a reference to the field for
/// its type (so the compiler also refuses an unaligned field of a `#[repr(packed)]` struct).
pub struct Field<M, T> {
    offset: usize,
    _types: std::marker::PhantomData<fn(&M) -> &T>,
}

impl<M, T> Clone for Field<M, T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<M, T> Copy for Field<M, T> {}

impl<M, T> Field<M, T> {
    /// The field at `offset`; `projection` only ties the types to the path it was taken from.
    ///
    /// # Safety
    /// `offset` must be where a `T` lies inside every `M`: the `offset_of!` of a struct-field
    /// path of type `T` (what [`field!`](crate::field) passes).
    #[doc(hidden)]
    pub const unsafe fn from_offset(offset: usize, _projection: fn(&M) -> &T) -> Self {
        Field { offset, _types: std::marker::PhantomData }
    }

    /// Element `index` of the array field at `offset`.
    ///
    /// # Safety
    /// `offset` must be where a `[T; N]` lies inside every `M` (see [`Field::from_offset`]).
    ///
    /// # Panics
    /// If `index >= N`, when the variable table is built (a programming error of the model).
    #[doc(hidden)]
    pub unsafe fn from_array_offset<const N: usize>(offset: usize, index: usize, _projection: fn(&M) -> &[T; N]) -> Self {
        assert!(index < N, "field!: index {index} out of bounds for an array of {N}");
        Field { offset: offset + index * std::mem::size_of::<T>(), _types: std::marker::PhantomData }
    }

    /// Byte offset inside `M`.
    pub fn offset(&self) -> usize {
        self.offset
    }

    /// The field inside `model`.
    #[inline(always)]
    pub fn get_mut<'m>(&self, model: &'m mut M) -> &'m mut T {
        // SAFETY: by construction (`field!`), a `T` lies at `offset` inside every `M`, properly
        // aligned (it is a field), and it is borrowed exactly as long as `model`.
        unsafe { &mut *(model as *mut M).cast::<u8>().add(self.offset).cast::<T>() }
    }

    /// The field inside `model`, read-only.
    #[inline(always)]
    pub fn get<'m>(&self, model: &'m M) -> &'m T {
        // SAFETY: as in `get_mut`.
        unsafe { &*(model as *const M).cast::<u8>().add(self.offset).cast::<T>() }
    }
}

/// A [`Field`] of a model: `field!(Model, a.b)` or an array element `field!(Model, a.b[i])`.
///
/// ```
/// struct Inner { torque: [f64; 6] }
/// struct Model { gain: f64, inner: Inner }
/// let gain = fmi_export::field!(Model, gain);
/// let hip = fmi_export::field!(Model, inner.torque[2]);
/// let mut m = Model { gain: 1.5, inner: Inner { torque: [0.0; 6] } };
/// *hip.get_mut(&mut m) = 4.0;
/// assert_eq!((*gain.get(&m), m.inner.torque[2]), (1.5, 4.0));
/// ```
#[macro_export]
macro_rules! field {
    ($model:ty, $($path:ident).+ [$index:expr]) => {{
        // Everything the caller wrote is evaluated outside the unsafe block.
        let offset = ::core::mem::offset_of!($model, $($path).+);
        let index: usize = $index;
        let projection: fn(&$model) -> &_ = |m| &m.$($path).+;
        // SAFETY: the offset of the array field the projection names (offset_of! accepts only
        // struct fields, so the array lies inline in the model).
        unsafe { $crate::variables::Field::from_array_offset(offset, index, projection) }
    }};
    ($model:ty, $($path:ident).+) => {{
        let offset = ::core::mem::offset_of!($model, $($path).+);
        let projection: fn(&$model) -> &_ = |m| &m.$($path).+;
        // SAFETY: the offset of the struct field the projection names.
        unsafe { $crate::variables::Field::from_offset(offset, projection) }
    }};
}

/// Reaches one value inside the model, by FMI base type.
pub enum Accessor<M> {
    Real(Access<M, f64>),
    Integer(Access<M, i32>),
    Boolean(Access<M, bool>),
}

/// One row of the variable table.
pub struct Variable<M> {
    pub name: String,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    /// `None`: the FMI default for this causality/variability combination.
    pub initial: Option<Initial>,
    pub unit: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For outputs: whether the value depends directly on the inputs at the same instant
    /// (written as `dependencies` in `<ModelStructure>`; false gives `dependencies=""`).
    pub direct_feedthrough: bool,
    pub accessor: Accessor<M>,
    /// Called by the layer right after it wrote a value to this variable (`fmi2Set*`,
    /// `fmi3Set*`, the native runner's set; not on a restored FMU state): lets a model note
    /// that a user gave the value, which a plain read of the field cannot tell from a default.
    pub on_set: Option<OnSet<M>>,
}

/// A variable's [`Variable::on_set`] hook.
pub type OnSet<M> = Box<dyn Fn(&mut M) + Send + Sync>;

impl<M> Variable<M> {
    fn with(name: impl Into<String>, causality: Causality, variability: Variability, accessor: Accessor<M>) -> Self {
        Variable {
            name: name.into(),
            description: String::new(),
            causality,
            variability,
            initial: None,
            unit: None,
            min: None,
            max: None,
            direct_feedthrough: false,
            accessor,
            on_set: None,
        }
    }

    /// A Real variable that is a plain field of the model ([`field!`](crate::field)): the
    /// layer reads and writes it directly, the fastest access.
    pub fn real_field(name: impl Into<String>, causality: Causality, variability: Variability, field: Field<M, f64>) -> Self {
        Self::with(name, causality, variability, Accessor::Real(Access::Field(field)))
    }

    /// A Real variable reached through the closure `field`.
    pub fn real(
        name: impl Into<String>,
        causality: Causality,
        variability: Variability,
        field: impl Fn(&mut M) -> &mut f64 + Send + Sync + 'static,
    ) -> Self {
        Self::with(name, causality, variability, Accessor::Real(Access::Computed(Box::new(field))))
    }

    /// An Integer variable reached through `field`.
    pub fn integer(
        name: impl Into<String>,
        causality: Causality,
        variability: Variability,
        field: impl Fn(&mut M) -> &mut i32 + Send + Sync + 'static,
    ) -> Self {
        Self::with(name, causality, variability, Accessor::Integer(Access::Computed(Box::new(field))))
    }

    /// A Boolean variable reached through `field`.
    pub fn boolean(
        name: impl Into<String>,
        causality: Causality,
        variability: Variability,
        field: impl Fn(&mut M) -> &mut bool + Send + Sync + 'static,
    ) -> Self {
        Self::with(name, causality, variability, Accessor::Boolean(Access::Computed(Box::new(field))))
    }

    pub fn description(mut self, text: impl Into<String>) -> Self {
        self.description = text.into();
        self
    }

    pub fn unit(mut self, unit: impl Into<String>) -> Self {
        self.unit = Some(unit.into());
        self
    }

    /// FMI `min` and `max` (checked by the layer on set).
    pub fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }

    pub fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }

    pub fn initial(mut self, initial: Initial) -> Self {
        self.initial = Some(initial);
        self
    }

    /// Run `hook` on the model after every write of this variable by the layer (see
    /// [`Variable::on_set`]); such a variable is written value by value, never in a block.
    pub fn on_set(mut self, hook: impl Fn(&mut M) + Send + Sync + 'static) -> Self {
        self.on_set = Some(Box::new(hook));
        self
    }

    /// Mark an output as depending directly on the inputs at the same instant.
    pub fn direct_feedthrough(mut self) -> Self {
        self.direct_feedthrough = true;
        self
    }
}

/// The FMI 2.0 base type of a variable (`<Real>`, `<Integer>`, `<Boolean>`); value references
/// are counted separately per base type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FmiType {
    Real,
    Integer,
    Boolean,
}

impl FmiType {
    /// The element name in `modelDescription.xml`.
    pub fn xml_name(self) -> &'static str {
        match self {
            FmiType::Real => "Real",
            FmiType::Integer => "Integer",
            FmiType::Boolean => "Boolean",
        }
    }
}

impl Causality {
    /// The attribute value in `modelDescription.xml`.
    pub fn xml_name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

impl Variability {
    /// The attribute value in `modelDescription.xml`.
    pub fn xml_name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

impl Initial {
    /// The attribute value in `modelDescription.xml`.
    pub fn xml_name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

impl<M> Variable<M> {
    /// The FMI base type, from the accessor.
    pub fn fmi_type(&self) -> FmiType {
        match self.accessor {
            Accessor::Real(_) => FmiType::Real,
            Accessor::Integer(_) => FmiType::Integer,
            Accessor::Boolean(_) => FmiType::Boolean,
        }
    }

    /// The `initial` in force: the explicit one, else the FMI 2.0 default for this
    /// causality/variability pair (FMI 2.0 section 2.2.7, table of `initial` defaults).
    /// `None` where the standard forbids `initial` (inputs, the independent variable).
    pub fn effective_initial(&self) -> Option<Initial> {
        match self.causality {
            Causality::Input | Causality::Independent => None,
            _ => Some(self.initial.unwrap_or(match (self.causality, self.variability) {
                (Causality::Parameter, _) => Initial::Exact,
                (_, Variability::Constant) => Initial::Exact,
                _ => Initial::Calculated,
            })),
        }
    }

    /// Whether the model description carries a `start` value for this variable (FMI 2.0:
    /// required for inputs and for `initial` exact or approx, forbidden for calculated).
    pub fn has_start(&self) -> bool {
        self.causality == Causality::Input
            || matches!(self.effective_initial(), Some(Initial::Exact | Initial::Approx))
    }
}

#[cfg(test)]
mod field_tests {
    struct Inner {
        torque: [f64; 6],
        flag: bool,
    }

    struct Model {
        count: i32,
        gain: f64,
        inner: Inner,
    }

    fn model() -> Model {
        Model { count: 3, gain: 1.5, inner: Inner { torque: [0.0; 6], flag: false } }
    }

    #[test]
    fn fields_read_and_write_the_named_value() {
        let mut m = model();
        let gain = crate::field!(Model, gain);
        let count = crate::field!(Model, count);
        let flag = crate::field!(Model, inner.flag);
        let torques: Vec<_> = (0..6).map(|j| crate::field!(Model, inner.torque[j])).collect();
        for (j, torque) in torques.iter().enumerate() {
            *torque.get_mut(&mut m) = j as f64 + 0.5;
        }
        *flag.get_mut(&mut m) = true;
        *count.get_mut(&mut m) += 1;
        assert_eq!(m.inner.torque, [0.5, 1.5, 2.5, 3.5, 4.5, 5.5]);
        assert_eq!((*gain.get(&m), m.count, m.inner.flag), (1.5, 4, true));
    }

    #[test]
    #[should_panic(expected = "out of bounds")]
    fn an_index_past_the_array_is_refused() {
        let _ = crate::field!(Model, inner.torque[6]);
    }
}
