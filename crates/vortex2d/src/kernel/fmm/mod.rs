//! A fast multipole method for the Cauchy sum of [`super::direct`],
//!
//!   S(t) = sum_j g_j / (t - z_j)   (far field),
//!
//! in O(N) work for N sources and targets: an adaptive quadtree over the sources and one over the
//! targets (`tree.rs`), multipole and local expansions of p terms (`expansion.rs`), and a dual tree
//! traversal (Dehnen 2002; Yokota's exaFMM): a source cell B acts on a target cell A through an
//! M2L translation when
//!
//!   r_A + r_B < theta |c_A - c_B|   (r: the radius of the cell's points about its centre),
//!
//! else the larger cell is split, and two leaves that are too close interact directly (P2P) on
//! the SIMD direct kernel, with the caller's core radius. The truncation error of an accepted
//! pair falls like theta^p, so p = ceil(ln(tolerance) / ln(theta)) ([`FmmParams::order`]).
//!
//! Accepted far pairs use the point-vortex kernel. For the singular kernel and for the Rankine
//! core (exactly 1/d beyond delta; a pair is accepted only if all its points are farther apart
//! than delta) the FMM therefore approximates the direct sum to its tolerance. For a Krasny blob
//! with delta > 0 far pairs differ from the blob by delta^2 / (|d|^2 + delta^2): the FMM then is
//! an approximation of the blob sum of that size (measured in docs/vortex2d.md), and
//! [`super::Summation::Auto`] does not use it.
//!
//! ```
//! use vortex2d::kernel::clouds::{annulus_with_images, max_relative_error};
//! use vortex2d::kernel::direct::{self, Backend, Kernel};
//! use vortex2d::kernel::fmm::{self, FmmParams};
//!
//! let cloud = annulus_with_images(3000, 0.09, 1); // 3000 vortices and their images, R = 0.09 m
//! let (mut fast, mut exact) = (Vec::new(), Vec::new());
//! fmm::cauchy_sum(&cloud.sources, &cloud.targets, Kernel::SINGULAR, &FmmParams::default(), &mut fast);
//! direct::cauchy_sum(&cloud.sources, &cloud.targets, Kernel::SINGULAR, Backend::Auto, &mut exact);
//! assert!(max_relative_error(&fast, &exact) < 1e-6);
//! ```

pub(crate) mod expansion;
#[cfg(test)]
mod tests;
pub(crate) mod tree;

use num_complex::Complex64;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::direct::{self, Backend, Kernel, SourceSlices, Sources};
use crate::error::{Result, VortexError};
use expansion::Binomials;
use tree::Tree;

/// Tuning of the fast multipole method.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[non_exhaustive]
pub struct FmmParams {
    /// Target relative truncation error of an accepted far pair, in (0, 1).
    pub tolerance: f64,
    /// Opening ratio theta of the acceptance criterion, in (0, 1).
    pub theta: f64,
    /// Most points in a leaf cell.
    pub leaf_size: usize,
    /// The instruction set of the near-field direct sums.
    pub backend: Backend,
}

setters!(FmmParams {
    tolerance: f64 => with_tolerance,
    theta: f64 => with_theta,
    leaf_size: usize => with_leaf_size,
    backend: Backend => with_backend,
});

impl Default for FmmParams {
    fn default() -> Self {
        Self {
            tolerance: 1e-6,
            theta: 0.5,
            leaf_size: 64,
            backend: Backend::Auto,
        }
    }
}

impl FmmParams {
    /// The number p of expansion terms that meets the tolerance: ceil(ln(tol) / ln(theta)),
    /// at least 2 and at most 60.
    pub fn order(&self) -> usize {
        let p = (self.tolerance.ln() / self.theta.ln()).ceil();
        if p.is_finite() {
            (p as usize).clamp(2, 60)
        } else {
            60
        }
    }

    /// Check every field.
    ///
    /// # Errors
    /// [`VortexError::InvalidParameter`] naming the first bad field.
    pub fn validate(&self) -> Result<()> {
        for (name, value) in [("fmm.tolerance", self.tolerance), ("fmm.theta", self.theta)] {
            if !(value > 0.0 && value < 1.0) {
                return Err(VortexError::InvalidParameter {
                    name,
                    value,
                    requirement: "in (0, 1)",
                });
            }
        }
        if self.leaf_size == 0 {
            return Err(VortexError::InvalidParameter {
                name: "fmm.leaf_size",
                value: 0.0,
                requirement: ">= 1",
            });
        }
        Ok(())
    }
}

/// S(t) at each target by the FMM, into `out` (resized); near pairs with core radius squared
/// `kernel`. Parameters out of range are clamped (call [`FmmParams::validate`] to reject them);
/// non-finite positions fall back to the direct sum, which propagates them.
pub fn cauchy_sum(
    sources: &Sources,
    targets: &[Complex64],
    kernel: Kernel,
    params: &FmmParams,
    out: &mut Vec<Complex64>,
) {
    out.clear();
    out.resize(targets.len(), Complex64::new(0.0, 0.0));
    if sources.is_empty() || targets.is_empty() {
        return;
    }
    let positions: Vec<Complex64> = (0..sources.len()).map(|j| sources.position(j)).collect();
    let finite = |z: &Complex64| z.re.is_finite() && z.im.is_finite();
    if !positions.iter().all(finite) || !targets.iter().all(finite) {
        direct::cauchy_sum(sources, targets, kernel, params.backend, out);
        return;
    }
    let params = FmmParams {
        tolerance: params.tolerance.clamp(1e-15, 0.5),
        theta: params.theta.clamp(0.05, 0.95),
        leaf_size: params.leaf_size.max(1),
        backend: params.backend,
    };
    let (source_tree, target_tree) = rayon::join(
        || Tree::build(&positions, params.leaf_size),
        || Tree::build(targets, params.leaf_size),
    );
    let strengths: Vec<f64> = source_tree
        .order
        .iter()
        .map(|&j| sources.strength(j))
        .collect();
    let sorted = Evaluation::new(&source_tree, &strengths, &target_tree, kernel, &params).run();
    for (value, &i) in sorted.iter().zip(&target_tree.order) {
        out[i] = Complex64::new(value[0], value[1]);
    }
}

/// One evaluation: the two trees, the source multipoles, and the parameters.
struct Evaluation<'a> {
    sources: &'a Tree,
    strengths: &'a [f64],
    targets: &'a Tree,
    kernel: Kernel,
    params: &'a FmmParams,
    order: usize,
    binomials: Binomials,
}

/// Subtrees per thread when the work is split (load balance against repeated M2L).
const TASKS_PER_THREAD: usize = 16;

/// How many subtrees to split a tree into: one on one thread.
fn tasks() -> usize {
    let threads = rayon::current_num_threads();
    if threads > 1 {
        TASKS_PER_THREAD * threads
    } else {
        1
    }
}

impl<'a> Evaluation<'a> {
    fn new(
        sources: &'a Tree,
        strengths: &'a [f64],
        targets: &'a Tree,
        kernel: Kernel,
        params: &'a FmmParams,
    ) -> Self {
        let order = params.order();
        Self {
            sources,
            strengths,
            targets,
            kernel,
            params,
            order,
            binomials: Binomials::new(order),
        }
    }

    /// The values at the targets in tree order: the upward pass, then each target subtree of
    /// [`Tree::partition`] on its own (in parallel), traversed from the source root.
    fn run(&self) -> Vec<[f64; 2]> {
        let multipoles = self.upward();
        let roots = self.targets.partition(tasks());
        let parts: Vec<Vec<[f64; 2]>> = roots
            .par_iter()
            .map(|&root| self.subtree(root, &multipoles))
            .collect();
        let mut values = Vec::with_capacity(self.targets.x.len());
        for part in parts {
            values.extend(part);
        }
        values
    }

    /// P2M at the leaves, M2M up the tree: the subtrees of [`Tree::partition`] in parallel, then
    /// the cells above them (children come after their parent, so reverse order is bottom-up).
    fn upward(&self) -> Vec<Complex64> {
        let p = self.order;
        let cells = &self.sources.cells;
        let mut multipoles = vec![Complex64::new(0.0, 0.0); cells.len() * p];
        let roots = self.sources.partition(tasks());
        let mut pieces = Vec::with_capacity(roots.len());
        let mut rest = &mut multipoles[..];
        let mut consumed = 0;
        for &root in &roots {
            let end = cells[root].subtree_end;
            let (_, tail) = std::mem::take(&mut rest).split_at_mut((root - consumed) * p);
            let (piece, tail) = tail.split_at_mut((end - root) * p);
            pieces.push((root, piece));
            rest = tail;
            consumed = end;
        }
        pieces.into_par_iter().for_each(|(root, piece)| {
            for index in (root..cells[root].subtree_end).rev() {
                self.upward_cell(index, root, piece);
            }
        });
        let mut covered = vec![false; cells.len()];
        for &root in &roots {
            covered[root..cells[root].subtree_end].fill(true);
        }
        for index in (0..cells.len()).rev().filter(|&i| !covered[i]) {
            self.upward_cell(index, 0, &mut multipoles);
        }
        multipoles
    }

    /// The multipole of cell `index` into `multipoles`, which holds the cells from `base` on.
    fn upward_cell(&self, index: usize, base: usize, multipoles: &mut [Complex64]) {
        let p = self.order;
        let cells = &self.sources.cells;
        let cell = &cells[index];
        let (head, tail) = multipoles.split_at_mut((index - base + 1) * p);
        let own = &mut head[(index - base) * p..];
        if cell.is_leaf() {
            let range = cell.begin..cell.end;
            expansion::p2m(
                &self.sources.x[range.clone()],
                &self.sources.y[range.clone()],
                &self.strengths[range],
                cell.frame(),
                own,
            );
        } else {
            for &child in cell.children() {
                let offset = (child - index - 1) * p;
                expansion::m2m(
                    &tail[offset..offset + p],
                    cells[child].frame(),
                    cell.frame(),
                    &self.binomials,
                    own,
                );
            }
        }
    }

    /// The values at the targets of the subtree of `root`: the dual tree traversal from
    /// (`root`, source root) with M2L for accepted pairs and P2P for close leaves, then L2L down
    /// the subtree and L2P at its leaves.
    fn subtree(&self, root: usize, multipoles: &[Complex64]) -> Vec<[f64; 2]> {
        let p = self.order;
        let cells = &self.targets.cells;
        let top = &cells[root];
        let mut locals = vec![Complex64::new(0.0, 0.0); (top.subtree_end - root) * p];
        let mut values = vec![[0.0; 2]; top.end - top.begin];
        let mut work = vec![Complex64::new(0.0, 0.0); 2 * p];
        let theta2 = self.params.theta * self.params.theta;
        let exact = self.kernel.exact_beyond().unwrap_or(0.0);
        let mut stack = vec![(root, 0usize)];
        while let Some((a, b)) = stack.pop() {
            let target = &cells[a];
            let source = &self.sources.cells[b];
            let reach = target.radius + source.radius;
            let distance2 = (target.center - source.center).norm_sqr();
            // accepted: well separated, and every pair farther apart than the smoothed core
            if reach * reach < theta2 * distance2 && (reach + exact) * (reach + exact) <= distance2
            {
                let local = &mut locals[(a - root) * p..(a - root + 1) * p];
                expansion::m2l(
                    &multipoles[b * p..(b + 1) * p],
                    source.frame(),
                    target.frame(),
                    &self.binomials,
                    &mut work,
                    local,
                );
            } else if target.is_leaf() && source.is_leaf() {
                let s = SourceSlices {
                    x: &self.sources.x[source.begin..source.end],
                    y: &self.sources.y[source.begin..source.end],
                    g: &self.strengths[source.begin..source.end],
                };
                let range = target.begin..target.end;
                let out = &mut values[target.begin - top.begin..target.end - top.begin];
                direct::accumulate_serial(
                    s,
                    &self.targets.x[range.clone()],
                    &self.targets.y[range],
                    self.kernel,
                    self.params.backend,
                    out,
                );
            } else if source.is_leaf() || (!target.is_leaf() && target.radius >= source.radius) {
                stack.extend(target.children().iter().map(|&child| (child, b)));
            } else {
                stack.extend(source.children().iter().map(|&child| (a, child)));
            }
        }
        for index in root..top.subtree_end {
            let cell = &cells[index];
            let (head, tail) = locals.split_at_mut((index - root + 1) * p);
            let own = &head[(index - root) * p..];
            if cell.is_leaf() {
                for (slot, i) in values[cell.begin - top.begin..cell.end - top.begin]
                    .iter_mut()
                    .zip(cell.begin..cell.end)
                {
                    let v = expansion::l2p(
                        own,
                        cell.frame(),
                        Complex64::new(self.targets.x[i], self.targets.y[i]),
                    );
                    slot[0] += v.re;
                    slot[1] += v.im;
                }
            } else {
                for &child in cell.children() {
                    let offset = (child - index - 1) * p;
                    expansion::l2l(
                        own,
                        cell.frame(),
                        cells[child].frame(),
                        &self.binomials,
                        &mut tail[offset..offset + p],
                    );
                }
            }
        }
        values
    }
}
