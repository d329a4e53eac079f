//! Cell-linked list for the neighbour search (cells of the kernel support), optionally
//! periodic along x. Neighbours are visited in a fixed order (row by row of the stencil, in
//! each row the fluid and then the walls, cell by cell, then by particle index), so every
//! per-particle sum is the same whatever the thread count.
//!
//! The grid keeps its own copy of the positions in cell order, the fluid's cells first and then
//! the walls', so a query scans contiguous memory: the cells along x of one row of the stencil
//! are adjacent in that order, which makes each row one run of candidates (3 runs in 2D, 9 in 3D,
//! instead of 9 or 27 cells), and the fluid-only query stops before the walls' block.
//!
//! The queries are `#[inline(always)]`: a pass's gather is compiled for the instruction set
//! its run chose (solver/instructions.rs) only as far as its calls are inlined into it.

use nalgebra::SVector;
use std::ops::Range;

/// Slots a scan filters at a time, on the stack. A run of the stencil's 3 cells holds about
/// 3 (2h/dx)^D candidates: 24 in 2D and 68 in 3D at h = 1.414 dx, 48 in 2D at 2 dx.
const SCAN_CHUNK: usize = 32;

#[derive(Clone, Debug)]
pub struct CellGrid<const D: usize> {
    origin: SVector<f64, D>,
    /// 1 / cell size: a query multiplies instead of dividing (a division per axis and query
    /// costs more than the rest of locating the cell).
    inv_cell_size: SVector<f64, D>,
    dims: [usize; D],
    n_cells: usize,
    /// Period along x when x is periodic.
    period_x: Option<f64>,
    support2: f64,
    /// Slot ranges by key: key c < n_cells holds the fluid of cell c, key n_cells + c its walls.
    key_start: Vec<u32>,
    /// Particle index of each slot.
    sorted: Vec<u32>,
    /// Position of each slot.
    sorted_position: Vec<SVector<f64, D>>,
    key_of: Vec<u32>,
}

/// Cells `first..=last` (linear indices, adjacent along x) and the x shift of their periodic
/// image.
#[derive(Clone, Copy, Debug)]
struct Run {
    first: usize,
    last: usize,
    shift: f64,
}

impl<const D: usize> CellGrid<D> {
    /// A grid over the box [lower, upper] with cells of at least `support`.
    pub fn new(lower: SVector<f64, D>, upper: SVector<f64, D>, support: f64, period_x: Option<f64>) -> Self {
        let mut dims = [1usize; D];
        // Cells a hair wider than the support, so that the rounding in locating a cell does not
        // put two particles within the support two cells apart.
        let cell = support * (1.0 + 1e-12);
        let mut cell_size = SVector::<f64, D>::repeat(cell);
        let mut origin = lower;
        for a in 0..D {
            if a == 0
                && let Some(period) = period_x
            {
                dims[a] = ((period / cell).floor() as usize).max(3);
                assert!(period >= 3.0 * support, "a periodic axis needs at least 3 kernel supports");
                cell_size[a] = period / dims[a] as f64;
                origin[a] = 0.0;
            } else {
                dims[a] = (((upper[a] - lower[a]) / cell).floor() as usize).max(1);
            }
        }
        Self {
            origin,
            inv_cell_size: cell_size.map(|s| 1.0 / s),
            dims,
            n_cells: dims.iter().product(),
            period_x,
            support2: support * support,
            key_start: Vec::new(),
            sorted: Vec::new(),
            sorted_position: Vec::new(),
            key_of: Vec::new(),
        }
    }

    #[inline(always)]
    fn cell_coords(&self, x: &SVector<f64, D>) -> [usize; D] {
        let mut c = [0usize; D];
        for a in 0..D {
            // Truncating the clamped quotient is its floor, without a call to libm's floor.
            let k = ((x[a] - self.origin[a]) * self.inv_cell_size[a]).max(0.0) as usize;
            c[a] = k.min(self.dims[a] - 1);
        }
        c
    }

    #[inline(always)]
    fn linear(&self, c: &[usize; D]) -> usize {
        let mut index = 0;
        for a in (0..D).rev() {
            index = index * self.dims[a] + c[a];
        }
        index
    }

    pub fn n_cells(&self) -> usize {
        self.n_cells
    }

    /// The cell that particle i was sorted into.
    pub fn cell_of(&self, i: usize) -> usize {
        self.key_of[i] as usize % self.n_cells
    }

    /// Whether a cell in the stencil around x is marked (`marked[c]` for cell c): every
    /// particle within the support of x lies in one.
    pub fn any_marked_in_reach(&self, x: &SVector<f64, D>, marked: &[bool]) -> bool {
        let mut any = false;
        self.for_each_run(
            x,
            #[inline(always)]
            |run, _| any = any || marked[run.first..=run.last].contains(&true),
        );
        any
    }

    /// Heap held by the grid [bytes].
    pub fn memory_bytes(&self) -> usize {
        4 * (self.key_start.capacity() + self.sorted.capacity() + self.key_of.capacity())
            + self.sorted_position.capacity() * std::mem::size_of::<SVector<f64, D>>()
    }

    /// Sorts the particles into cells (a stable counting sort; reuses its buffers). Particles
    /// from index `first_wall` on are walls, which `for_each_fluid_neighbour` skips.
    pub fn build(&mut self, positions: &[SVector<f64, D>], first_wall: usize) {
        let n_keys = 2 * self.n_cells;
        self.key_start.clear();
        self.key_start.resize(n_keys + 1, 0);
        self.key_of.clear();
        for (i, x) in positions.iter().enumerate() {
            let key = self.linear(&self.cell_coords(x)) + if i < first_wall { 0 } else { self.n_cells };
            self.key_of.push(key as u32);
            self.key_start[key + 1] += 1;
        }
        for k in 0..n_keys {
            self.key_start[k + 1] += self.key_start[k];
        }
        self.sorted.resize(positions.len(), 0);
        self.sorted_position.resize(positions.len(), SVector::zeros());
        // Each key's start serves as its insertion cursor and ends at the next key's start;
        // shifting by one key restores the starts.
        for (i, (&key, x)) in self.key_of.iter().zip(positions).enumerate() {
            let slot = &mut self.key_start[key as usize];
            self.sorted[*slot as usize] = i as u32;
            self.sorted_position[*slot as usize] = *x;
            *slot += 1;
        }
        self.key_start.copy_within(0..n_keys, 1);
        self.key_start[0] = 0;
    }

    /// Calls `visit(j, x_ij, r)` for every particle j within the support of the point x,
    /// x_ij = x - x_j taken to the nearest periodic image. The point itself is included when
    /// it is one of the particles (r = 0): callers skip j == i. `positions` are those the grid
    /// was built on; the search scans the grid's cell-ordered copy of them.
    #[inline(always)]
    pub fn for_each_neighbour(
        &self,
        positions: &[SVector<f64, D>],
        x: &SVector<f64, D>,
        visit: impl FnMut(usize, SVector<f64, D>, f64),
    ) {
        self.for_each_neighbour_among(positions, x, true, visit);
    }

    /// As `for_each_neighbour`, over the fluid particles only.
    #[inline(always)]
    pub fn for_each_fluid_neighbour(
        &self,
        positions: &[SVector<f64, D>],
        x: &SVector<f64, D>,
        visit: impl FnMut(usize, SVector<f64, D>, f64),
    ) {
        self.for_each_neighbour_among(positions, x, false, visit);
    }

    /// `for_each_neighbour` with `walls`, `for_each_fluid_neighbour` without.
    #[inline(always)]
    pub fn for_each_neighbour_among(
        &self,
        positions: &[SVector<f64, D>],
        x: &SVector<f64, D>,
        walls: bool,
        mut visit: impl FnMut(usize, SVector<f64, D>, f64),
    ) {
        debug_assert_eq!(positions.len(), self.sorted.len(), "the grid was built on other positions");
        self.for_each_run(
            x,
            #[inline(always)]
            |run, x| {
                self.scan(self.slots(run, 0), &x, &mut visit);
                if walls {
                    self.scan(self.slots(run, self.n_cells), &x, &mut visit);
                }
            },
        );
    }

    /// The slots of a run's cells in the block of keys from `block` on (fluid 0, walls n_cells).
    #[inline(always)]
    fn slots(&self, run: Run, block: usize) -> Range<usize> {
        self.key_start[block + run.first] as usize..self.key_start[block + run.last + 1] as usize
    }

    /// Visits the slots within the support of x (already moved to the slots' periodic image),
    /// in slot order. Per chunk of slots, the distances and the hits' packing run free of
    /// branches, and only the hits reach `visit`. A branch per candidate is mispredicted once the
    /// particles leave the lattice: 65 % of the stencil's candidates lie outside the support in
    /// 2D, 84 % in 3D, in no order a predictor learns. The hits keep their order and their bits.
    #[inline(always)]
    fn scan(&self, slots: Range<usize>, x: &SVector<f64, D>, visit: &mut impl FnMut(usize, SVector<f64, D>, f64)) {
        let mut start = slots.start;
        while start < slots.end {
            let end = slots.end.min(start + SCAN_CHUNK);
            let mut r2 = [0.0; SCAN_CHUNK];
            for (r2, x_j) in r2.iter_mut().zip(&self.sorted_position[start..end]) {
                *r2 = (x - x_j).norm_squared();
            }
            let mut hits = [0u32; SCAN_CHUNK];
            let mut n_hits = 0;
            for (k, &r2) in r2[..end - start].iter().enumerate() {
                hits[n_hits] = k as u32;
                n_hits += usize::from(r2 < self.support2);
            }
            for &k in &hits[..n_hits] {
                let slot = start + k as usize;
                let x_ij = x - self.sorted_position[slot];
                visit(self.sorted[slot] as usize, x_ij, r2[k as usize].sqrt());
            }
            start = end;
        }
    }

    /// Calls `f(run, x')` for the runs of cells around x, x' being x moved by the run's periodic
    /// shift. Along x the stencil's 3 cells merge into one run unless a periodic wrap or the
    /// grid's edge splits them.
    #[inline(always)]
    fn for_each_run(&self, x: &SVector<f64, D>, mut f: impl FnMut(Run, SVector<f64, D>)) {
        let centre = self.cell_coords(x);
        // Offsets along the axes after x; offset[0] is stepped inside.
        let mut offset = [-1i64; D];
        offset[0] = 0;
        loop {
            let mut run: Option<Run> = None;
            for dx in -1..=1 {
                offset[0] = dx;
                let Some((cell, shift)) = self.neighbour_cell(&centre, &offset) else { continue };
                match run {
                    Some(ref mut r) if r.last + 1 == cell && r.shift == shift => r.last = cell,
                    _ => {
                        if let Some(r) = run {
                            f(r, shifted(x, r.shift));
                        }
                        run = Some(Run { first: cell, last: cell, shift });
                    }
                }
            }
            if let Some(r) = run {
                f(r, shifted(x, r.shift));
            }
            let mut a = 1;
            while a < D {
                offset[a] += 1;
                if offset[a] <= 1 {
                    break;
                }
                offset[a] = -1;
                a += 1;
            }
            if a == D {
                return;
            }
        }
    }

    /// The cell at `centre + offset` and the x shift of its periodic image, if it exists.
    #[inline(always)]
    fn neighbour_cell(&self, centre: &[usize; D], offset: &[i64; D]) -> Option<(usize, f64)> {
        let mut c = [0usize; D];
        let mut shift = 0.0;
        for a in 0..D {
            let k = centre[a] as i64 + offset[a];
            let n = self.dims[a] as i64;
            c[a] = if a == 0
                && let Some(period) = self.period_x
            {
                // At least 3 cells along a periodic axis, so the 3 offsets are distinct cells.
                shift = if k < 0 {
                    -period
                } else if k >= n {
                    period
                } else {
                    0.0
                };
                k.rem_euclid(n) as usize
            } else if k < 0 || k >= n {
                return None;
            } else {
                k as usize
            };
        }
        Some((self.linear(&c), shift))
    }
}

/// x moved to the periodic image that makes x - x_j the nearest-image distance of particles
/// shifted by `shift` along x.
#[inline(always)]
fn shifted<const D: usize>(x: &SVector<f64, D>, shift: f64) -> SVector<f64, D> {
    let mut x = *x;
    x[0] -= shift;
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    fn brute_force(points: &[Vector2<f64>], x: &Vector2<f64>, support: f64, period: Option<f64>) -> Vec<usize> {
        let mut found: Vec<usize> = (0..points.len())
            .filter(|&j| {
                let mut d = x - points[j];
                if let Some(p) = period {
                    d[0] -= p * (d[0] / p).round();
                }
                d.norm() < support
            })
            .collect();
        found.sort();
        found
    }

    #[test]
    fn finds_exactly_the_particles_within_the_support() {
        let points: Vec<Vector2<f64>> =
            (0..400).map(|k| Vector2::new((k * 37 % 101) as f64 * 0.0099, (k * 53 % 97) as f64 * 0.0103)).collect();
        for period in [None, Some(1.0)] {
            let mut grid = CellGrid::new(Vector2::new(0.0, 0.0), Vector2::new(1.0, 1.0), 0.15, period);
            grid.build(&points, 300);
            for x in points.iter().step_by(7) {
                let mut found = Vec::new();
                grid.for_each_neighbour(&points, x, |j, _, _| found.push(j));
                found.sort();
                let expected = brute_force(&points, x, 0.15, period);
                assert_eq!(found, expected);
                let mut fluid = Vec::new();
                grid.for_each_fluid_neighbour(&points, x, |j, _, _| fluid.push(j));
                fluid.sort();
                assert_eq!(fluid, expected.into_iter().filter(|&j| j < 300).collect::<Vec<_>>());
            }
        }
    }
}
