//! The registry's own checks: every plot reads columns its file has, ids and files are unique.

use super::*;

#[test]
fn every_plot_reads_columns_its_file_has_and_ids_are_unique() {
    for (k, f) in FIGURES.iter().enumerate() {
        assert!(
            FIGURES[k + 1..].iter().all(|g| g.id != f.id),
            "{} twice",
            f.id
        );
        for (plot, (csv, mut columns, overlay)) in
            f.plots.iter().flat_map(|p| p.parts().iter().zip(p.reads()))
        {
            assert!(
                !matches!(plot, Spec::Panels { .. }),
                "fig {}: a panel figure inside a panel figure",
                f.id
            );
            if let Spec::Lines { rows_where, .. } = plot {
                columns.extend(rows_where.iter().map(|(c, _)| *c));
            }
            assert!(
                f.csv.contains(&csv),
                "fig {}: plot of {} not in its files",
                f.id,
                csv.file
            );
            for c in columns {
                assert!(
                    csv.columns.contains(&c),
                    "fig {}: {} has no column {c}",
                    f.id,
                    csv.file
                );
            }
            if let Some((o, columns)) = overlay {
                for c in columns {
                    assert!(
                        o.columns.contains(c),
                        "fig {}: {} has no column {c}",
                        f.id,
                        o.file
                    );
                }
            }
        }
    }
}

#[test]
fn no_two_figures_write_the_same_file() {
    let mut files: Vec<&str> = FIGURES
        .iter()
        .flat_map(|f| f.csv.iter().map(|c| c.file))
        .collect();
    let n = files.len();
    files.sort_unstable();
    files.dedup();
    assert_eq!(files.len(), n);
}
