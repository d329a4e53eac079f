//! Cell-linked list for the neighbour search (cells of the kernel support), optionally
//! periodic along x. Neighbours are visited in a fixed order (cell by cell, then by particle
//! index), so every per-particle sum is the same whatever the thread count.

use nalgebra::SVector;

#[derive(Clone, Debug)]
pub struct CellGrid<const D: usize> {
    origin: SVector<f64, D>,
    cell_size: SVector<f64, D>,
    dims: [usize; D],
    /// Period along x when x is periodic.
    period_x: Option<f64>,
    support2: f64,
    cell_start: Vec<u32>,
    /// Where each cell's particles at or above `first_wall` begin: within a cell the sort
    /// keeps index order, so the fluid (low indices) comes first.
    cell_walls: Vec<u32>,
    sorted: Vec<u32>,
    cell_of: Vec<u32>,
}

impl<const D: usize> CellGrid<D> {
    /// A grid over the box [lower, upper] with cells of at least `support`.
    pub fn new(lower: SVector<f64, D>, upper: SVector<f64, D>, support: f64, period_x: Option<f64>) -> Self {
        let mut dims = [1usize; D];
        let mut cell_size = SVector::<f64, D>::repeat(support);
        let mut origin = lower;
        for a in 0..D {
            if a == 0 && let Some(period) = period_x {
                dims[a] = ((period / support).floor() as usize).max(3);
                assert!(period >= 3.0 * support, "a periodic axis needs at least 3 kernel supports");
                cell_size[a] = period / dims[a] as f64;
                origin[a] = 0.0;
            } else {
                dims[a] = (((upper[a] - lower[a]) / support).floor() as usize).max(1);
            }
        }
        Self { origin, cell_size, dims, period_x, support2: support * support, cell_start: Vec::new(), cell_walls: Vec::new(), sorted: Vec::new(), cell_of: Vec::new() }
    }

    fn cell_coords(&self, x: &SVector<f64, D>) -> [usize; D] {
        let mut c = [0usize; D];
        for a in 0..D {
            let k = ((x[a] - self.origin[a]) / self.cell_size[a]).floor();
            c[a] = (k.max(0.0) as usize).min(self.dims[a] - 1);
        }
        c
    }

    fn linear(&self, c: &[usize; D]) -> usize {
        let mut index = 0;
        for a in (0..D).rev() {
            index = index * self.dims[a] + c[a];
        }
        index
    }

    /// Heap held by the grid [bytes].
    pub fn memory_bytes(&self) -> usize {
        4 * (self.cell_start.capacity() + self.cell_walls.capacity() + self.sorted.capacity() + self.cell_of.capacity())
    }

    /// Sorts the particles into cells (a stable counting sort; reuses its buffers). Particles
    /// from index `first_wall` on are walls, which `for_each_fluid_neighbour` skips.
    pub fn build(&mut self, positions: &[SVector<f64, D>], first_wall: usize) {
        let n_cells: usize = self.dims.iter().product();
        self.cell_start.clear();
        self.cell_start.resize(n_cells + 1, 0);
        self.cell_of.clear();
        for x in positions {
            let cell = self.linear(&self.cell_coords(x)) as u32;
            self.cell_of.push(cell);
            self.cell_start[cell as usize + 1] += 1;
        }
        for c in 0..n_cells {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        self.sorted.clear();
        self.sorted.resize(positions.len(), 0);
        let mut next: Vec<u32> = self.cell_start[..n_cells].to_vec();
        self.cell_walls.clear();
        self.cell_walls.extend_from_slice(&self.cell_start[..n_cells]);
        for (i, &cell) in self.cell_of.iter().enumerate() {
            self.sorted[next[cell as usize] as usize] = i as u32;
            next[cell as usize] += 1;
            if i < first_wall {
                self.cell_walls[cell as usize] += 1;
            }
        }
    }

    /// Calls `visit(j, x_ij, r)` for every particle j within the support of the point x,
    /// x_ij = x - x_j taken to the nearest periodic image. The point itself is included when
    /// it is one of the particles (r = 0): callers skip j == i.
    #[inline]
    pub fn for_each_neighbour(&self, positions: &[SVector<f64, D>], x: &SVector<f64, D>, visit: impl FnMut(usize, SVector<f64, D>, f64)) {
        self.visit_cells(positions, x, &self.cell_start[1..], visit);
    }

    /// As `for_each_neighbour`, over the fluid particles only.
    #[inline]
    pub fn for_each_fluid_neighbour(&self, positions: &[SVector<f64, D>], x: &SVector<f64, D>, visit: impl FnMut(usize, SVector<f64, D>, f64)) {
        self.visit_cells(positions, x, &self.cell_walls, visit);
    }

    /// Visits each cell's particles from its start to `cell_end[cell]`.
    #[inline]
    fn visit_cells(&self, positions: &[SVector<f64, D>], x: &SVector<f64, D>, cell_end: &[u32], mut visit: impl FnMut(usize, SVector<f64, D>, f64)) {
        let centre = self.cell_coords(x);
        let mut offset = [-1i64; D];
        loop {
            if let Some((cell, shift)) = self.neighbour_cell(&centre, &offset) {
                let (start, end) = (self.cell_start[cell] as usize, cell_end[cell] as usize);
                for &j in &self.sorted[start..end] {
                    let j = j as usize;
                    let mut x_ij = x - positions[j];
                    x_ij[0] -= shift;
                    let r2 = x_ij.norm_squared();
                    if r2 < self.support2 {
                        visit(j, x_ij, r2.sqrt());
                    }
                }
            }
            let mut a = 0;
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
    #[inline]
    fn neighbour_cell(&self, centre: &[usize; D], offset: &[i64; D]) -> Option<(usize, f64)> {
        let mut c = [0usize; D];
        let mut shift = 0.0;
        for a in 0..D {
            let k = centre[a] as i64 + offset[a];
            let n = self.dims[a] as i64;
            c[a] = if a == 0 && let Some(period) = self.period_x {
                // At least 3 cells along a periodic axis, so the 3 offsets are distinct cells.
                shift = if k < 0 { -period } else if k >= n { period } else { 0.0 };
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
        let points: Vec<Vector2<f64>> = (0..400).map(|k| Vector2::new((k * 37 % 101) as f64 * 0.0099, (k * 53 % 97) as f64 * 0.0103)).collect();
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
