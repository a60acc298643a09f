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
/// The strip figure: per field cable and mode unstable with the whole span wet, at the speed of
/// its largest Lambda_n there, the shortest wet stretch (`placement`: from the lower anchorage,
/// centred, from the upper anchorage) that makes the mode unstable, to one strip (empty where
/// no stretch short of the whole span does), and Lambda_n with it.
pub const STRIP_WET_LENGTH: CsvSchema = CsvSchema {
    file: "strip_wet_length.csv",
    columns: &[
        "cable",
        "mode",
        "placement",
        "U_mps",
        "critical_wet_length_m",
        "critical_wet_fraction",
        "stability_index",
    ],
};
