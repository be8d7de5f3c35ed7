//! Contact sheets: rendered frames tiled into one PNG (frames × clips), for looking at motion.

use super::RenderError;
use tiny_skia::{Pixmap, PixmapPaint, Transform};

/// Tile `cells` row-major into a grid `columns` wide; cells may differ in size (each grid slot
/// takes the largest). A 4 px white gutter separates them.
pub fn tile(cells: &[Pixmap], columns: usize) -> Result<Pixmap, RenderError> {
    const GUTTER: u32 = 4;
    let columns = columns.max(1);
    let rows = cells.len().div_ceil(columns).max(1);
    let cw = cells.iter().map(Pixmap::width).max().unwrap_or(1);
    let ch = cells.iter().map(Pixmap::height).max().unwrap_or(1);
    let width = columns as u32 * (cw + GUTTER) + GUTTER;
    let height = rows as u32 * (ch + GUTTER) + GUTTER;
    let mut sheet = Pixmap::new(width, height).ok_or(RenderError::Size { width, height })?;
    sheet.fill(tiny_skia::Color::WHITE);
    for (i, c) in cells.iter().enumerate() {
        let x = GUTTER + (i % columns) as u32 * (cw + GUTTER);
        let y = GUTTER + (i / columns) as u32 * (ch + GUTTER);
        sheet.draw_pixmap(
            x as i32,
            y as i32,
            c.as_ref(),
            &PixmapPaint::default(),
            Transform::identity(),
            None,
        );
    }
    Ok(sheet)
}

/// PNG bytes of a tiled sheet.
pub fn tile_png(cells: &[Pixmap], columns: usize) -> Result<Vec<u8>, RenderError> {
    tile(cells, columns)?
        .encode_png()
        .map_err(|e| RenderError::Encode(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiles_into_a_grid() {
        let a = Pixmap::new(10, 6).unwrap();
        let b = Pixmap::new(8, 8).unwrap();
        let s = tile(&[a.clone(), b, a], 2).unwrap();
        assert_eq!((s.width(), s.height()), (2 * 14 + 4, 2 * 12 + 4));
    }
}
