//! Directional derivatives in the shell: which variables may be differentiated and
//! against what ([`DerivativeIndex`]), and the dense Jacobian a model can hand over in one
//! piece ([`Jacobian`], see [`super::Model::jacobian`]).
//!
//! A master linearising a model calls fmi2GetDirectionalDerivative once per known, all
//! at one point. With the Jacobian formed once per point, each of those calls is a
//! column lookup, and the cost of a full linearisation is one Jacobian, not one
//! derivative evaluation per column.

use std::ops::Range;

use nalgebra::{Dim, Matrix, RawStorage};

use super::variables::{Causality, Kind, Port, Variable};

/// No row or column: the variable cannot be an unknown (known) of a directional derivative.
const NONE: u32 = u32::MAX;

/// The unknowns (Real outputs, state derivatives among them) and the knowns (Real inputs
/// and continuous states) of the directional derivatives, each with its place in the
/// dense Jacobian, looked up by value reference in constant time.
#[derive(Debug, Clone, Default)]
pub struct DerivativeIndex {
    /// Value references of the rows, then of the columns, in value-reference order.
    pub unknowns: Vec<u32>,
    pub knowns: Vec<u32>,
    row: Vec<u32>,
    column: Vec<u32>,
}

impl DerivativeIndex {
    pub fn new(variables: &[Variable], states: &[u32]) -> Self {
        let real = |v: &Variable| matches!(v.kind, Kind::Real { .. });
        let mut index =
            Self { row: vec![NONE; variables.len()], column: vec![NONE; variables.len()], ..Self::default() };
        for (vr, v) in (0u32..).zip(variables) {
            if real(v) && v.causality == Causality::Output {
                index.row[vr as usize] = index.unknowns.len() as u32;
                index.unknowns.push(vr);
            }
            if real(v) && (v.causality == Causality::Input || states.contains(&vr)) {
                index.column[vr as usize] = index.knowns.len() as u32;
                index.knowns.push(vr);
            }
        }
        index
    }

    /// The row of an unknown, if `vr` is one.
    #[inline]
    pub fn row(&self, vr: u32) -> Option<usize> {
        self.row.get(vr as usize).filter(|&&r| r != NONE).map(|&r| r as usize)
    }

    /// The column of a known, if `vr` is one.
    #[inline]
    pub fn column(&self, vr: u32) -> Option<usize> {
        self.column.get(vr as usize).filter(|&&c| c != NONE).map(|&c| c as usize)
    }

    /// Entries of the dense Jacobian.
    pub fn len(&self) -> usize {
        self.unknowns.len() * self.knowns.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// ∂(unknowns)/∂(knowns) at one point, column-major (a column per known), as a model
/// writes it in [`super::Model::jacobian`]: block by block, in terms of its ports.
pub struct Jacobian<'a> {
    index: &'a DerivativeIndex,
    data: &'a mut [f64],
}

impl<'a> Jacobian<'a> {
    /// Over `data` of [`DerivativeIndex::len`] entries.
    pub fn new(index: &'a DerivativeIndex, data: &'a mut [f64]) -> Self {
        assert_eq!(data.len(), index.len(), "the Jacobian store must have one entry per unknown and known");
        Self { index, data }
    }

    /// ∂output/∂known = `block`, for an output port and a known port (an input or the
    /// continuous states) whose lengths are the block's rows and columns.
    pub fn set<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(
        &mut self,
        output: impl Port,
        known: impl Port,
        block: &Matrix<f64, R, C, S>,
    ) {
        let rows = span(|vr| self.index.row(vr), output.vrs(), "Real outputs");
        let columns = span(|vr| self.index.column(vr), known.vrs(), "Real inputs or continuous states");
        assert_eq!(
            (rows.len(), columns.len()),
            block.shape(),
            "a Jacobian block must match its output and known ports"
        );
        let n = self.index.unknowns.len();
        for (j, column) in columns.enumerate() {
            let start = column * n + rows.start;
            let target = &mut self.data[start..start + rows.len()];
            for (entry, &value) in target.iter_mut().zip(block.column(j).iter()) {
                *entry = value;
            }
        }
    }
}

/// The rows (or the columns) of a port's block: ports are contiguous in value references,
/// and so in rows and columns. A port that is not all on `what` is a bug in the model.
fn span(place: impl Fn(u32) -> Option<usize>, vrs: Range<u32>, what: &str) -> Range<usize> {
    match place(vrs.start).map(|first| first..first + vrs.len()) {
        Some(range) if place(vrs.end - 1) == Some(range.end - 1) => range,
        _ => panic!("a Jacobian block must lie on {what}"),
    }
}
