use super::*;

use considerate_map::OccupancyGrid;
use nalgebra::{Point3, Vector3};

use crate::geometry::BBox;
use crate::image::RgbImage;
use crate::localize::Intrinsics;

fn deg(r: f64) -> f64 {
    r.to_degrees()
}

/// Free 20 m x 20 m room, origin at (-10, -10), walls around.
fn room() -> OccupancyGrid {
    let mut g = OccupancyGrid::new(400, 400, 0.05, [-10.0, -10.0, 0.0], 0);
    for i in 0..400 {
        for (x, y) in [(i, 0), (i, 399), (0, i), (399, i)] {
            let k = g.index(x, y);
            g.data[k] = 100;
        }
    }
    g
}

#[test]
fn rig_is_the_urdf_and_pepper() {
    let r = Rig::pepper();
    let pos = |c: &Camera| c.optical_in_base.translation.vector;
    // Heights above the floor at zero joint angles.
    assert!((pos(&r.top).z - 1.15).abs() < 0.01, "{}", pos(&r.top));
    assert!((pos(&r.bottom).z - 1.05).abs() < 0.01, "{}", pos(&r.bottom));
    assert!((pos(&r.depth).z - 1.11).abs() < 0.01, "{}", pos(&r.depth));
    assert!((pos(&r.top).z - pos(&r.bottom).z - 0.1).abs() < 0.005);
    // Exactly the URDF's numbers: head at (-0.038, 0, 0.82 + 0.1699), camera joints below it.
    let head = Vector3::new(-0.038, 0.0, 0.82 + 0.1699);
    assert!((pos(&r.top) - head - Vector3::new(0.08601, 0.0, 0.16284)).norm() < 1e-9);
    assert!((pos(&r.bottom) - head - Vector3::new(0.09262, 0.0, 0.06177)).norm() < 1e-9);
    assert!((pos(&r.depth) - head - Vector3::new(0.05138, 0.039, 0.1194)).norm() < 1e-9);
    // Optical axes: z forward (top, depth level; bottom 40 degrees down), x right, y down.
    let axis = |c: &Camera, v: Vector3<f64>| c.optical_in_base.rotation * v;
    for c in [&r.top, &r.depth] {
        assert!((axis(c, Vector3::z()) - Vector3::x()).norm() < 1e-6);
        assert!((axis(c, Vector3::x()) + Vector3::y()).norm() < 1e-6);
        assert!((axis(c, Vector3::y()) + Vector3::z()).norm() < 1e-6);
    }
    let z = axis(&r.bottom, Vector3::z());
    assert!((deg((-z.z).atan2(z.x)) - 40.0).abs() < 0.01, "{z}");
    assert!((axis(&r.bottom, Vector3::x()) + Vector3::y()).norm() < 1e-6);
    // Fields of view.
    let fov = |k: &Intrinsics| (deg(2.0 * (k.cx / k.fx).atan()), deg(2.0 * (k.cy / k.fy).atan()));
    let (h, v) = fov(&r.top.k);
    assert!((h - 57.2).abs() < 1e-9 && (v - 44.3).abs() < 1e-9);
    let (h, v) = fov(&r.depth.k);
    assert!((h - 58.0).abs() < 1e-9 && (v - 45.0).abs() < 1e-9);
}

#[test]
fn urdf_reader() {
    let text = r#"<robot name="r"><!-- <joint name="ghost"> -->
        <joint name="a" type="fixed"><parent link="root"/><child link="mid"/><origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/></joint>
        <joint name='b' type="revolute"><origin xyz="0 2 0"/><child link="leaf"/><parent link="mid"/></joint></robot>"#;
    let j = urdf_joints(text).unwrap();
    assert_eq!(j.len(), 2);
    let tf = frame_in(text, "root", "leaf").unwrap();
    // leaf at (0, 2) in mid, mid turned 90 degrees: (-2, 0) + (1, 0).
    assert!((tf.translation.vector - Vector3::new(-1.0, 0.0, 0.0)).norm() < 1e-9, "{tf}");
    assert!(frame_in(text, "root", "nowhere").unwrap_err().to_string().contains("not below"));
    let broken = [
        // a joint without its child link
        r#"<robot name="r"><joint name="x" type="fixed"><parent link="p"/></joint></robot>"#,
        // an origin with two coordinates
        r#"<robot name="r"><joint name="x" type="fixed"><parent link="p"/><child link="c"/><origin xyz="1 2"/></joint></robot>"#,
        "not a URDF at all <",
    ];
    for text in broken {
        assert!(urdf_joints(text).unwrap_err().to_string().starts_with("URDF: "), "{text}");
    }
}

#[test]
fn point_ahead_projects_to_the_centre() {
    let r = Rig::pepper();
    let pose = Pose2::new(1.0, -2.0, 0.7);
    let base = pose.isometry();
    for cam in [&r.top, &r.depth] {
        let tf = base * cam.optical_in_base;
        let c = tf.translation.vector;
        // 2 m ahead of the camera (along the robot's heading) at camera height.
        let ahead = Point3::new(c.x + 2.0 * pose.yaw.cos(), c.y + 2.0 * pose.yaw.sin(), c.z);
        let (u, v) = cam.k.project(&(tf.inverse() * ahead)).unwrap();
        assert!((u - 160.0).abs() < 1e-4 && (v - 120.0).abs() < 1e-4, "({u}, {v})");
    }
    // The bottom camera's centre looks at the floor 1.05 / tan(40 deg) ahead of it.
    let tf = base * r.bottom.optical_in_base;
    let c = tf.translation.vector;
    let ahead = c.z / 40f64.to_radians().tan();
    let floor = Point3::new(c.x + ahead * pose.yaw.cos(), c.y + ahead * pose.yaw.sin(), 0.0);
    let (u, v) = r.bottom.k.project(&(tf.inverse() * floor)).unwrap();
    assert!((u - 160.0).abs() < 1e-4 && (v - 120.0).abs() < 1e-4, "({u}, {v})");
}

#[test]
fn wall_depth_floor_and_ceiling() {
    let mut g = room();
    // A wall across x = 3.0 (cells from x index 260 on).
    for iy in 0..400 {
        for ix in 260..265 {
            let k = g.index(ix, iy);
            g.data[k] = 100;
        }
    }
    let mut scene = Scene::new(g);
    scene.depth_noise = false;
    let r = Rig::pepper();
    let views = scene.render(&r, &Pose2::new(0.0, 0.0, 0.0));
    // The wall face is perpendicular to the optical axis: every pixel on it
    // reads the same z, the wall's distance from the depth camera.
    let want = 3.0 - views.depth_to_map.translation.vector.x;
    let d = &views.depth;
    for (u, v) in [(160, 120), (0, 120), (319, 120), (160, 60), (40, 20)] {
        assert!((d.at(u, v) as f64 - want).abs() < 1e-4, "({u}, {v}): {} vs {want}", d.at(u, v));
    }
    // The lowest rows see the floor nearer than the wall; nothing beyond the range.
    assert!((d.at(160, 239) as f64) < want - 0.2 && d.at(160, 239) > 0.0);
    assert!(d
        .data
        .iter()
        .all(|&v| v == 0.0 || (DEPTH_RANGE.0 as f32..=DEPTH_RANGE.1 as f32).contains(&v)));
    assert!((scene.free_distance(0.0, 0.0, 0.0, 9.0) - 3.0).abs() < 1e-9);
    // Colour: the wall in the top camera's middle, the floor at the bottom
    // camera's centre, and the image is not flat.
    let (wall, floor) = (views.top.pixel(160, 120), views.bottom.pixel(160, 120));
    assert!(wall[0] > 120 && floor[0] < 220 && floor[0] > floor[2] + 40, "{wall:?} {floor:?}");
    let distinct: std::collections::HashSet<[u8; 3]> =
        views.bottom.data.chunks(3).map(|p| [p[0], p[1], p[2]]).collect();
    assert!(distinct.len() > 200);
    // Deterministic.
    assert_eq!(scene.render(&r, &Pose2::new(0.0, 0.0, 0.0)).top, views.top);
    // With the sensor's noise: millimetres, spread as depth_sigma, unbiased.
    scene.depth_noise = true;
    let noisy = scene.render(&r, &Pose2::new(0.0, 0.0, 0.0)).depth;
    assert_eq!(noisy, scene.render(&r, &Pose2::new(0.0, 0.0, 0.0)).depth);
    let row: Vec<f64> = (0..320).map(|u| noisy.at(u, 120) as f64).collect();
    assert!(row.iter().all(|z| ((z * 1000.0).round() - z * 1000.0).abs() < 1e-3));
    let mean = row.iter().sum::<f64>() / 320.0;
    let sd = (row.iter().map(|z| (z - mean).powi(2)).sum::<f64>() / 319.0).sqrt();
    assert!((mean - want).abs() < 0.002, "{mean} vs {want}");
    assert!((sd / depth_sigma(want) - 1.0).abs() < 0.25, "sd {sd}, model {}", depth_sigma(want));
}

#[test]
fn person_billboard_size_depth_and_occlusion() {
    let r = Rig::pepper();
    let mut scene = Scene::new(room());
    scene.depth_noise = false;
    scene.sprite = Some(Sprite::solid(40, 170, [200, 30, 40]));
    let pose = Pose2::new(0.0, 0.0, 0.0);
    let top = (pose.isometry() * r.top.optical_in_base).translation.vector;
    let dist = 2.5;
    scene.people = vec![Person::at(top.x + dist, top.y)];
    let views = scene.render(&r, &pose);
    // Head top 0.55 m above the top camera: row cy - fy * 0.55 / 2.5.
    let p = &views.top;
    let red = |c: [u8; 3]| c[0] > 150 && c[1] < 80;
    let head = (0..240).find(|&v| red(p.pixel(160, v))).unwrap() as f64 + 0.5;
    let want = 120.0 - r.top.k.fy * (1.70 - top.z) / dist;
    assert!((head - want).abs() <= 1.0, "head at {head}, expected {want}");
    // 1.70 m / 170 px: 40 px wide is 0.40 m.
    let cols: Vec<usize> = (0..320).filter(|&u| red(p.pixel(u, 110))).collect();
    let width = (cols.len() as f64) * dist / r.top.k.fx;
    assert!((width - 0.40).abs() < 0.02, "{width}");
    // Feet on the floor: in the bottom camera the person's lowest row is
    // where the floor point under the body centre projects.
    let btf = views.bottom_to_map;
    let (_, foot_v) =
        r.bottom.k.project(&(btf.inverse() * Point3::new(top.x + dist, top.y, 0.0))).unwrap();
    let lowest = (0..240).rev().find(|&v| red(views.bottom.pixel(160, v))).unwrap() as f64 + 0.5;
    assert!((lowest - foot_v).abs() <= 1.5, "{lowest} vs {foot_v}");
    // Depth: the chest, half the body depth in front of the centre.
    let dz = views.depth.at(160, 100) as f64;
    let depth_cam = views.depth_to_map.translation.vector;
    let centre = top.x + dist - depth_cam.x;
    assert!((dz - (centre - 0.12)).abs() < 0.01, "{dz} vs {}", centre - 0.12);
    // A wall in between hides the person in colour and depth.
    let mut g = room();
    for iy in 190..210 {
        let k = g.index(230, iy);
        g.data[k] = 100;
    }
    scene.grid = g;
    let hidden = scene.render(&r, &pose);
    assert!(!red(hidden.top.pixel(160, 110)));
    assert!((hidden.depth.at(160, 100) as f64) < centre - 0.5);
}

#[test]
fn retint_recolours_the_garment_and_keeps_its_shading() {
    // A 20x40 person: white hat (rows 0..6), a blue jacket with a dark
    // fold (column 10) and a bright highlight (column 4), black trousers
    // (rows 22..40); the mask leaves out column 0.
    let mut s = Sprite::solid(20, 40, [0, 0, 0]);
    s.origin = (100, 50);
    for y in 0..40 {
        for x in 0..20 {
            let c = match (x, y) {
                (_, 0..=5) => [235, 235, 240],
                (10, 6..=21) => [2, 40, 120],
                (4, 6..=21) => [20, 130, 245],
                (_, 6..=21) => [5, 86, 206],
                _ => [10, 10, 18],
            };
            s.image.set(x, y, c);
        }
        s.mask[y * 20] = false;
    }
    // The torso rows 3..24 of the sprite, in photo pixels: the hat's lowest
    // rows and the trousers' top are in the area but not of the jacket's hue.
    let g = Garment {
        area: BBox::new(100.0, 53.0, 120.0, 74.0),
        hue_deg: 217.0,
        hue_tolerance_deg: 25.0,
        min_saturation: 0.5,
        min_value: 0.2,
    };
    let jacket = s.garment_mask(&g);
    assert_eq!(jacket.iter().filter(|&&j| j).count(), 19 * 16);
    let red = [200, 30, 40];
    let t = s.retint(&g, red).unwrap();
    assert_eq!(t.mask, s.mask);
    for y in 0..40 {
        for x in 0..20 {
            let (a, b) = (s.image.pixel(x, y), t.image.pixel(x, y));
            if jacket[y * 20 + x] {
                // Red now, as bright relative to the jacket as before.
                let (h, sat, _) = hsv(b);
                assert!(!(10.0..=350.0).contains(&h) && sat > 0.7, "({x}, {y}): {b:?}");
            } else {
                assert_eq!(a, b, "({x}, {y}) is not the jacket's and must not change");
            }
        }
    }
    let l = |c: [u8; 3]| luma([c[0] as f64, c[1] as f64, c[2] as f64]);
    let (plain, fold, light) = (t.image.pixel(7, 12), t.image.pixel(10, 12), t.image.pixel(4, 12));
    assert!(l(fold) < 0.6 * l(plain) && l(light) > 1.2 * l(plain), "{fold:?} {plain:?} {light:?}");
    let ratio = |a: [u8; 3], b: [u8; 3]| l(a) / l(b);
    assert!((ratio(fold, plain) - ratio(s.image.pixel(10, 12), s.image.pixel(7, 12))).abs() < 0.05);
    // The jacket's mean is the colour asked for.
    let n = jacket.iter().filter(|&&j| j).count() as f64;
    for k in 0..3 {
        let mean =
            (0..800).filter(|&i| jacket[i]).map(|i| t.image.data[3 * i + k] as f64).sum::<f64>()
                / n;
        assert!((mean - red[k] as f64).abs() < 3.0, "channel {k}: {mean}");
    }
    // No jacket in the area: an error, not a silent no-op.
    let elsewhere = Garment { area: BBox::new(0.0, 0.0, 50.0, 50.0), ..g };
    assert!(s.retint(&elsewhere, red).is_err());
    // hsv itself.
    assert_eq!(hsv([255, 0, 0]), (0.0, 1.0, 1.0));
    let (h, _, _) = hsv([0, 0, 255]);
    assert!((h - 240.0).abs() < 1e-9);
    let (h, s2, v) = hsv([0, 128, 0]);
    assert!(
        (h - 120.0).abs() < 1e-9 && (s2 - 1.0).abs() < 1e-9 && (v - 128.0 / 255.0).abs() < 1e-9
    );
}

#[test]
fn people_wear_their_own_outfits() {
    let r = Rig::pepper();
    let mut scene = Scene::new(room());
    scene.sprite = Some(Sprite::solid(40, 170, [200, 30, 40]));
    scene.outfits = vec![Sprite::solid(40, 170, [30, 180, 50])];
    let pose = Pose2::new(0.0, 0.0, 0.0);
    let mut green = Person::at(2.5, 0.6);
    green.outfit = Some(0);
    let mut lost = Person::at(2.5, -0.6);
    lost.outfit = Some(7); // no such outfit: the scene's sprite
    scene.people = vec![green, lost];
    let top = scene.render(&r, &pose).top;
    let tf = pose.isometry() * r.top.optical_in_base;
    let at = |x: f64, y: f64| {
        let (u, v) = r.top.k.project(&(tf.inverse() * Point3::new(x, y, 1.2))).unwrap();
        top.pixel(u as usize, v as usize)
    };
    let (g, red) = (at(2.5, 0.6), at(2.5, -0.6));
    assert!(g[1] > 150 && g[0] < 60, "{g:?}");
    assert!(red[0] > 170 && red[1] < 60, "{red:?}");
}

#[test]
fn sprite_from_photo_masks_the_background() {
    // A 60x100 grassy photo with a 10x40 blue person and a black "dog" touching it.
    let mut photo = RgbImage::new(60, 100);
    for y in 0..100 {
        for x in 0..60 {
            let g = (190 + (x * 7 + y * 3) % 20) as u8;
            photo.set(x, y, [g, g - 30, 110]);
        }
    }
    for y in 30..70 {
        for x in 25..35 {
            photo.set(x, y, [30, 90, 220]);
        }
    }
    for y in 60..70 {
        for x in 15..25 {
            photo.set(x, y, [10, 10, 10]);
        }
    }
    let s = Sprite::from_photo(
        &photo,
        BBox::new(22.0, 30.0, 38.0, 70.0),
        4,
        &[BBox::new(0.0, 55.0, 25.0, 80.0)],
        40.0,
    )
    .unwrap();
    assert_eq!((s.head_row, s.foot_row), (4.0, 44.0));
    assert!((s.centre_col - 12.0).abs() < 1e-9, "{}", s.centre_col);
    let fg = s.mask.iter().filter(|&&m| m).count();
    assert_eq!(fg, 400);
    assert!(Sprite::from_photo(&photo, BBox::new(0.0, 0.0, 2.0, 2.0), 0, &[], 40.0).is_err());
}
