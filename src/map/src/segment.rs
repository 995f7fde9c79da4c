//! Room segmentation of a map's free space by iterated erosion (after the morphological
//! segmentation compared by Bormann et al., ICRA 2016): the free space is eroded a little
//! more at each step; a door of width w closes at about w/2, so the rooms behind it come
//! apart. Each part is followed down the steps: one that comes apart into two or more parts
//! of at least a room's minimum area and depth (they do not erode away within another
//! 0.1 m: a corridor eroded to a thread breaks anywhere) is looked at part by part; one that shrinks away
//! without coming apart is a room, grown back from where it was just after its last split
//! (no maximum room size: an open plan is one room). Free-standing furniture is seen through
//! (the passage between a table and a wall is no doorway). Every other free cell joins the
//! room it is nearest to along the free space; walls and furniture are then split between
//! the rooms beside them, so a room's outline covers its furniture, up to the middle of its
//! walls.
use crate::distance::distance_field;
use crate::grid::{neighbours8, OccupancyGrid};
use std::collections::VecDeque;

/// Segmentation parameters (the `considerate graph` options of the same names).
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentParams {
    /// a part smaller than this (m²) is not a room on its own (a niche, the space behind a
    /// chair): coming apart from one is no split
    pub min_room_area: f64,
    /// nor is coming apart into parts that erode away within this much more (metres): a
    /// corridor eroded to a thread breaks anywhere, rooms behind a door stay wide
    pub min_prominence: f64,
    /// erosion radii: from, step, to (metres)
    pub radius_from: f64,
    pub radius_step: f64,
    pub radius_to: f64,
    /// walls and furniture up to this far (metres) from a room's floor belong to the room
    pub wall_share: f64,
}

impl Default for SegmentParams {
    fn default() -> Self {
        SegmentParams {
            min_room_area: 1.0,
            min_prominence: 0.1,
            radius_from: 0.2,
            radius_step: 0.05,
            radius_to: 2.0,
            wall_share: 0.3,
        }
    }
}

/// Room labels per cell: -1 for no room, else 0..rooms.
#[derive(Debug, Clone, PartialEq)]
pub struct Segmentation {
    pub width: usize,
    pub height: usize,
    pub labels: Vec<i32>,
    pub rooms: usize,
    /// the floor of each room (free cells and the free-standing furniture on them), sorted
    pub floor: Vec<Vec<usize>>,
}

const NONE: i32 = -1;

fn neighbours4(w: usize, h: usize, i: usize) -> impl Iterator<Item = usize> {
    let (x, y) = (i % w, i / w);
    let mut out = [usize::MAX; 4];
    if x > 0 {
        out[0] = i - 1;
    }
    if x + 1 < w {
        out[1] = i + 1;
    }
    if y > 0 {
        out[2] = i - w;
    }
    if y + 1 < h {
        out[3] = i + w;
    }
    out.into_iter().filter(|&j| j != usize::MAX)
}

/// 8-connected components of the `mask` cells.
fn components(mask: &[bool], w: usize, h: usize) -> Vec<Vec<usize>> {
    let mut seen = vec![false; mask.len()];
    let mut out = vec![];
    for s in 0..mask.len() {
        if !mask[s] || seen[s] {
            continue;
        }
        seen[s] = true;
        let mut part = vec![];
        let mut queue = VecDeque::from([s]);
        while let Some(i) = queue.pop_front() {
            part.push(i);
            for j in neighbours8(w, h, i) {
                if mask[j] && !seen[j] {
                    seen[j] = true;
                    queue.push_back(j);
                }
            }
        }
        out.push(part);
    }
    out
}

/// The cells of `allowed` within `radius` (metres, along 8-connected steps) of `part`;
/// `dist` is scratch space of the grid's size, all infinite, and is left so.
fn grow(
    part: &[usize],
    allowed: &[bool],
    dist: &mut [f64],
    w: usize,
    h: usize,
    res: f64,
    radius: f64,
) -> Vec<usize> {
    let mut touched: Vec<usize> = part.to_vec();
    let mut queue: VecDeque<usize> = part.iter().copied().collect();
    for &i in part {
        dist[i] = 0.0;
    }
    // breadth-first with octile steps: close enough to Euclidean for growing back a part
    while let Some(i) = queue.pop_front() {
        let d = dist[i];
        for j in neighbours8(w, h, i) {
            let diagonal = j % w != i % w && j / w != i / w;
            let nd = d + if diagonal { std::f64::consts::SQRT_2 } else { 1.0 } * res;
            if allowed[j] && nd <= radius + 1e-9 && nd < dist[j] {
                if dist[j].is_infinite() {
                    touched.push(j);
                }
                dist[j] = nd;
                queue.push_back(j);
            }
        }
    }
    for &i in &touched {
        dist[i] = f64::INFINITY;
    }
    touched.sort_unstable();
    touched
}

/// Obstacles standing free in a room (a table, a bed away from the walls): occupied parts
/// other than the largest (the walls, which are joined up in a home), no longer than
/// `ISLAND_MAX_SIDE`, no thinner than `ISLAND_MIN_SIDE` and solid (a loose piece of wall
/// between two doors is thinner, or not solid), and specks smaller than that. The passages around them are not doorways, so the segmentation sees
/// through them.
const ISLAND_MAX_SIDE: f64 = 2.5;
const ISLAND_MIN_SIDE: f64 = 0.3;

/// Gaps up to this wide (metres) between occupied cells do not separate them: a wall mapped
/// by SLAM is a dotted line.
const WALL_GAP: f64 = 0.2;

fn islands(grid: &OccupancyGrid) -> Vec<bool> {
    let (w, h) = (grid.width as usize, grid.height as usize);
    let occupied: Vec<bool> = grid.data.iter().map(|&v| v > 0).collect();
    // parts of the occupied cells joined across small gaps, each holding only occupied cells
    let near_occupied = distance_field(&occupied, w, h, grid.resolution);
    let joined: Vec<bool> = near_occupied.iter().map(|&d| (d as f64) <= WALL_GAP / 2.0).collect();
    let parts: Vec<Vec<usize>> = components(&joined, w, h)
        .into_iter()
        .map(|p| p.into_iter().filter(|&i| occupied[i]).collect::<Vec<usize>>())
        .filter(|p| !p.is_empty())
        .collect();
    let largest = parts.iter().map(Vec::len).max().unwrap_or(0);
    let mut out = vec![false; occupied.len()];
    let mut main_seen = false;
    let close = (WALL_GAP / 2.0 / grid.resolution).ceil() as usize;
    for part in &parts {
        if part.len() == largest && !main_seen {
            main_seen = true;
            continue;
        }
        let (xs, ys): (Vec<usize>, Vec<usize>) = part.iter().map(|&i| (i % w, i / w)).unzip();
        let side = |v: &[usize]| {
            (v.iter().max().unwrap() - v.iter().min().unwrap() + 1) as f64 * grid.resolution
        };
        let (a, b) = (side(&xs), side(&ys));
        // specks (a chair's leg, noise) are no walls either
        let speck = a.max(b) < ISLAND_MIN_SIDE;

        if a.max(b) <= ISLAND_MAX_SIDE
            && (speck || (a.min(b) >= ISLAND_MIN_SIDE && solid(part, w, close)))
        {
            for &i in part {
                out[i] = true;
            }
        }
    }
    out
}

/// A part is solid when it and what it encloses fill at least half of its bounding box: a
/// table (drawn solid, or mapped as its outline around unseen space) is, a free-standing
/// cross of walls between doorways is not.
fn solid(part: &[usize], w: usize, close: usize) -> bool {
    let (x0, x1) = (
        part.iter().map(|&i| i % w).min().unwrap_or(0),
        part.iter().map(|&i| i % w).max().unwrap_or(0),
    );
    let (y0, y1) = (
        part.iter().map(|&i| i / w).min().unwrap_or(0),
        part.iter().map(|&i| i / w).max().unwrap_or(0),
    );
    // a local grid a little larger all round, flooded from its edge around the part
    // gaps in a mapped outline (as wide as WALL_GAP) are closed first: `close` cells all round
    let g = close;
    let m = g + 2;
    let (lw, lh) = (x1 - x0 + 1 + 2 * m, y1 - y0 + 1 + 2 * m);
    let mut wall = vec![false; lw * lh];
    for &i in part {
        let (x, y) = (i % w - x0 + m, i / w - y0 + m);
        for dy in 0..=2 * g {
            for dx in 0..=2 * g {
                wall[(y + dy - g) * lw + (x + dx - g)] = true;
            }
        }
    }
    let mut outside = vec![false; lw * lh];
    let mut queue = VecDeque::from([0usize]);
    outside[0] = true;
    while let Some(i) = queue.pop_front() {
        for j in neighbours4(lw, lh, i) {
            if !wall[j] && !outside[j] {
                outside[j] = true;
                queue.push_back(j);
            }
        }
    }
    let filled = outside.iter().filter(|&&o| !o).count();
    filled * 2 >= (x1 - x0 + 1) * (y1 - y0 + 1)
}

/// Where the segmentation may go: free cells, free-standing obstacles, and unknown pockets
/// that touch neither a wall nor the map's border (the unseen inside of a table, gaps
/// between laser beams).
fn passable(grid: &OccupancyGrid) -> Vec<bool> {
    let (w, h) = (grid.width as usize, grid.height as usize);
    let island = islands(grid);
    let mut out: Vec<bool> = (0..grid.data.len()).map(|i| grid.data[i] == 0 || island[i]).collect();
    let unknown: Vec<bool> = grid.data.iter().map(|&v| v < 0).collect();
    let mut seen = vec![false; unknown.len()];
    for s in 0..unknown.len() {
        if !unknown[s] || seen[s] {
            continue;
        }
        seen[s] = true;
        let mut pocket = vec![];
        let mut enclosed = true;
        let mut queue = VecDeque::from([s]);
        while let Some(i) = queue.pop_front() {
            pocket.push(i);
            let (x, y) = (i % w, i / w);
            if x == 0 || y == 0 || x + 1 == w || y + 1 == h {
                enclosed = false;
            }
            for j in neighbours4(w, h, i) {
                if unknown[j] {
                    if !seen[j] {
                        seen[j] = true;
                        queue.push_back(j);
                    }
                } else if grid.data[j] > 0 && !island[j] {
                    enclosed = false;
                }
            }
        }
        if enclosed {
            for i in pocket {
                out[i] = true;
            }
        }
    }
    out
}

/// The passable cells connected to `seed` (metres, map frame), or of the largest passable
/// part when the seed is not on one.
fn reachable_floor(grid: &OccupancyGrid, seed: Option<(f64, f64)>) -> Vec<bool> {
    let (w, h) = (grid.width as usize, grid.height as usize);
    let free = passable(grid);
    let parts = components(&free, w, h);
    let seed_cell = seed
        .and_then(|(x, y)| grid.world_to_cell(x, y))
        .map(|(x, y)| grid.index(x, y))
        .filter(|&i| free[i]);
    let chosen = match seed_cell {
        Some(s) => parts.iter().find(|p| p.contains(&s)),
        None => parts.iter().max_by_key(|p| p.len()),
    };
    let mut out = vec![false; free.len()];
    for &i in chosen.into_iter().flatten() {
        out[i] = true;
    }
    out
}

/// Segment the free space reachable from `seed` (the robot's start; None: the largest free
/// part) into rooms.
pub fn segment(grid: &OccupancyGrid, seed: Option<(f64, f64)>, p: &SegmentParams) -> Segmentation {
    let (w, h, res) = (grid.width as usize, grid.height as usize, grid.resolution);
    let floor = reachable_floor(grid, seed);
    let not_floor: Vec<bool> = floor.iter().map(|&f| !f).collect();
    let clearance = distance_field(&not_floor, w, h, res);
    let mut scratch = vec![f64::INFINITY; floor.len()];
    let mut mask = vec![false; floor.len()];
    let steps = ((p.radius_to - p.radius_from) / p.radius_step).floor().max(0.0) as usize;
    let radius = |k: usize| p.radius_from + k as f64 * p.radius_step;

    // Follow each part down the erosion steps: a part that comes apart into two or more
    // parts of a room's size and depth is not a room, its parts are looked at in turn; a
    // part that shrinks away without coming apart is a room, as it was after its last split.
    let mut rooms_found: Vec<Vec<usize>> = vec![];
    let mut work: Vec<(Vec<usize>, usize)> = vec![];
    let all: Vec<usize> = (0..floor.len()).filter(|&i| floor[i]).collect();
    let significant = |cells: &[usize], k: usize, mask: &mut Vec<bool>, scratch: &mut Vec<f64>| {
        let r = radius(k);
        sub_components(cells, |i| clearance[i] as f64 > r, mask, w, h)
            .into_iter()
            .filter(|part| {
                let peak = part.iter().map(|&i| clearance[i] as f64).fold(0.0, f64::max);
                let area = grow(part, &floor, scratch, w, h, res, r + res).len() as f64 * res * res;
                peak - r >= p.min_prominence && area >= p.min_room_area
            })
            .collect::<Vec<_>>()
    };
    for part in significant(&all, 0, &mut mask, &mut scratch) {
        work.push((part, 0));
    }
    while let Some((start, k0)) = work.pop() {
        let (mut current, mut k) = (start.clone(), k0);
        loop {
            let kids = if k == steps {
                vec![]
            } else {
                significant(&current, k + 1, &mut mask, &mut scratch)
            };
            match kids.len() {
                0 => {
                    rooms_found.push(start);
                    break;
                }
                1 => {
                    current = kids.into_iter().next().unwrap_or_default();
                    k += 1;
                }
                _ => {
                    work.extend(kids.into_iter().map(|kid| (kid, k + 1)));
                    break;
                }
            }
        }
    }
    // the rooms' seeds flood the floor from the most open cells down (a priority flood of
    // the clearance): each room fills itself before it spills through a doorway
    let mut labels = vec![NONE; floor.len()];
    let mut rooms = 0usize;
    rooms_found.sort();
    let mut heap = std::collections::BinaryHeap::new();
    for part in &rooms_found {
        for &i in part {
            labels[i] = rooms as i32;
            heap.push(((clearance[i] as f64 * 1e4) as i64, std::cmp::Reverse(i)));
        }
        rooms += 1;
    }
    while let Some((_, std::cmp::Reverse(i))) = heap.pop() {
        for j in neighbours4(w, h, i) {
            if floor[j] && labels[j] == NONE {
                labels[j] = labels[i];
                heap.push(((clearance[j] as f64 * 1e4) as i64, std::cmp::Reverse(j)));
            }
        }
    }
    // floor cut off from every seed (none when the erosion found no room): the nearest room
    flood(&mut labels, &floor, w, h, f64::INFINITY, res);
    let mut floors = vec![vec![]; rooms];
    for (i, &l) in labels.iter().enumerate() {
        if l >= 0 {
            floors[l as usize].push(i);
        }
    }
    let solid: Vec<bool> = grid.data.iter().map(|&v| v > 0).collect();
    flood(&mut labels, &solid, w, h, p.wall_share, res);
    fill_holes(&mut labels, w, h);
    Segmentation { width: w, height: h, labels, rooms, floor: floors }
}

/// 8-connected components of the `cells` that `keep`; `mask` is scratch space of the grid's
/// size, all false, and is left so.
fn sub_components(
    cells: &[usize],
    keep: impl Fn(usize) -> bool,
    mask: &mut [bool],
    w: usize,
    h: usize,
) -> Vec<Vec<usize>> {
    let kept: Vec<usize> = cells.iter().copied().filter(|&i| keep(i)).collect();
    for &i in &kept {
        mask[i] = true;
    }
    let mut out = vec![];
    for &s in &kept {
        if !mask[s] {
            continue;
        }
        mask[s] = false;
        let mut part = vec![];
        let mut queue = VecDeque::from([s]);
        while let Some(i) = queue.pop_front() {
            part.push(i);
            for j in neighbours8(w, h, i) {
                if mask[j] {
                    mask[j] = false;
                    queue.push_back(j);
                }
            }
        }
        part.sort_unstable();
        out.push(part);
    }
    out
}

/// Breadth-first: unlabelled `allowed` cells take the label of the labelled cell they are
/// reached from, up to `reach` metres.
fn flood(labels: &mut [i32], allowed: &[bool], w: usize, h: usize, reach: f64, res: f64) {
    let mut queue: VecDeque<(usize, f64)> =
        (0..labels.len()).filter(|&i| labels[i] != NONE).map(|i| (i, 0.0)).collect();
    while let Some((i, d)) = queue.pop_front() {
        for j in neighbours4(w, h, i) {
            if labels[j] == NONE && allowed[j] && d + res <= reach + 1e-9 {
                labels[j] = labels[i];
                queue.push_back((j, d + res));
            }
        }
    }
}

/// Unlabelled pockets enclosed by labelled cells (the unseen inside of furniture) join the
/// room around them.
fn fill_holes(labels: &mut [i32], w: usize, h: usize) {
    // unlabelled cells connected to the border are outside
    let mut outside = vec![false; labels.len()];
    let mut queue = VecDeque::new();
    for i in 0..labels.len() {
        let (x, y) = (i % w, i / w);
        if (x == 0 || y == 0 || x + 1 == w || y + 1 == h) && labels[i] == NONE {
            outside[i] = true;
            queue.push_back(i);
        }
    }
    while let Some(i) = queue.pop_front() {
        for j in neighbours4(w, h, i) {
            if labels[j] == NONE && !outside[j] {
                outside[j] = true;
                queue.push_back(j);
            }
        }
    }
    let enclosed: Vec<bool> = (0..labels.len()).map(|i| labels[i] == NONE && !outside[i]).collect();
    flood(labels, &enclosed, w, h, f64::INFINITY, 1.0);
}

impl Segmentation {
    /// The room at a cell index, if any.
    pub fn room_at(&self, i: usize) -> Option<usize> {
        (self.labels[i] >= 0).then_some(self.labels[i] as usize)
    }

    /// Pairs of rooms whose floors touch (a doorway or an opening between them), each with
    /// the cells on the boundary (doorway cells of the first room).
    pub fn adjacent(&self) -> Vec<(usize, usize, Vec<usize>)> {
        let mut pairs: std::collections::BTreeMap<(usize, usize), Vec<usize>> = Default::default();
        for (a, floor) in self.floor.iter().enumerate() {
            for &i in floor {
                for j in neighbours4(self.width, self.height, i) {
                    if let Some(b) = self.room_at(j) {
                        if b != a && self.floor[b].binary_search(&j).is_ok() {
                            let key = (a.min(b), a.max(b));
                            if a < b {
                                pairs.entry(key).or_default().push(i);
                            } else {
                                pairs.entry(key).or_default();
                            }
                        }
                    }
                }
            }
        }
        pairs.into_iter().map(|((a, b), cells)| (a, b, cells)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::canvas::Canvas;

    /// two 4 m x 3 m rooms side by side with a 0.9 m door, and a 1.2 m corridor along them
    fn two_rooms_and_a_corridor() -> OccupancyGrid {
        let mut c = Canvas::new(8.2, 4.6, 0.05, 0.2);
        c.wall(0.0, 0.0, 8.2, 4.6);
        c.open(0.1, 0.1, 8.1, 4.5);
        c.wall(4.05, 0.1, 4.15, 3.2); // between the rooms
        c.open(4.05, 1.0, 4.15, 1.9); // their door
        c.wall(0.1, 3.2, 8.1, 3.3); // the corridor's wall
        c.open(1.0, 3.2, 1.9, 3.3); // door: left room -> corridor
        c.open(6.0, 3.2, 6.9, 3.3); // door: right room -> corridor
        c.wall(1.5, 1.0, 2.5, 1.6); // a table
        let yaml = c.map_yaml("test", "t.pgm");
        c.grid(&yaml, "t.yaml").unwrap()
    }

    #[test]
    fn doors_separate_rooms_and_walls_are_shared() {
        let g = two_rooms_and_a_corridor();
        let s = segment(&g, Some((1.0, 0.6)), &SegmentParams::default());
        assert_eq!(s.rooms, 3, "{:?}", s.floor.iter().map(Vec::len).collect::<Vec<_>>());
        let at = |x: f64, y: f64| {
            let (cx, cy) = g.world_to_cell(x, y).unwrap();
            s.room_at(g.index(cx, cy))
        };
        let (left, right, corridor) = (at(1.0, 0.6), at(6.0, 2.0), at(4.0, 3.9));
        assert!(left.is_some() && right.is_some() && corridor.is_some());
        assert!(left != right && left != corridor && right != corridor);
        // the table belongs to the room around it, the wall between the rooms is split
        assert_eq!(at(2.0, 1.3), left);
        assert_eq!(at(4.07, 2.5), left);
        assert_eq!(at(4.13, 2.5), right);
        // the doorways make the adjacency: both rooms touch the corridor and each other
        let pairs: Vec<(usize, usize)> = s.adjacent().into_iter().map(|(a, b, _)| (a, b)).collect();
        assert_eq!(pairs.len(), 3, "{pairs:?}");
    }

    #[test]
    fn every_floor_cell_gets_a_room_whatever_the_erosion_reaches() {
        let g = two_rooms_and_a_corridor();
        let p = SegmentParams { radius_to: 0.3, ..SegmentParams::default() };
        let s = segment(&g, Some((1.0, 0.6)), &p);
        assert!(s.rooms >= 1);
        // every floor cell reachable from the seed has a room
        for (i, &v) in g.data.iter().enumerate() {
            if v == 0 {
                assert!(s.room_at(i).is_some());
            }
        }
    }
}
