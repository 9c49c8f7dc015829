//! Typed column handles: a stage names the columns it reads by constants checked
//! against the contract when babble compiles, so a misspelt column or a wrong type is
//! a build error, never a panic mid-run.
//!
//! ```
//! use babble_schemas::goal_space::{GOALS, goals};
//! use babble_schemas::Table;
//! let t = Table::new(&GOALS, 0, vec![
//!     goals::GOAL.with(vec![7]), goals::I.with(vec![0]), goals::J.with(vec![1]), goals::K.with(vec![2]),
//!     goals::X.with(vec![0.1]), goals::Y.with(vec![0.2]), goals::Z.with(vec![0.3]),
//! ]).unwrap();
//! assert_eq!(t.get(goals::GOAL).unwrap(), &[7]);
//! assert_eq!(t.points(goals::X, goals::Y, goals::Z).unwrap(), vec![[0.1, 0.2, 0.3]]);
//! ```
//!
//! A handle whose name is not in its contract does not compile:
//!
//! ```compile_fail
//! use babble_schemas::goal_space::GOALS;
//! use babble_schemas::typed::{F64, col};
//! const TYPO: babble_schemas::typed::Col<F64> = col(&GOALS, "xx");
//! let _ = TYPO;
//! ```

use std::marker::PhantomData;

use crate::column::{ColumnType, TableSchema};
use crate::table::Values;

/// The Rust view of one column type.
pub trait Kind {
    const TYPE: ColumnType;
    type Out<'a>;
    /// What a stage writes into such a column (list columns: rows back to back).
    type Owned;
    fn view(values: &Values, width: usize) -> Option<Self::Out<'_>>;
    fn wrap(values: Self::Owned) -> Values;
}

/// One column of a table being built: made only through a typed handle
/// (`goals::X.with(values)`), so [`crate::Table::new`] cannot be handed a misspelt
/// column or values of another type.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    pub(crate) name: &'static str,
    pub(crate) values: Values,
}

/// Rows of a list column (postures, Jacobians, matrices): row `r` is a slice.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rows<'a> {
    flat: &'a [f64],
    len: usize,
}

impl<'a> Rows<'a> {
    pub fn row(&self, r: usize) -> &'a [f64] {
        &self.flat[r * self.len..(r + 1) * self.len]
    }

    /// Entries per row.
    pub fn width(&self) -> usize {
        self.len
    }

    pub fn count(&self) -> usize {
        self.flat.len().checked_div(self.len).unwrap_or(0)
    }

    pub fn is_empty(&self) -> bool {
        self.flat.is_empty()
    }

    /// Every row, in order.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = &'a [f64]> + 'a {
        self.flat.chunks_exact(self.len.max(1))
    }

    /// All rows back to back (row-major).
    pub fn flat(&self) -> &'a [f64] {
        self.flat
    }
}

macro_rules! scalar {
    ($marker:ident, $variant:ident, $ty:ty, $doc:literal) => {
        #[doc = $doc]
        pub struct $marker;
        impl Kind for $marker {
            const TYPE: ColumnType = ColumnType::$variant;
            type Out<'a> = &'a [$ty];
            type Owned = Vec<$ty>;
            fn view(values: &Values, _: usize) -> Option<Self::Out<'_>> {
                match values {
                    Values::$variant(v) => Some(v),
                    _ => None,
                }
            }
            fn wrap(values: Self::Owned) -> Values {
                Values::$variant(values)
            }
        }
    };
}

scalar!(F64, F64, f64, "A `Float64` column.");
scalar!(U32, U32, u32, "A `UInt32` column.");
scalar!(I64, I64, i64, "An `Int64` column.");
scalar!(U64, U64, u64, "A `UInt64` column.");
scalar!(Bool, Bool, bool, "A `Boolean` column.");
scalar!(Utf8, Utf8, String, "A `Utf8` column.");

macro_rules! list {
    ($marker:ident, $doc:literal) => {
        #[doc = $doc]
        pub struct $marker;
        impl Kind for $marker {
            const TYPE: ColumnType = ColumnType::$marker;
            type Out<'a> = Rows<'a>;
            type Owned = Vec<f64>;
            fn view(values: &Values, width: usize) -> Option<Self::Out<'_>> {
                match values {
                    Values::$marker(v) => Some(Rows { flat: v, len: Self::TYPE.list_len(width).unwrap_or(0) }),
                    _ => None,
                }
            }
            fn wrap(values: Self::Owned) -> Values {
                Values::$marker(values)
            }
        }
    };
}

list!(Posture, "A posture column: one pressure per muscle.");
list!(Jacobian, "A muscles × 3 matrix per row.");
list!(Matrix, "A muscles × muscles matrix per row.");

/// A column of a contract, with its Rust type.
pub struct Col<T> {
    pub table: &'static TableSchema,
    pub index: usize,
    kind: PhantomData<fn() -> T>,
}

impl<T> Clone for Col<T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T> Copy for Col<T> {}

impl<T> std::fmt::Debug for Col<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.table.id(), self.name())
    }
}

impl<T> Col<T> {
    pub fn name(&self) -> &'static str {
        self.table.columns[self.index].name
    }
}

impl<T: Kind> Col<T> {
    /// This column's values, for [`crate::Table::new`].
    pub fn with(self, values: T::Owned) -> Cell {
        Cell { name: self.name(), values: T::wrap(values) }
    }
}

/// The column `name` of `table` as a `T`. In a `const`, a name the contract lacks or a
/// type it does not have stops the build.
pub const fn col<T: Kind>(table: &'static TableSchema, name: &'static str) -> Col<T> {
    let mut i = 0;
    while i < table.columns.len() {
        if crate::summaries::same_name(table.columns[i].name, name) {
            assert!(table.columns[i].ty as u8 == T::TYPE as u8, "the contract gives this column another type");
            return Col { table, index: i, kind: PhantomData };
        }
        i += 1;
    }
    panic!("the contract has no column of this name")
}

/// The column `name` of `table` as a `T`, looked up at run time: for a column named
/// in a configuration, checked when the stage is built.
pub fn find<T: Kind>(table: &'static TableSchema, name: &str) -> Option<Col<T>> {
    let index = table.columns.iter().position(|c| c.name == name && c.ty == T::TYPE)?;
    Some(Col { table, index, kind: PhantomData })
}

/// Typed handles of a contract's columns, declared once beside the contract:
/// `columns!(GOALS => goals { GOAL: U32 = "goal", X: F64 = "x" });`
#[macro_export]
macro_rules! columns {
    ($schema:ident => $module:ident { $($handle:ident : $kind:ident = $name:literal),* $(,)? }) => {
        #[doc = concat!("Typed columns of [`", stringify!($schema), "`].")]
        pub mod $module {
            #[allow(unused_imports)]
            use $crate::typed::{Bool, Col, F64, I64, Jacobian, Matrix, Posture, U32, U64, Utf8, col};
            $(
                #[doc = concat!("Column `", $name, "`.")]
                pub const $handle: Col<$kind> = col(&super::$schema, $name);
            )*
        }
    };
}
