//! The expansions and the tree against exact values (the FMM's internals, tested from inside
//! the crate; the public `cauchy_sum` is tested in `tests/kernel.rs`).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use num_complex::Complex64;

use super::expansion::{self, Frame};
use crate::kernel::clouds;

#[test]
fn expansions_reproduce_the_far_field_of_a_cluster() {
    let cloud = clouds::uniform_square(50, 9);
    let order = 30;
    let binomials = expansion::Binomials::new(order);
    let parent = Frame {
        center: Complex64::new(0.5, 0.5),
        half: 0.5,
    };
    let xs: Vec<f64> = (0..50).map(|j| cloud.sources.position(j).re).collect();
    let ys: Vec<f64> = (0..50).map(|j| cloud.sources.position(j).im).collect();
    let gs: Vec<f64> = (0..50).map(|j| cloud.sources.strength(j)).collect();
    // the multipole of the points of one quadrant, directly about the parent centre and
    // assembled from the quadrant's own expansion
    let quadrant = Frame {
        center: Complex64::new(0.25, 0.75),
        half: 0.25,
    };
    let inside: Vec<usize> = (0..50).filter(|&j| xs[j] < 0.5 && ys[j] >= 0.5).collect();
    assert!(inside.len() > 5);
    let pick = |v: &[f64]| inside.iter().map(|&j| v[j]).collect::<Vec<f64>>();
    let (qx, qy, qg) = (pick(&xs), pick(&ys), pick(&gs));
    let mut direct_parent = vec![Complex64::new(0.0, 0.0); order];
    expansion::p2m(&qx, &qy, &qg, parent, &mut direct_parent);
    let mut child = vec![Complex64::new(0.0, 0.0); order];
    expansion::p2m(&qx, &qy, &qg, quadrant, &mut child);
    let mut shifted = vec![Complex64::new(0.0, 0.0); order];
    expansion::m2m(&child, quadrant, parent, &binomials, &mut shifted);
    for k in 0..order {
        assert!(
            (shifted[k] - direct_parent[k]).norm() < 1e-12 * (1.0 + direct_parent[k].norm()),
            "M2M term {k}"
        );
    }
    let mut m = vec![Complex64::new(0.0, 0.0); order];
    expansion::p2m(&xs, &ys, &gs, parent, &mut m);
    // local expansion about a far centre, shifted to a child, evaluated at points near it
    let far = Frame {
        center: Complex64::new(6.0, -3.0),
        half: 0.5,
    };
    let mut work = vec![Complex64::new(0.0, 0.0); 2 * order];
    let mut local = vec![Complex64::new(0.0, 0.0); order];
    expansion::m2l(&m, parent, far, &binomials, &mut work, &mut local);
    let near = Frame {
        center: far.center + Complex64::new(0.25, 0.25),
        half: 0.25,
    };
    let mut child_local = vec![Complex64::new(0.0, 0.0); order];
    expansion::l2l(&local, far, near, &binomials, &mut child_local);
    for t in [
        near.center,
        near.center + Complex64::new(0.2, -0.1),
        near.center - Complex64::new(0.1, 0.2),
    ] {
        let exact = crate::kernel::direct::reference_sum(
            &cloud.sources,
            t,
            crate::kernel::Kernel::SINGULAR,
        );
        let value = expansion::l2p(&child_local, near, t);
        assert!(
            (value - exact).norm() < 1e-12 * exact.norm().max(1.0),
            "{value} vs {exact}"
        );
    }
}

#[test]
fn the_tree_partition_covers_every_point_once() {
    let cloud = clouds::annulus_with_images(5000, 0.09, 4);
    let tree = super::tree::Tree::build(&cloud.targets, 16);
    for parts in [1, 2, 7, 64, 100_000] {
        let roots = tree.partition(parts);
        assert!(roots.windows(2).all(|w| w[0] < w[1]));
        // consecutive point ranges from 0 to N, and subtrees that do not overlap
        let mut next = 0;
        for pair in roots.windows(2) {
            assert!(tree.cells[pair[0]].subtree_end <= pair[1]);
        }
        for &root in &roots {
            assert_eq!(tree.cells[root].begin, next);
            next = tree.cells[root].end;
        }
        assert_eq!(next, 5000);
        assert!(roots.len() >= parts.min(2) || parts == 1);
    }
    assert_eq!(tree.partition(1), vec![0]);
}
