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

/// Reaches one value inside the model. Closures may capture (e.g. an index into an array
/// of parameters), hence boxed.
pub enum Accessor<M> {
    Real(Box<dyn Fn(&mut M) -> &mut f64 + Send + Sync>),
    Integer(Box<dyn Fn(&mut M) -> &mut i32 + Send + Sync>),
    Boolean(Box<dyn Fn(&mut M) -> &mut bool + Send + Sync>),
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
}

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
        }
    }

    /// A Real variable reached through `field`.
    pub fn real(
        name: impl Into<String>,
        causality: Causality,
        variability: Variability,
        field: impl Fn(&mut M) -> &mut f64 + Send + Sync + 'static,
    ) -> Self {
        Self::with(name, causality, variability, Accessor::Real(Box::new(field)))
    }

    /// An Integer variable reached through `field`.
    pub fn integer(
        name: impl Into<String>,
        causality: Causality,
        variability: Variability,
        field: impl Fn(&mut M) -> &mut i32 + Send + Sync + 'static,
    ) -> Self {
        Self::with(name, causality, variability, Accessor::Integer(Box::new(field)))
    }

    /// A Boolean variable reached through `field`.
    pub fn boolean(
        name: impl Into<String>,
        causality: Causality,
        variability: Variability,
        field: impl Fn(&mut M) -> &mut bool + Send + Sync + 'static,
    ) -> Self {
        Self::with(name, causality, variability, Accessor::Boolean(Box::new(field)))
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
