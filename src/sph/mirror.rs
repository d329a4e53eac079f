//! The tank's plane walls as mirrors (docs/formulation.md eqs. 88, 90): the image of a point
//! across each wall within reach, and across two or three at once in a corner. A liquid at a
//! 90 deg contact angle on a free-slip wall is symmetric about it, so the CSF's normals and
//! curvature near a wall (eqs. 25, 26, 33) sum over the images of the liquid as well as the
//! liquid itself; and the images can stand for the walls in continuity and momentum (eq. 90,
//! after Colagrossi & Landrini 2003, JCP 191), so that the walls' pressure is the liquid's own.

use nalgebra::SVector;

/// The walls of the box [0, extent] on the axes that have them.
#[derive(Clone, Copy, Debug)]
pub struct Mirrors<const D: usize> {
    pub extent: SVector<f64, D>,
    /// Whether the axis has walls (a periodic axis has none).
    pub walled: [bool; D],
    /// Images farther than this from the point are not made: the kernel support.
    pub reach: f64,
}

/// One image: the point reflected, and the signs that reflect a vector the same way.
#[derive(Clone, Copy, Debug)]
pub struct Image<const D: usize> {
    pub point: SVector<f64, D>,
    pub flip: SVector<f64, D>,
}

impl<const D: usize> Image<D> {
    /// A vector of the liquid as its image sees it.
    #[inline]
    pub fn reflect(&self, v: &SVector<f64, D>) -> SVector<f64, D> {
        v.component_mul(&self.flip)
    }
}

/// Eq. 90: an image's pressure, its particle's p continued along the body acceleration b over
/// the `offset` from the particle to its image, so that a liquid at rest keeps its hydrostatic
/// gradient across the wall (a mirrored pressure would have none there, and the liquid would
/// sink through the floor).
#[inline]
pub fn continued_pressure<const D: usize>(p: f64, rho: f64, b: &SVector<f64, D>, offset: &SVector<f64, D>) -> f64 {
    p + rho * b.dot(offset)
}

impl<const D: usize> Mirrors<D> {
    /// A point past the walls folded back into the box across each wall it crossed, with the
    /// flip of its vectors; None inside. Under eq. 90 a liquid particle past a wall is where its
    /// image was: folding it swaps the two, and the mirrored liquid stays as it was.
    pub fn folded_in(&self, x: &SVector<f64, D>) -> Option<Image<D>> {
        let mut image = Image { point: *x, flip: SVector::repeat(1.0) };
        for axis in (0..D).filter(|&axis| self.walled[axis]) {
            if x[axis] < 0.0 {
                image.point[axis] = -x[axis];
            } else if x[axis] > self.extent[axis] {
                image.point[axis] = 2.0 * self.extent[axis] - x[axis];
            } else {
                continue;
            }
            image.flip[axis] = -1.0;
        }
        (image.point != *x).then_some(image)
    }

    /// The coordinate on `axis` of x's image across the wall of that axis nearer than `reach`;
    /// None where neither wall is (or the axis has none).
    fn reflected(&self, x: &SVector<f64, D>, axis: usize) -> Option<f64> {
        if !self.walled[axis] {
            None
        } else if x[axis] < self.reach {
            Some(-x[axis])
        } else if self.extent[axis] - x[axis] < self.reach {
            Some(2.0 * self.extent[axis] - x[axis])
        } else {
            None
        }
    }

    /// Whether a wall is within reach of x: whether x has an image (`for_each_image`).
    pub fn within_reach(&self, x: &SVector<f64, D>) -> bool {
        (0..D).any(|axis| self.reflected(x, axis).is_some())
    }

    /// Calls `visit` for each image of x within reach: every non-empty set of the walls nearer
    /// than `reach`, at most one per axis.
    pub fn for_each_image(&self, x: &SVector<f64, D>, mut visit: impl FnMut(Image<D>)) {
        let reflected: [Option<f64>; D] = std::array::from_fn(|axis| self.reflected(x, axis));
        for set in 1..(1usize << D) {
            let mut image = Image { point: *x, flip: SVector::repeat(1.0) };
            let mut whole = true;
            for (axis, coordinate) in reflected.iter().enumerate() {
                if set & (1 << axis) == 0 {
                    continue;
                }
                match coordinate {
                    Some(c) => {
                        image.point[axis] = *c;
                        image.flip[axis] = -1.0;
                    }
                    None => whole = false,
                }
            }
            if whole {
                visit(image);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn images(x: [f64; 2]) -> Vec<Image<2>> {
        let mirrors = Mirrors { extent: SVector::from([10.0, 5.0]), walled: [true, true], reach: 2.0 };
        let mut out = Vec::new();
        mirrors.for_each_image(&SVector::from(x), |image| out.push(image));
        out
    }

    #[test]
    fn a_point_within_reach_of_one_wall_has_one_image_and_of_a_corner_three() {
        assert!(images([5.0, 2.5]).is_empty());
        let one = images([9.5, 2.5]);
        assert_eq!(one.len(), 1);
        assert_eq!(one[0].point, SVector::from([10.5, 2.5]));
        assert_eq!(one[0].reflect(&SVector::from([1.0, 2.0])), SVector::from([-1.0, 2.0]));
        let corner: Vec<_> = images([0.25, 0.5]).iter().map(|i| i.point).collect();
        assert_eq!(
            corner,
            vec![SVector::from([-0.25, 0.5]), SVector::from([0.25, -0.5]), SVector::from([-0.25, -0.5])]
        );
    }

    #[test]
    fn a_wall_is_within_reach_where_a_point_has_an_image() {
        let mirrors = Mirrors { extent: SVector::from([10.0, 5.0]), walled: [true, true], reach: 2.0 };
        for x in [[5.0, 2.5], [9.5, 2.5], [0.25, 0.5], [5.0, 4.0], [2.0, 2.0], [5.0, 3.0]] {
            assert_eq!(mirrors.within_reach(&SVector::from(x)), !images(x).is_empty(), "{x:?}");
        }
        let periodic = Mirrors { walled: [false, true], ..mirrors };
        assert!(!periodic.within_reach(&SVector::from([0.5, 2.5])));
    }

    #[test]
    fn a_point_past_a_wall_or_a_corner_folds_back_across_each_wall_it_crossed() {
        let mirrors = Mirrors { extent: SVector::from([10.0, 5.0]), walled: [true, true], reach: 2.0 };
        assert!(mirrors.folded_in(&SVector::from([9.5, 0.0])).is_none());
        let past = mirrors.folded_in(&SVector::from([10.25, 2.0])).unwrap();
        assert_eq!((past.point, past.flip), (SVector::from([9.75, 2.0]), SVector::from([-1.0, 1.0])));
        let corner = mirrors.folded_in(&SVector::from([-0.5, 5.5])).unwrap();
        assert_eq!((corner.point, corner.flip), (SVector::from([0.5, 4.5]), SVector::from([-1.0, -1.0])));
        let periodic = Mirrors { walled: [false, true], ..mirrors };
        assert!(periodic.folded_in(&SVector::from([-0.5, 1.0])).is_none());
    }
}
