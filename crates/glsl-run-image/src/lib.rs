//! RGBA8 images: the pictures glsl-run renders, compares and saves.
//!
//! An [`Image`] is stored upright (row 0 is the top, as PNG stores it and as a person looks at
//! it). OpenGL addresses pixels from the bottom-left; [`Image::gl_pixel`] and
//! [`Image::from_bottom_up`] are the only places that translate between the two.

use std::path::Path;

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    /// RGBA8, row-major, top row first.
    pub data: Vec<u8>,
}

#[derive(Debug, thiserror::Error)]
pub enum ImageError {
    #[error("cannot read {path}: {source}")]
    Read { path: String, source: std::io::Error },
    #[error("{path} is not a PNG glsl-run can read: {why}")]
    Decode { path: String, why: String },
    #[error("cannot write {path}: {source}")]
    Write { path: String, source: std::io::Error },
    #[error("cannot encode {path}: {why}")]
    Encode { path: String, why: String },
}

impl Image {
    pub fn new(width: u32, height: u32, fill: [u8; 4]) -> Image {
        let n = width as usize * height as usize;
        Image { width, height, data: fill.iter().copied().cycle().take(n * 4).collect() }
    }

    /// An image from rows stored bottom-up (as `glReadPixels` and glsl-run's framebuffers give
    /// them): row 0 of `rows` is the bottom row.
    pub fn from_bottom_up(width: u32, height: u32, rows: &[u8]) -> Image {
        let stride = width as usize * 4;
        let mut data = Vec::with_capacity(stride * height as usize);
        for r in (0..height as usize).rev() {
            data.extend_from_slice(&rows[r * stride..(r + 1) * stride]);
        }
        Image { width, height, data }
    }

    /// The pixel at (x, y) with y counted from the top.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = (y as usize * self.width as usize + x as usize) * 4;
        [self.data[i], self.data[i + 1], self.data[i + 2], self.data[i + 3]]
    }

    /// The pixel at OpenGL window coordinates: (x, y) with y counted from the bottom.
    pub fn gl_pixel(&self, x: u32, y: u32) -> [u8; 4] {
        self.pixel(x, self.height - 1 - y)
    }

    pub fn set_pixel(&mut self, x: u32, y: u32, p: [u8; 4]) {
        let i = (y as usize * self.width as usize + x as usize) * 4;
        self.data[i..i + 4].copy_from_slice(&p);
    }

    pub fn read_png(path: &Path) -> Result<Image, ImageError> {
        let p = path.display().to_string();
        let file = std::fs::File::open(path).map_err(|e| ImageError::Read { path: p.clone(), source: e })?;
        let mut decoder = png::Decoder::new(std::io::BufReader::new(file));
        decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
        let mut reader = decoder.read_info().map_err(|e| ImageError::Decode { path: p.clone(), why: e.to_string() })?;
        let size = reader.output_buffer_size().ok_or_else(|| ImageError::Decode { path: p.clone(), why: "image too large".into() })?;
        let mut buf = vec![0; size];
        let info = reader.next_frame(&mut buf).map_err(|e| ImageError::Decode { path: p.clone(), why: e.to_string() })?;
        let (w, h) = (info.width, info.height);
        let px = w as usize * h as usize;
        let data = match info.color_type {
            png::ColorType::Rgba => buf[..px * 4].to_vec(),
            png::ColorType::Rgb => buf[..px * 3].chunks(3).flat_map(|c| [c[0], c[1], c[2], 255]).collect(),
            png::ColorType::Grayscale => buf[..px].iter().flat_map(|&g| [g, g, g, 255]).collect(),
            png::ColorType::GrayscaleAlpha => buf[..px * 2].chunks(2).flat_map(|c| [c[0], c[0], c[0], c[1]]).collect(),
            png::ColorType::Indexed => return Err(ImageError::Decode { path: p, why: "indexed colour was not expanded".into() }),
        };
        Ok(Image { width: w, height: h, data })
    }

    /// PNG bytes (RGBA8).
    pub fn encode_png(&self) -> Result<Vec<u8>, String> {
        let mut out = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut out, self.width, self.height);
            enc.set_color(png::ColorType::Rgba);
            enc.set_depth(png::BitDepth::Eight);
            let mut w = enc.write_header().map_err(|e| e.to_string())?;
            w.write_image_data(&self.data).map_err(|e| e.to_string())?;
        }
        Ok(out)
    }

    /// Writes a PNG atomically: a temporary file in the same folder, then a rename, so a
    /// failure leaves no half-written file.
    pub fn write_png(&self, path: &Path) -> Result<(), ImageError> {
        let p = path.display().to_string();
        let bytes = self.encode_png().map_err(|why| ImageError::Encode { path: p.clone(), why })?;
        write_atomic(path, &bytes).map_err(|e| ImageError::Write { path: p, source: e })
    }
}

/// Writes a file through a temporary sibling and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let r = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all().ok();
        std::fs::rename(&tmp, path)
    })();
    if r.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    r
}

/// How two images differ (channels in 8-bit steps).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Diff {
    /// Largest difference of any channel at any pixel.
    pub max: u8,
    /// Root mean square difference over all channels, in 8-bit steps.
    pub rmse: f64,
    /// Mean absolute difference over all channels, in 8-bit steps.
    pub mean: f64,
    /// Pixels where some channel differs by more than 1.
    pub pixels_over_1: usize,
    /// Largest per-pixel difference after taking, at each pixel, the minimum over its 3×3
    /// neighbourhood: a difference confined to a one-pixel-wide edge (rasterization rules)
    /// vanishes, a region that differs does not.
    pub max_neighbourhood: u8,
}

/// Compares two images of the same size (`None` if the sizes differ).
pub fn compare(a: &Image, b: &Image) -> Option<Diff> {
    if a.width != b.width || a.height != b.height {
        return None;
    }
    let (w, h) = (a.width as usize, a.height as usize);
    let mut per_pixel = vec![0u8; w * h];
    let mut sum_sq = 0f64;
    let mut sum = 0f64;
    let mut max = 0u8;
    let mut over = 0usize;
    for (i, (pa, pb)) in a.data.chunks_exact(4).zip(b.data.chunks_exact(4)).enumerate() {
        let mut m = 0u8;
        for c in 0..4 {
            let d = pa[c].abs_diff(pb[c]);
            m = m.max(d);
            sum += f64::from(d);
            sum_sq += f64::from(d) * f64::from(d);
        }
        per_pixel[i] = m;
        max = max.max(m);
        if m > 1 {
            over += 1;
        }
    }
    let mut max_nb = 0u8;
    for y in 0..h {
        for x in 0..w {
            let mut mn = u8::MAX;
            for dy in y.saturating_sub(1)..=(y + 1).min(h - 1) {
                for dx in x.saturating_sub(1)..=(x + 1).min(w - 1) {
                    mn = mn.min(per_pixel[dy * w + dx]);
                }
            }
            max_nb = max_nb.max(mn);
        }
    }
    let n = (w * h * 4).max(1) as f64;
    Some(Diff { max, rmse: (sum_sq / n).sqrt(), mean: sum / n, pixels_over_1: over, max_neighbourhood: max_nb })
}

/// A heat map of the difference: black where equal, through red to yellow and white as the
/// largest channel difference grows (full white at `scale` steps or more).
pub fn heat_map(a: &Image, b: &Image, scale: u8) -> Option<Image> {
    if a.width != b.width || a.height != b.height {
        return None;
    }
    let scale = f32::from(scale.max(1));
    let mut out = Image::new(a.width, a.height, [0, 0, 0, 255]);
    for (i, (pa, pb)) in a.data.chunks_exact(4).zip(b.data.chunks_exact(4)).enumerate() {
        let d = (0..4).map(|c| pa[c].abs_diff(pb[c])).max().unwrap_or(0);
        let t = (f32::from(d) / scale).min(1.0);
        let (r, g, bl) = if d == 0 { (0.0, 0.0, 0.0) } else { ((0.4 + 1.8 * t).min(1.0), (2.0 * t - 0.6).clamp(0.0, 1.0), (3.0 * t - 2.0).clamp(0.0, 1.0)) };
        out.data[i * 4..i * 4 + 3].copy_from_slice(&[(r * 255.0) as u8, (g * 255.0) as u8, (bl * 255.0) as u8]);
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bottom_up_flip_and_gl_pixel() {
        // Two rows bottom-up: bottom red, top blue.
        let rows = [255, 0, 0, 255, 0, 0, 255, 255];
        let img = Image::from_bottom_up(1, 2, &rows);
        assert_eq!(img.pixel(0, 0), [0, 0, 255, 255], "top row is blue");
        assert_eq!(img.gl_pixel(0, 0), [255, 0, 0, 255], "GL y=0 is the bottom");
    }

    #[test]
    fn neighbourhood_ignores_one_pixel_edges() {
        let a = Image::new(5, 5, [0, 0, 0, 255]);
        let mut b = a.clone();
        b.set_pixel(2, 2, [200, 0, 0, 255]);
        let d = compare(&a, &b).unwrap();
        assert_eq!((d.max, d.max_neighbourhood, d.pixels_over_1), (200, 0, 1));
        for y in 0..5 {
            for x in 0..5 {
                b.set_pixel(x, y, [10, 0, 0, 255]);
            }
        }
        assert_eq!(compare(&a, &b).unwrap().max_neighbourhood, 10);
    }

    #[test]
    fn png_round_trip() {
        let mut a = Image::new(3, 2, [1, 2, 3, 4]);
        a.set_pixel(2, 1, [9, 8, 7, 6]);
        let dir = std::env::temp_dir().join(format!("glsl-run-image-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("a.png");
        a.write_png(&p).unwrap();
        assert_eq!(Image::read_png(&p).unwrap(), a);
    }
}
