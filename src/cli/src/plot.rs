//! PNG line charts for the evaluation (plotters, bitmap backend). Text is
//! drawn with a TrueType font found on the system at run time (Debian's
//! fonts-dejavu-core); no font is shipped with the project.
use crate::error::{CliError, Result};

use plotters::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

const FONT: &str = "considerate-sans";

fn find_font() -> Option<PathBuf> {
    let roots = ["/usr/share/fonts", "/usr/local/share/fonts"];
    let preferred = ["DejaVuSans.ttf", "LiberationSans-Regular.ttf"];
    let mut any: Option<PathBuf> = None;
    let mut stack: Vec<PathBuf> = roots.iter().map(PathBuf::from).collect();
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else { continue };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if let Some(name) = p.file_name().and_then(|n| n.to_str()) {
                if preferred.contains(&name) {
                    return Some(p);
                }
                if any.is_none() && name.ends_with(".ttf") {
                    any = Some(p);
                }
            }
        }
    }
    any
}

fn ensure_font() -> Result<()> {
    static DONE: OnceLock<Result<()>> = OnceLock::new();
    DONE.get_or_init(|| {
        let path = find_font().ok_or(CliError::Output(
            "no TrueType font found for plot labels (install fonts-dejavu-core)".into(),
        ))?;
        let bytes = std::fs::read(&path).map_err(|e| CliError::file(path.display(), e))?;
        plotters::style::register_font(FONT, FontStyle::Normal, Box::leak(bytes.into_boxed_slice()))
            .map_err(|_| CliError::file(path.display(), "not a usable font"))
    })
    .clone()
}

pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
}

/// Draw `series` as lines with markers into a PNG at `path`.
pub fn line_chart(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<()> {
    ensure_font()?;
    let err = |e: &dyn std::fmt::Display| CliError::file(path.display(), e);
    let xs = series.iter().flat_map(|s| s.points.iter().map(|p| p.0));
    let ys = series.iter().flat_map(|s| s.points.iter().map(|p| p.1));
    let (x0, x1) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
    let y1 = ys.fold(0.0_f64, f64::max) * 1.08;
    let root = BitMapBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, (FONT, 24))
        .margin(16)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, 0.0..y1.max(1e-9))
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .draw()
        .map_err(|e| err(&e))?;
    for (k, s) in series.iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        chart
            .draw_series(LineSeries::new(s.points.iter().copied(), color.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label(s.name.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(3))
            });
        chart
            .draw_series(s.points.iter().map(|&p| Circle::new(p, 3, color.filled())))
            .map_err(|e| err(&e))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .label_font((FONT, 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// A home's map with its rooms tinted, the graph's edges and its named nodes, as a PNG
/// (cropped to the known part of the map).
pub fn home_picture(
    path: &Path,
    home: &considerate_map::propose::HomeMap,
    graph: &considerate_map::graph::Graph,
) -> Result<()> {
    ensure_font()?;
    let err = |e: &dyn std::fmt::Display| CliError::file(path.display(), e);
    let g = &home.grid;
    let (w, h) = (g.width as usize, g.height as usize);
    let known: Vec<usize> = (0..g.data.len()).filter(|&i| g.data[i] >= 0).collect();
    let xs = known.iter().map(|&i| i % w);
    let ys = known.iter().map(|&i| i / w);
    let pad = 10;
    let x0 = xs.clone().min().unwrap_or(0).saturating_sub(pad);
    let x1 = (xs.max().unwrap_or(w - 1) + pad).min(w - 1);
    let y0 = ys.clone().min().unwrap_or(0).saturating_sub(pad);
    let y1 = (ys.max().unwrap_or(h - 1) + pad).min(h - 1);
    let scale = (1000 / (x1 - x0 + 1).max(y1 - y0 + 1)).clamp(1, 6);
    let size = (((x1 - x0 + 1) * scale) as u32, ((y1 - y0 + 1) * scale) as u32);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&RGBColor(205, 205, 205)).map_err(|e| err(&e))?;
    let tints = [
        RGBColor(255, 214, 214),
        RGBColor(214, 235, 255),
        RGBColor(220, 255, 214),
        RGBColor(255, 244, 200),
        RGBColor(236, 214, 255),
        RGBColor(200, 250, 245),
        RGBColor(255, 225, 200),
        RGBColor(230, 230, 230),
    ];
    // map cell (x, y) -> pixel, rows flipped so north is up
    let px = |x: f64, y: f64| -> (i32, i32) {
        (((x - x0 as f64) * scale as f64) as i32, ((y1 as f64 + 1.0 - y) * scale as f64) as i32)
    };
    for y in y0..=y1 {
        for x in x0..=x1 {
            let i = y * w + x;
            let colour = match (g.data[i], home.rooms.room_at(i)) {
                (v, _) if v > 0 => BLACK,
                (0, Some(r)) => tints[r % tints.len()],
                (0, None) => WHITE,
                _ => continue,
            };
            let (a, b) = (px(x as f64, y as f64 + 1.0), px(x as f64 + 1.0, y as f64));
            root.draw(&Rectangle::new([a, b], colour.filled())).map_err(|e| err(&e))?;
        }
    }
    let to_px = |n: &considerate_map::graph::Node| {
        let (cx, cy) = g.world_to_cell(n.x.unwrap_or(0.0), n.y.unwrap_or(0.0)).unwrap_or((0, 0));
        px(cx as f64 + 0.5, cy as f64 + 0.5)
    };
    for e in &graph.edges {
        if let (Some(a), Some(b)) = (graph.node(e.from), graph.node(e.to)) {
            let line =
                PathElement::new(vec![to_px(a), to_px(b)], RGBColor(30, 90, 200).stroke_width(2));
            root.draw(&line).map_err(|e| err(&e))?;
        }
    }
    for n in &graph.nodes {
        let p = to_px(n);
        root.draw(&Circle::new(p, 6, RGBColor(200, 30, 30).filled())).map_err(|e| err(&e))?;
        let label =
            Text::new(n.name.clone(), (p.0 + 8, p.1 - 8), (FONT, 16).into_font().color(&BLACK));
        root.draw(&label).map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
