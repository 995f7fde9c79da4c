//! The simulated household's people for rviz (sim_cameras' `~people`): each one a cylinder
//! of their shirt colour with their name beside it, in the map frame.

use considerate_vision::sim_people::SimPerson;
use rosrust_msg::{geometry_msgs, std_msgs, visualization_msgs};

use crate::nav_common::header;

pub fn people_markers(
    people: &[SimPerson],
    stamp: rosrust::Time,
) -> visualization_msgs::MarkerArray {
    let mut markers = vec![visualization_msgs::Marker {
        ns: "sim_people".into(),
        action: visualization_msgs::Marker::DELETEALL as i32,
        ..Default::default()
    }];
    for (i, p) in people.iter().enumerate() {
        let colour = std_msgs::ColorRGBA {
            r: p.shirt[0] as f32 / 255.0,
            g: p.shirt[1] as f32 / 255.0,
            b: p.shirt[2] as f32 / 255.0,
            a: 0.9,
        };
        let mut body = visualization_msgs::Marker {
            header: header("map", stamp),
            ns: "sim_people".into(),
            id: 2 * i as i32,
            ..Default::default()
        };
        body.type_ = visualization_msgs::Marker::CYLINDER as i32;
        body.pose.position = geometry_msgs::Point { x: p.x, y: p.y, z: 0.85 };
        body.pose.orientation.w = 1.0;
        body.scale = geometry_msgs::Vector3 { x: 0.4, y: 0.4, z: 1.7 };
        body.color = colour;
        let mut name = body.clone();
        name.id = 2 * i as i32 + 1;
        name.type_ = visualization_msgs::Marker::TEXT_VIEW_FACING as i32;
        // Beside the body, not on it: rviz's top-down view looks down on the cylinder.
        name.pose.position = geometry_msgs::Point { x: p.x, y: p.y - 0.38, z: 1.8 };
        name.scale = geometry_msgs::Vector3 { x: 0.0, y: 0.0, z: 0.26 };
        name.color = std_msgs::ColorRGBA { r: 0.1, g: 0.1, b: 0.1, a: 1.0 };
        name.text = p.name.clone();
        markers.push(body);
        markers.push(name);
    }
    visualization_msgs::MarkerArray { markers }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_body_and_a_name_per_person_after_clearing_the_old_ones() {
        let p = SimPerson { name: "Carol".into(), x: 4.45, y: 3.2, shirt: [255, 204, 0] };
        let m = people_markers(&[p], rosrust::Time::default()).markers;
        assert_eq!(m.len(), 3);
        assert_eq!(m[0].action, visualization_msgs::Marker::DELETEALL as i32);
        assert_eq!((m[1].id, m[2].id, m[2].text.as_str()), (0, 1, "Carol"));
        assert_eq!((m[1].color.r, m[1].color.g), (1.0, 0.8));
    }
}
