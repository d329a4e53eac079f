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
//! `for_each_fluid_pair` visits each pair of liquid particles once instead (a half stencil,
//! layer by layer in two phases), for a pass whose pair term is symmetric.
//!
//! The queries are `#[inline(always)]`: a pass's gather is compiled for the instruction set
//! its run chose (solver/instructions.rs) only as far as its calls are inlined into it.

use nalgebra::SVector;
use std::ops::Range;

/// Runs a task of `CellGrid::for_each_fluid_pair` compiled for an instruction set: the
/// solver's choice (solver/instructions.rs), which the grid does not know.
pub trait Dispatch: Sync {
    fn run<R>(&self, task: impl FnOnce() -> R) -> R;
}

/// Slots a scan filters at a time, on the stack. A run of the stencil's 3 cells holds about
/// 3 (2h/dx)^D candidates: 24 in 2D and 68 in 3D at h = 1.414 dx, 48 in 2D at 2 dx.
const SCAN_CHUNK: usize = 32;
// A chunk's hits are the bits of a u32.
const _: () = assert!(SCAN_CHUNK <= 32);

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
    /// Slot of each fluid particle: `sorted`'s inverse over the fluid block.
    fluid_slot: Vec<u32>,
    /// Position of each slot.
    sorted_position: Vec<SVector<f64, D>>,
    key_of: Vec<u32>,
    /// Whether any wall particle lies in a cell of each cell's stencil, so that a wall query
    /// from a cell far from the walls returns at once.
    walls_in_reach: Vec<bool>,
    /// The marks' buffer while they widen.
    widened: Vec<bool>,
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
            fluid_slot: Vec::new(),
            sorted_position: Vec::new(),
            key_of: Vec::new(),
            walls_in_reach: Vec::new(),
            widened: Vec::new(),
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
        4 * (self.key_start.capacity() + self.sorted.capacity() + self.fluid_slot.capacity() + self.key_of.capacity())
            + self.sorted_position.capacity() * std::mem::size_of::<SVector<f64, D>>()
            + self.walls_in_reach.capacity()
            + self.widened.capacity()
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
        self.fluid_slot.resize(first_wall, 0);
        self.sorted_position.resize(positions.len(), SVector::zeros());
        // Each key's start serves as its insertion cursor and ends at the next key's start;
        // shifting by one key restores the starts.
        for (i, (&key, x)) in self.key_of.iter().zip(positions).enumerate() {
            let slot = &mut self.key_start[key as usize];
            self.sorted[*slot as usize] = i as u32;
            if i < first_wall {
                self.fluid_slot[i] = *slot;
            }
            self.sorted_position[*slot as usize] = *x;
            *slot += 1;
        }
        self.key_start.copy_within(0..n_keys, 1);
        self.key_start[0] = 0;
        self.mark_walls_in_reach();
    }

    /// Marks the cells with a wall particle, then widens the marks by one cell along each axis
    /// in turn (wrapping along a periodic x): the cells whose stencil holds a wall particle.
    fn mark_walls_in_reach(&mut self) {
        let n = self.n_cells;
        let (mut marks, mut widened) = (std::mem::take(&mut self.walls_in_reach), std::mem::take(&mut self.widened));
        marks.clear();
        marks.extend((0..n).map(|c| self.key_start[n + c + 1] > self.key_start[n + c]));
        widened.resize(n, false);
        let mut stride = 1;
        for a in 0..D {
            let (len, periodic) = (self.dims[a], a == 0 && self.period_x.is_some());
            // Cell c = (block len + k) stride + inner, k the coordinate along axis a.
            for block in 0..n / (stride * len) {
                for k in 0..len {
                    let below = if k > 0 { Some(k - 1) } else { periodic.then_some(len - 1) };
                    let above = if k + 1 < len { Some(k + 1) } else { periodic.then_some(0) };
                    let cell = |k: usize, inner: usize| (block * len + k) * stride + inner;
                    for inner in 0..stride {
                        let marked = |k: Option<usize>| k.is_some_and(|k| marks[cell(k, inner)]);
                        widened[cell(k, inner)] = marks[cell(k, inner)] || marked(below) || marked(above);
                    }
                }
            }
            std::mem::swap(&mut marks, &mut widened);
            stride *= len;
        }
        (self.walls_in_reach, self.widened) = (marks, widened);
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
    fn for_each_neighbour_among(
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

    /// Calls `visit(i, j, x_ij, r, a_i, a_j, sum)` once for every pair of fluid particles i, j
    /// within the support of each other (Newton's third law: a pair's term is computed once and
    /// given to both), with a_i and a_j their accumulators in `accumulators`, which holds one
    /// per fluid slot (`fluid_slots_to_particles` takes them to the particles' order), and `sum`
    /// the running task's own total, which starts from `S::default()`. Returns the tasks' totals
    /// combined by `merge`.
    ///
    /// Each particle pairs with the later slots of its cell and the cells after it along x in
    /// its row, then the rows after its own along the slower axes (a half stencil), so a pair
    /// never spans more than two layers of cells along the slowest axis. The layers run as tasks
    /// in two phases, the even then the odd ones: within a phase no two tasks touch one
    /// accumulator, and each runs its pairs in slot order. The tasks' totals are merged in a
    /// tree that depends on the number of layers alone. So every sum is the same whatever the
    /// thread count.
    #[inline(always)]
    pub fn for_each_fluid_pair<T: Send, S: Default + Send>(
        &self,
        dispatch: &impl Dispatch,
        accumulators: &mut [T],
        visit: impl Fn(usize, usize, &SVector<f64, D>, f64, &mut T, &mut T, &mut S) + Sync,
        merge: impl Fn(S, S) -> S + Sync,
    ) -> S {
        debug_assert_eq!(accumulators.len(), self.key_start[self.n_cells] as usize, "one accumulator per fluid slot");
        let n_layers = self.dims[D - 1];
        let tasks = |phase: usize| 0..n_layers.saturating_sub(phase).div_ceil(2);
        let ops = (visit, merge);
        let even = self.pair_layers(dispatch, 0, tasks(0), accumulators, 0, &ops);
        let odd = self.pair_layers(dispatch, 1, tasks(1), accumulators, 0, &ops);
        (ops.1)(even, odd)
    }

    /// The tasks `tasks` of a phase (task t runs layer phase + 2 t) over their accumulators,
    /// from slot `offset` on, split in halves between the threads; their totals merged by
    /// `ops`' second member, the pairs visited by its first.
    fn pair_layers<T: Send, S: Default + Send>(
        &self,
        dispatch: &impl Dispatch,
        phase: usize,
        tasks: Range<usize>,
        accumulators: &mut [T],
        offset: usize,
        ops: &(impl Fn(usize, usize, &SVector<f64, D>, f64, &mut T, &mut T, &mut S) + Sync, impl Fn(S, S) -> S + Sync),
    ) -> S {
        match tasks.len() {
            0 => S::default(),
            1 => dispatch.run(
                #[inline(always)]
                || self.pair_layer(phase + 2 * tasks.start, accumulators, offset, &ops.0),
            ),
            n => {
                let middle = tasks.start + n / 2;
                let boundary = self.layer_start(phase + 2 * middle);
                let (low, high) = accumulators.split_at_mut(boundary - offset);
                let (low, high) = rayon::join(
                    || self.pair_layers(dispatch, phase, tasks.start..middle, low, offset, ops),
                    || self.pair_layers(dispatch, phase, middle..tasks.end, high, boundary, ops),
                );
                (ops.1)(low, high)
            }
        }
    }

    /// The first fluid slot of a layer of cells along the slowest axis.
    fn layer_start(&self, layer: usize) -> usize {
        self.key_start[layer * (self.n_cells / self.dims[D - 1])] as usize
    }

    /// Every pair from the fluid slots of one layer, the slots from `offset` on in
    /// `accumulators` (this layer's and the next one's); the layer's total.
    #[inline(always)]
    fn pair_layer<T, S: Default>(
        &self,
        layer: usize,
        accumulators: &mut [T],
        offset: usize,
        visit: &impl Fn(usize, usize, &SVector<f64, D>, f64, &mut T, &mut T, &mut S),
    ) -> S {
        let mut sum = S::default();
        for slot in self.layer_start(layer)..self.layer_start(layer + 1) {
            let i = self.sorted[slot] as usize;
            self.for_each_forward_run(
                slot,
                #[inline(always)]
                |slots, x| {
                    self.scan_slots(
                        slots,
                        &x,
                        #[inline(always)]
                        |other, x_ij, r| {
                            let (a_i, a_j) = pair_mut(accumulators, slot - offset, other - offset);
                            visit(i, self.sorted[other] as usize, &x_ij, r, a_i, a_j, &mut sum);
                        },
                    );
                },
            );
        }
        sum
    }

    /// Calls `f(slots, x')` for the runs of fluid slots after `slot` in the half stencil of its
    /// cell (see `for_each_fluid_pair`), x' being the slot's position moved by the run's
    /// periodic shift.
    #[inline(always)]
    fn for_each_forward_run(&self, slot: usize, mut f: impl FnMut(Range<usize>, SVector<f64, D>)) {
        let x = self.sorted_position[slot];
        let centre = self.cell_coords(&x);
        let cell = self.linear(&centre);
        // The own row: the rest of the cell, then the next cell along x.
        let own = slot + 1..self.key_start[cell + 1] as usize;
        match self.neighbour_cell(&centre, &unit_x(1)) {
            Some((next, shift)) if shift == 0.0 && next == cell + 1 => {
                f(own.start..self.key_start[next + 1] as usize, x)
            }
            Some((next, shift)) => {
                f(own, x);
                f(self.slots(Run { first: next, last: next, shift }, 0), shifted(&x, shift));
            }
            None => f(own, x),
        }
        // The rows after it: along the slower axes, offsets lexicographically positive with the
        // slowest axis first, each row's three cells along x.
        for_each_row_offset::<D>(
            #[inline(always)]
            |offset| {
                if positive_after_x(offset) {
                    self.for_each_row_run(
                        &centre,
                        offset,
                        #[inline(always)]
                        |run| f(self.slots(run, 0), shifted(&x, run.shift)),
                    );
                }
            },
        );
    }

    /// As `for_each_neighbour_among` over the walls only.
    #[inline(always)]
    pub fn for_each_wall_neighbour(&self, x: &SVector<f64, D>, mut visit: impl FnMut(usize, SVector<f64, D>, f64)) {
        if !self.walls_in_reach[self.linear(&self.cell_coords(x))] {
            return;
        }
        self.for_each_run(
            x,
            #[inline(always)]
            |run, x| self.scan(self.slots(run, self.n_cells), &x, &mut visit),
        );
    }

    /// The fluid particle in a slot of the fluid block.
    pub fn fluid_particle(&self, slot: usize) -> usize {
        self.sorted[slot] as usize
    }

    /// The slot of fluid particle i.
    pub fn fluid_slot(&self, i: usize) -> usize {
        self.fluid_slot[i] as usize
    }

    /// The position of a fluid slot's particle.
    pub fn fluid_position(&self, slot: usize) -> &SVector<f64, D> {
        &self.sorted_position[slot]
    }

    /// Hands each fluid slot's value of `by_slot` to `put` with its particle's index.
    pub fn fluid_slots_to_particles<T>(&self, by_slot: &[T], mut put: impl FnMut(usize, &T)) {
        for (slot, value) in by_slot.iter().enumerate() {
            put(self.sorted[slot] as usize, value);
        }
    }

    /// The slots of a run's cells in the block of keys from `block` on (fluid 0, walls n_cells).
    #[inline(always)]
    fn slots(&self, run: Run, block: usize) -> Range<usize> {
        self.key_start[block + run.first] as usize..self.key_start[block + run.last + 1] as usize
    }

    /// Visits the slots within the support of x (already moved to the slots' periodic image),
    /// in slot order. Per chunk of slots, the distances and the hits' mask run free of
    /// branches, and only the hits reach `visit`. A branch per candidate is mispredicted once the
    /// particles leave the lattice: 65 % of the stencil's candidates lie outside the support in
    /// 2D, 84 % in 3D, in no order a predictor learns. The hits keep their order and their bits.
    #[inline(always)]
    fn scan(&self, slots: Range<usize>, x: &SVector<f64, D>, visit: &mut impl FnMut(usize, SVector<f64, D>, f64)) {
        self.scan_slots(
            slots,
            x,
            #[inline(always)]
            |slot, x_ij, r| (*visit)(self.sorted[slot] as usize, x_ij, r),
        );
    }

    /// As `scan`, calling `visit(slot, x_ij, r)` with the slot of each hit.
    #[inline(always)]
    fn scan_slots(&self, slots: Range<usize>, x: &SVector<f64, D>, mut visit: impl FnMut(usize, SVector<f64, D>, f64)) {
        let mut start = slots.start;
        while start < slots.end {
            let end = slots.end.min(start + SCAN_CHUNK);
            let mut r2 = [0.0; SCAN_CHUNK];
            for (r2, x_j) in r2.iter_mut().zip(&self.sorted_position[start..end]) {
                *r2 = (x - x_j).norm_squared();
            }
            // One bit per candidate within the support: the comparisons vectorise, and the
            // hits are then taken lowest bit first, in slot order.
            let mut hits = 0u32;
            for (k, &r2) in r2[..end - start].iter().enumerate() {
                hits |= u32::from(r2 < self.support2) << k;
            }
            while hits != 0 {
                let k = hits.trailing_zeros() as usize;
                hits &= hits - 1;
                let slot = start + k;
                let x_ij = x - self.sorted_position[slot];
                visit(slot, x_ij, r2[k].sqrt());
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
        for_each_row_offset::<D>(
            #[inline(always)]
            |offset| {
                self.for_each_row_run(
                    &centre,
                    offset,
                    #[inline(always)]
                    |run| f(run, shifted(x, run.shift)),
                )
            },
        );
    }

    /// The runs of the three cells along x at `offset` (along the other axes) from `centre`.
    #[inline(always)]
    fn for_each_row_run(&self, centre: &[usize; D], offset: &[i64; D], mut f: impl FnMut(Run)) {
        let mut offset = *offset;
        let mut run: Option<Run> = None;
        for dx in -1..=1 {
            offset[0] = dx;
            let Some((cell, shift)) = self.neighbour_cell(centre, &offset) else { continue };
            match run {
                Some(ref mut r) if r.last + 1 == cell && r.shift == shift => r.last = cell,
                _ => {
                    if let Some(r) = run {
                        f(r);
                    }
                    run = Some(Run { first: cell, last: cell, shift });
                }
            }
        }
        if let Some(r) = run {
            f(r);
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

/// The offset of `dx` cells along x.
fn unit_x<const D: usize>(dx: i64) -> [i64; D] {
    let mut offset = [0; D];
    offset[0] = dx;
    offset
}

/// Calls `f(offset)` for the 3^(D-1) offsets of the stencil's rows along the axes after x
/// (-1, 0, 1 each, the first axis fastest); offset[0] is 0, for the row's runs to step.
#[inline(always)]
fn for_each_row_offset<const D: usize>(mut f: impl FnMut(&[i64; D])) {
    let mut offset = [-1i64; D];
    offset[0] = 0;
    loop {
        f(&offset);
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

/// Whether the offset along the axes after x is lexicographically positive, the slowest axis
/// first: the rows of a half stencil.
fn positive_after_x<const D: usize>(offset: &[i64; D]) -> bool {
    (1..D).rev().map(|a| offset[a]).find(|&o| o != 0).is_some_and(|o| o > 0)
}

/// Mutable references to two distinct elements of a slice.
#[inline(always)]
fn pair_mut<T>(values: &mut [T], a: usize, b: usize) -> (&mut T, &mut T) {
    if a < b {
        let (low, high) = values.split_at_mut(b);
        (&mut low[a], &mut high[0])
    } else {
        let (low, high) = values.split_at_mut(a);
        (&mut high[0], &mut low[b])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    struct Baseline;

    impl Dispatch for Baseline {
        fn run<R>(&self, task: impl FnOnce() -> R) -> R {
            task()
        }
    }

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

    /// Every pair within the support once, with x_ij from the first to the second, against
    /// the brute force, in 2D and 3D, periodic or not.
    #[test]
    fn visits_each_pair_within_the_support_once() {
        fn check<const D: usize>(points: &[SVector<f64, D>], support: f64, period: Option<f64>) {
            let mut grid = CellGrid::new(SVector::zeros(), SVector::repeat(1.0), support, period);
            let n_fluid = points.len() * 3 / 4;
            grid.build(points, n_fluid);
            let pairs = std::sync::Mutex::new(Vec::new());
            let mut counts = vec![0usize; n_fluid];
            let counted = grid.for_each_fluid_pair(
                &Baseline,
                &mut counts,
                |i, j, x_ij, r, a_i, a_j, sum: &mut usize| {
                    *a_i += 1;
                    *a_j += 1;
                    *sum += 1;
                    pairs.lock().unwrap().push((i.min(j), i.max(j), *x_ij, r, i));
                },
                |a, b| a + b,
            );
            let mut pairs = pairs.into_inner().unwrap();
            assert_eq!(counted, pairs.len(), "the tasks' totals add up to every pair");
            pairs.sort_by_key(|p| (p.0, p.1));
            let mut expected = Vec::new();
            for i in 0..n_fluid {
                for j in i + 1..n_fluid {
                    let mut d = points[i] - points[j];
                    if let Some(p) = period {
                        d[0] -= p * (d[0] / p).round();
                    }
                    if d.norm() < support {
                        expected.push((i, j, d));
                    }
                }
            }
            assert_eq!(pairs.len(), expected.len());
            for ((i, j, x_ij, r, first), (ei, ej, d)) in pairs.iter().zip(&expected) {
                assert_eq!((i, j), (ei, ej));
                let sign = if first == i { 1.0 } else { -1.0 };
                assert!((x_ij * sign - d).norm() < 1e-12 && (r - d.norm()).abs() < 1e-12);
            }
            let mut by_particle = vec![0usize; n_fluid];
            grid.fluid_slots_to_particles(&counts, |i, count| by_particle[i] = *count);
            for (i, count) in by_particle.iter().enumerate() {
                assert_eq!(*count, expected.iter().filter(|(a, b, _)| *a == i || *b == i).count());
            }
        }
        let coordinate = |k: usize, a: usize| ((k * [37, 53, 71][a] + 11 * a) % 101) as f64 * 0.0099;
        let points2: Vec<SVector<f64, 2>> = (0..400).map(|k| SVector::from_fn(|a, _| coordinate(k, a))).collect();
        let points3: Vec<SVector<f64, 3>> = (0..600).map(|k| SVector::from_fn(|a, _| coordinate(k, a))).collect();
        for period in [None, Some(1.0)] {
            check(&points2, 0.15, period);
            check(&points3, 0.3, period);
        }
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
