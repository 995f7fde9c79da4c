//! Who is it (Section 3.2.3, Algorithm 3-1): shirt colours at the chest and the
//! two shoulders (OpenPose joints 1, 2, 5) compared with the Human database by
//! the low-cost colour metric of Eq. (3-6)..(3-10).

use crate::image::RgbImage;
use crate::skeleton::{Skeleton, L_HIP, L_SHOULDER, NECK, R_HIP, R_SHOULDER};

/// The thesis's threshold (Section 5.2.3, Table 5-2): below it, the same person.
pub const DEFAULT_THRESHOLD: f64 = 200.0;

/// Joints whose colours identify a person, in the database's order.
pub const SHIRT_JOINTS: [usize; 3] = [NECK, R_SHOULDER, L_SHOULDER];

/// Eq. (3-6)..(3-10): the red-weighted Euclidean distance of two RGB colours.
pub fn color_metric(c1: [u8; 3], c2: [u8; 3]) -> f64 {
    let r_mean = (c1[0] as f64 + c2[0] as f64) / 2.0;
    let dr = c1[0] as f64 - c2[0] as f64;
    let dg = c1[1] as f64 - c2[1] as f64;
    let db = c1[2] as f64 - c2[2] as f64;
    ((2.0 + r_mean / 256.0) * dr * dr + 4.0 * dg * dg + (2.0 + (255.0 - r_mean) / 256.0) * db * db)
        .sqrt()
}

/// Mean metric over corresponding joints (the "color metric" of Table 5-1).
pub fn shirt_distance(a: &[[u8; 3]], b: &[[u8; 3]]) -> Option<f64> {
    if a.is_empty() || a.len() != b.len() {
        return None;
    }
    Some(a.iter().zip(b).map(|(x, y)| color_metric(*x, *y)).sum::<f64>() / a.len() as f64)
}

/// Shirt colours of one skeleton: a patch mean at each of SHIRT_JOINTS. The
/// chest is sampled a quarter of the way from the neck to the hips (the neck
/// point itself sits on the collar, often skin); the patch radius follows the
/// shoulder width so near and far people are sampled alike. None when a joint
/// is missing.
pub fn shirt_colors(image: &RgbImage, s: &Skeleton) -> Option<[[u8; 3]; 3]> {
    let (rs, ls) = (s.get(R_SHOULDER)?, s.get(L_SHOULDER)?);
    let neck = s.get(NECK)?;
    let width = ((rs.0 - ls.0).powi(2) + (rs.1 - ls.1).powi(2)).sqrt();
    let r = ((width / 12.0) as i64).clamp(1, 6);
    let chest = match (s.get(R_HIP), s.get(L_HIP)) {
        (Some(a), Some(b)) => {
            let hip = ((a.0 + b.0) / 2.0, (a.1 + b.1) / 2.0);
            (neck.0 + 0.25 * (hip.0 - neck.0), neck.1 + 0.25 * (hip.1 - neck.1))
        }
        _ => (neck.0, neck.1 + width * 0.3),
    };
    // A shoulder joint lies near the body's outline, under the seam of the sleeve; step a
    // little towards the chest so the patch is on the shirt.
    let inward = |p: (f32, f32)| (p.0 + 0.15 * (chest.0 - p.0), p.1 + 0.15 * (chest.1 - p.1));
    Some([
        image.mean_patch(chest.0, chest.1, r)?,
        image.mean_patch(inward(rs).0, inward(rs).1, r)?,
        image.mean_patch(inward(ls).0, inward(ls).1, r)?,
    ])
}

/// A known person's stored colours.
#[derive(Debug, Clone, PartialEq)]
pub struct KnownShirt {
    pub name: String,
    pub colors: Vec<[u8; 3]>,
}

/// Flat uint8[] of the database (RGB triples) to colours; None if malformed.
pub fn colors_from_flat(flat: &[u8]) -> Option<Vec<[u8; 3]>> {
    if flat.is_empty() || flat.len() % 3 != 0 {
        return None;
    }
    Some(flat.chunks(3).map(|c| [c[0], c[1], c[2]]).collect())
}

#[derive(Debug, Clone, PartialEq)]
pub struct Identity {
    pub name: String,
    pub distance: f64,
}

/// Recall: the known person whose shirt is nearest, if below `threshold`.
/// Algorithm 3-1 returns the first person under the threshold; taking the
/// nearest gives the same answer when only one is under it and the better one
/// when two people dress alike.
pub fn recall(observed: &[[u8; 3]], known: &[KnownShirt], threshold: f64) -> Option<Identity> {
    known
        .iter()
        .filter_map(|k| {
            shirt_distance(observed, &k.colors)
                .map(|d| Identity { name: k.name.clone(), distance: d })
        })
        .filter(|i| i.distance < threshold)
        .min_by(|a, b| a.distance.total_cmp(&b.distance))
}

/// Several people in one frame may not all be the same person: assign
/// identities greedily by distance, each known person at most once.
pub fn recall_all(
    observed: &[Option<[[u8; 3]; 3]>],
    known: &[KnownShirt],
    threshold: f64,
) -> Vec<Option<Identity>> {
    let mut pairs = Vec::new();
    for (i, o) in observed.iter().enumerate() {
        if let Some(o) = o {
            for (k, kn) in known.iter().enumerate() {
                if let Some(d) = shirt_distance(o, &kn.colors).filter(|d| *d < threshold) {
                    pairs.push((d, i, k));
                }
            }
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out = vec![None; observed.len()];
    let mut used = vec![false; known.len()];
    for (d, i, k) in pairs {
        if out[i].is_none() && !used[k] {
            used[k] = true;
            out[i] = Some(Identity { name: known[k].name.clone(), distance: d });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skeleton::Joint;

    /// Table 5-1: query shirt (a) against test shirt (b), mean metric 189.44
    /// (the thesis prints 189.43, truncated).
    #[test]
    fn table_5_1_color_metric() {
        let query = [[215, 250, 220], [32, 77, 238], [29, 74, 219]];
        let test = [[253, 255, 199], [172, 190, 168], [87, 100, 142]];
        let d = shirt_distance(&query, &test).unwrap();
        assert!((d - 189.44).abs() < 0.005, "{d}");
        assert!(d < DEFAULT_THRESHOLD);
        assert_eq!(color_metric([10, 20, 30], [10, 20, 30]), 0.0);
        // Symmetric, and green weighs the most (weight 4).
        assert_eq!(color_metric([0, 0, 0], [9, 40, 2]), color_metric([9, 40, 2], [0, 0, 0]));
        assert!(color_metric([0, 0, 0], [0, 50, 0]) > color_metric([0, 0, 0], [50, 0, 0]));
    }

    #[test]
    fn recall_picks_nearest_under_threshold() {
        let known = vec![
            KnownShirt { name: "Alex".into(), colors: vec![[200, 30, 30]; 3] },
            KnownShirt { name: "Bob".into(), colors: vec![[30, 30, 200]; 3] },
            KnownShirt { name: "Odd".into(), colors: vec![[1, 2, 3]] },
        ];
        let seen = [[190, 40, 35]; 3];
        let id = recall(&seen, &known, DEFAULT_THRESHOLD).unwrap();
        assert_eq!(id.name, "Alex");
        assert!(recall(&[[120, 220, 120]; 3], &known, DEFAULT_THRESHOLD).is_none());
        let both =
            recall_all(&[Some([[35, 30, 190]; 3]), Some([[195, 35, 30]; 3]), None], &known, 200.0);
        assert_eq!(
            both.iter().map(|i| i.as_ref().map(|i| i.name.as_str())).collect::<Vec<_>>(),
            [Some("Bob"), Some("Alex"), None]
        );
        // Two observations of one person's shirt: only the nearer one gets the name.
        let twice =
            recall_all(&[Some([[190, 40, 35]; 3]), Some([[200, 30, 30]; 3])], &known[..1], 200.0);
        assert_eq!((twice[0].is_none(), twice[1].as_ref().unwrap().name.as_str()), (true, "Alex"));
        assert_eq!(colors_from_flat(&[1, 2, 3, 4, 5, 6]), Some(vec![[1, 2, 3], [4, 5, 6]]));
        assert_eq!(colors_from_flat(&[1, 2]), None);
    }

    #[test]
    fn shirt_colors_sample_the_torso() {
        let mut im = RgbImage::new(100, 100);
        for y in 20..80 {
            for x in 20..80 {
                im.set(x, y, [10, 200, 30]);
            }
        }
        let mut s = Skeleton::empty(0.3);
        let j = |x, y| Joint { x, y, score: 0.9 };
        s.joints[R_SHOULDER] = j(30.0, 25.0);
        s.joints[L_SHOULDER] = j(70.0, 25.0);
        s.joints[NECK] = j(50.0, 25.0);
        s.joints[R_HIP] = j(35.0, 75.0);
        s.joints[L_HIP] = j(65.0, 75.0);
        assert_eq!(shirt_colors(&im, &s), Some([[10, 200, 30]; 3]));
        s.joints[L_SHOULDER].score = 0.0;
        assert_eq!(shirt_colors(&im, &s), None);
    }
}
