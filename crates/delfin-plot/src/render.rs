//! Shared drawing machinery: embedded font, palette, supersampled PNG output.

use crate::{PlotError, HEIGHT, WIDTH};
use delfin_io::atomic_write;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::sync::OnceLock;

/// DejaVu Sans (Bitstream Vera licence, see `assets/DejaVu-LICENSE.txt`).
static FONT_BYTES: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");
/// The family name under which the embedded font is registered with plotters.
const FONT_NAME: &str = "delfin-dejavu-sans";

/// Supersampling factor: figures are drawn this many times larger, then
/// averaged down.
pub(super) const SS: u32 = 2;

/// The drawing area figures are drawn on (in supersampled pixels).
pub(super) type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;

/// Converts a size in output pixels to supersampled pixels.
pub(super) fn px(v: f64) -> i32 {
    (v * f64::from(SS)).round() as i32
}

/// The embedded font at `size` output pixels.
pub(super) fn font(size: f64) -> FontDesc<'static> {
    FontDesc::new(
        FontFamily::Name(FONT_NAME),
        size * f64::from(SS),
        FontStyle::Normal,
    )
}

/// Registers the embedded font with plotters (once per process).
fn ensure_font() -> Result<(), PlotError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        let styles = [
            FontStyle::Normal,
            FontStyle::Bold,
            FontStyle::Italic,
            FontStyle::Oblique,
        ];
        let mine = styles
            .iter()
            .all(|s| plotters::style::register_font(FONT_NAME, *s, FONT_BYTES).is_ok());
        // plotters' own default family, used by elements given no font.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT_BYTES);
        mine
    });
    if ok {
        Ok(())
    } else {
        Err(PlotError::Font)
    }
}

/// Tableau-10 colours: distinct, colour-blind friendly, print well.
const PALETTE: [(u8, u8, u8); 10] = [
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (214, 39, 40),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (127, 127, 127),
    (188, 189, 34),
    (23, 190, 207),
];

/// The `i`-th palette colour (cycling after 10).
pub(super) fn colour(i: usize) -> RGBColor {
    let (r, g, b) = PALETTE[i % PALETTE.len()];
    RGBColor(r, g, b)
}

/// Colour of axes, text and frames.
pub(super) const INK: RGBColor = RGBColor(40, 40, 40);

/// Draws a figure with `draw` on a supersampled canvas and writes it to `path`
/// as a `WIDTH` × `HEIGHT` PNG (atomically).
pub(super) fn render_png(
    path: &std::path::Path,
    draw: impl FnOnce(&Area) -> Result<(), PlotError>,
) -> Result<(), PlotError> {
    ensure_font()?;
    let (w, h) = (WIDTH * SS, HEIGHT * SS);
    let mut buf = vec![255u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        root.fill(&WHITE)?;
        draw(&root)?;
        root.present()?;
    }
    let small = downsample(&buf, w as usize, h as usize, SS as usize);
    let png = encode_png(&small, WIDTH, HEIGHT)?;
    atomic_write(path, &png)?;
    Ok(())
}

/// Box-filters an RGB image by `f` in both directions.
fn downsample(src: &[u8], w: usize, h: usize, f: usize) -> Vec<u8> {
    let (ow, oh) = (w / f, h / f);
    let mut out = vec![0u8; ow * oh * 3];
    let n = (f * f) as u32;
    for oy in 0..oh {
        for ox in 0..ow {
            let mut acc = [0u32; 3];
            for dy in 0..f {
                let row = (oy * f + dy) * w;
                for dx in 0..f {
                    let i = (row + ox * f + dx) * 3;
                    for c in 0..3 {
                        acc[c] += u32::from(src[i + c]);
                    }
                }
            }
            let o = (oy * ow + ox) * 3;
            for c in 0..3 {
                out[o + c] = ((acc[c] + n / 2) / n) as u8;
            }
        }
    }
    out
}

/// Encodes an 8-bit RGB image as PNG.
fn encode_png(rgb: &[u8], w: u32, h: u32) -> Result<Vec<u8>, PlotError> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Best);
        let mut writer = enc.write_header()?;
        writer.write_image_data(rgb)?;
        writer.finish()?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn downsample_averages_blocks() {
        // 2x2 image: black, white / white, black -> one mid-grey pixel.
        let src = [0, 0, 0, 255, 255, 255, 255, 255, 255, 0, 0, 0];
        assert_eq!(downsample(&src, 2, 2, 2), vec![128, 128, 128]);
    }

    #[test]
    fn font_registers() {
        ensure_font().unwrap();
        ensure_font().unwrap();
    }
}
