//! The CSV files of the whole-cable figures.

use stay_cable_plot::CsvSchema;

/// The strip figure: per field cable (`cable`), mode (`mode`, its number) and free-stream speed,
/// Lambda_n of the strip model (the largest eigenvalue the mode leads, Re(lambda) / omega_x,n) and
/// the section model's Lambda for that mode (empty where its rivulet has no equilibrium), with the
/// share of the span that carries a rivulet in the strip model.
pub const STRIP_LAMBDA: CsvSchema = CsvSchema {
    file: "strip_lambda.csv",
    columns: &[
        "cable",
        "mode",
        "U_mps",
        "strip_Lambda",
        "section_Lambda",
        "strip_wet_fraction",
    ],
};
