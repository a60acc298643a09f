//! A key (legend) drawn in its own strip outside the plotting area, so it never covers data:
//! entries side by side, wrapped onto further rows when they do not fit.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::drawing;
use super::markers::octagon;

/// How an entry's sample is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Swatch {
    /// A line of this colour and width, dashed or solid.
    Line {
        /// Its colour.
        colour: RGBColor,
        /// Its width, pixels.
        width: u32,
        /// Dashed.
        dashed: bool,
    },
    /// A filled patch (cells without a value).
    Patch(RGBColor),
    /// A filled dot (a named point).
    Dot(RGBColor),
}

/// One entry of a key.
#[derive(Clone, Debug)]
pub(super) struct Entry {
    /// The sample.
    pub swatch: Swatch,
    /// The text.
    pub label: String,
}

const FONT_SIZE: u32 = 13;
const ROW: u32 = 20;
const SAMPLE: i32 = 26;
const GAP: i32 = 22;

/// The width of `entry` in pixels (the text estimated at 0.6 em per character).
fn width(entry: &Entry) -> i32 {
    SAMPLE + 6 + (entry.label.chars().count() as f64 * 0.6 * f64::from(FONT_SIZE)) as i32
}

/// The entries laid out in rows of at most `available` pixels: the first entry of each row.
fn rows(entries: &[Entry], available: i32) -> Vec<usize> {
    let mut starts = Vec::new();
    let mut used = available;
    for (k, e) in entries.iter().enumerate() {
        let w = width(e);
        if used + GAP + w > available {
            starts.push(k);
            used = w;
        } else {
            used += GAP + w;
        }
    }
    starts
}

/// The height a key of `entries` needs in a strip `available` pixels wide.
pub(super) fn height(entries: &[Entry], available: u32) -> u32 {
    let n = rows(entries, available as i32).len() as u32;
    if n == 0 { 0 } else { n * ROW + 8 }
}

/// Draw `entries` in `area`, starting `left` pixels from its left edge.
pub(super) fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry],
    left: i32,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let available = area.dim_in_pixel().0 as i32 - left;
    let starts = rows(entries, available);
    let font = TextStyle::from(("sans-serif", FONT_SIZE).into_font())
        .pos(Pos::new(HPos::Left, VPos::Center));
    for (row, &start) in starts.iter().enumerate() {
        let end = starts.get(row + 1).copied().unwrap_or(entries.len());
        let y = 4 + ROW as i32 * row as i32 + ROW as i32 / 2;
        let mut x = left;
        for e in &entries[start..end] {
            match e.swatch {
                Swatch::Line {
                    colour,
                    width,
                    dashed,
                } => {
                    let style = colour.stroke_width(width);
                    if dashed {
                        for k in 0..3 {
                            let a = x + k * 10;
                            area.draw(&PathElement::new(vec![(a, y), (a + 6, y)], style))
                                .map_err(drawing)?;
                        }
                    } else {
                        area.draw(&PathElement::new(vec![(x, y), (x + SAMPLE, y)], style))
                            .map_err(drawing)?;
                    }
                }
                Swatch::Dot(colour) => {
                    let octagon = octagon((x + SAMPLE / 2, y), 5.0);
                    area.draw(&Polygon::new(octagon, colour.filled()))
                        .map_err(drawing)?;
                }
                Swatch::Patch(colour) => {
                    area.draw(&Rectangle::new(
                        [(x, y - 6), (x + SAMPLE, y + 6)],
                        colour.filled(),
                    ))
                    .map_err(drawing)?;
                }
            }
            area.draw(&Text::new(
                e.label.clone(),
                (x + SAMPLE + 6, y),
                font.clone(),
            ))
            .map_err(drawing)?;
            x += width(e) + GAP;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{Entry, Swatch, height, rows};
    use plotters::style::BLACK;

    fn entry(label: &str) -> Entry {
        Entry {
            swatch: Swatch::Line {
                colour: BLACK,
                width: 1,
                dashed: false,
            },
            label: label.to_owned(),
        }
    }

    #[test]
    fn entries_wrap_onto_rows_that_fit() {
        let entries: Vec<Entry> = (0..6)
            .map(|k| entry(&format!("entry number {k}")))
            .collect();
        // each entry is 26 + 6 + 14 * 7.8 = 141 pixels wide
        assert_eq!(rows(&entries, 2000), vec![0]);
        assert_eq!(rows(&entries, 400), vec![0, 2, 4]);
        assert_eq!(height(&entries, 400), 3 * 20 + 8);
        assert_eq!(height(&[], 400), 0);
    }
}
