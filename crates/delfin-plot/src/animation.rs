//! Picture sequences as one animated PNG (APNG): every frame kept whole, shown for a fixed
//! time, looping. Browsers and most image viewers play it; a viewer that does not shows the
//! first frame as an ordinary PNG.

use crate::PlotError;
use delfin_io::atomic_write;
use std::path::{Path, PathBuf};

/// Writes the PNG pictures `frames` (8-bit RGB or RGBA, all of one size), in order, as one
/// looping animated PNG at `out`, each frame shown for `frame_ms` milliseconds. Nothing is
/// written unless every frame reads.
pub fn animate(frames: &[PathBuf], out: &Path, frame_ms: u16) -> Result<(), PlotError> {
    if frames.is_empty() {
        return Err(PlotError::Input(
            "an animation needs at least one frame".into(),
        ));
    }
    let mut images = Vec::with_capacity(frames.len());
    for path in frames {
        images.push(read(path)?);
    }
    let first = &images[0];
    for (image, path) in images.iter().zip(frames).skip(1) {
        if (image.width, image.height, image.colour) != (first.width, first.height, first.colour) {
            return Err(PlotError::Input(format!(
                "{}: {} × {} {:?}, not the first frame's {} × {} {:?}",
                path.display(),
                image.width,
                image.height,
                image.colour,
                first.width,
                first.height,
                first.colour
            )));
        }
    }
    let encode = |e: png::EncodingError| PlotError::Encode(e.to_string());
    let mut bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut bytes, first.width, first.height);
        enc.set_color(first.colour);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Best);
        enc.set_animated(images.len() as u32, 0).map_err(encode)?;
        enc.set_frame_delay(frame_ms, 1000).map_err(encode)?;
        let mut writer = enc.write_header().map_err(encode)?;
        for image in &images {
            writer.write_image_data(&image.data).map_err(encode)?;
        }
        writer.finish().map_err(encode)?;
    }
    atomic_write(out, &bytes)?;
    Ok(())
}

/// One decoded frame.
struct Frame {
    width: u32,
    height: u32,
    colour: png::ColorType,
    data: Vec<u8>,
}

/// Reads an 8-bit RGB or RGBA PNG.
fn read(path: &Path) -> Result<Frame, PlotError> {
    let bad = |why: String| PlotError::Input(format!("{}: {why}", path.display()));
    let file = std::fs::File::open(path)?;
    let mut reader = png::Decoder::new(std::io::BufReader::new(file))
        .read_info()
        .map_err(|e| bad(e.to_string()))?;
    let mut data = vec![0; reader.output_buffer_size()];
    let info = reader
        .next_frame(&mut data)
        .map_err(|e| bad(e.to_string()))?;
    if info.bit_depth != png::BitDepth::Eight
        || !matches!(info.color_type, png::ColorType::Rgb | png::ColorType::Rgba)
    {
        return Err(bad(format!(
            "{:?} {:?}: only 8-bit RGB or RGBA frames are animated",
            info.color_type, info.bit_depth
        )));
    }
    data.truncate(info.buffer_size());
    Ok(Frame {
        width: info.width,
        height: info.height,
        colour: info.color_type,
        data,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write_frame(path: &Path, w: u32, h: u32, shade: u8) {
        let mut bytes = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut bytes, w, h);
            enc.set_color(png::ColorType::Rgb);
            enc.set_depth(png::BitDepth::Eight);
            let mut writer = enc.write_header().unwrap();
            let data: Vec<u8> = (0..w * h * 3)
                .map(|k| (k as u8).wrapping_add(shade))
                .collect();
            writer.write_image_data(&data).unwrap();
        }
        std::fs::write(path, bytes).unwrap();
    }

    #[test]
    fn the_animation_holds_every_frame_in_order_with_its_delay() {
        let tmp = tempfile::tempdir().unwrap();
        let frames: Vec<PathBuf> = (0..3)
            .map(|k| {
                let p = tmp.path().join(format!("f{k}.png"));
                write_frame(&p, 5, 4, 40 * k as u8);
                p
            })
            .collect();
        let out = tmp.path().join("movie.png");
        animate(&frames, &out, 200).unwrap();
        // read back with the decoder: the animation control, then each frame's pixels
        let file = std::fs::File::open(&out).unwrap();
        let mut reader = png::Decoder::new(std::io::BufReader::new(file))
            .read_info()
            .unwrap();
        let control = reader.info().animation_control().copied().expect("acTL");
        assert_eq!((control.num_frames, control.num_plays), (3, 0));
        for path in &frames {
            let mut data = vec![0; reader.output_buffer_size()];
            let info = reader.next_frame(&mut data).unwrap();
            data.truncate(info.buffer_size());
            let fc = reader.info().frame_control().copied().expect("fcTL");
            assert_eq!((fc.delay_num, fc.delay_den), (200, 1000));
            assert_eq!(data, read(path).unwrap().data, "{path:?}");
        }
    }

    #[test]
    fn frames_of_another_size_or_none_are_refused_and_nothing_is_written() {
        let tmp = tempfile::tempdir().unwrap();
        let (a, b) = (tmp.path().join("a.png"), tmp.path().join("b.png"));
        write_frame(&a, 5, 4, 0);
        write_frame(&b, 6, 4, 0);
        let out = tmp.path().join("movie.png");
        let e = animate(&[a.clone(), b.clone()], &out, 100).unwrap_err();
        assert!(e.to_string().contains("b.png"), "{e}");
        assert!(animate(&[], &out, 100).is_err());
        let missing = tmp.path().join("missing.png");
        assert!(animate(&[a, missing], &out, 100).is_err());
        assert!(!out.exists());
    }
}
