//! Tables of stage `figures`.

use crate::column::{Column, ColumnType::*, TableSchema};

pub const FIGURES: TableSchema = TableSchema {
    name: "figures",
    kind: "figures",
    meaning: "The paper's figures regenerated from the run's tables, each as PNG and SVG beside this table.",
    columns: &[
        Column::new("figure", Utf8, "", "file stem, e.g. `fig03_error_curve`"),
        Column::new("paper", Utf8, "", "the paper figure it reproduces, e.g. `Fig. 3`"),
        Column::new("title", Utf8, "", "what it shows"),
        Column::new("png", Utf8, "", "PNG file name, in the stage directory"),
        Column::new("svg", Utf8, "", "SVG file name, in the stage directory"),
        Column::new("png_sha256", Utf8, "", "SHA-256 of the PNG (so a changed picture changes this table)"),
        Column::new("svg_sha256", Utf8, "", "SHA-256 of the SVG"),
    ],
};

// Typed column handles: what stages read tables through.
crate::columns!(FIGURES => figures {
    FIGURE: Utf8 = "figure",
    PAPER: Utf8 = "paper",
    TITLE: Utf8 = "title",
    PNG: Utf8 = "png",
    SVG: Utf8 = "svg",
    PNG_SHA256: Utf8 = "png_sha256",
    SVG_SHA256: Utf8 = "svg_sha256",
});
