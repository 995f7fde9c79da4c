//! The SLAM mapper while Pepper turns on the spot (the explorer's first look-around), with
//! exact odometry by default: how far its heading moves from the truth through two full
//! turns, which only the scan matcher can cause (docs/eval/mapping.md, "Over the simulator's
//! noise").
//!
//!   cargo run --release -p considerate_nav --example spin_bias -- MAP.yaml X Y [RAD_PER_S] [STT] [ODOM_NOISE_ROT]
//!
//! MAP.yaml: the simulated world; X Y: where the robot turns (heading 0); RAD_PER_S: the turn
//! rate (1.0; negative: clockwise); STT: the mapper's rotation-from-rotation error model
//! (config/slam.yaml's 0.1); ODOM_NOISE_ROT: the simulator's odometry noise per radian (0).
use considerate_map::load_map;
use considerate_nav::geometry::normalize_angle;
use considerate_nav::sim::simulator::{SimParams, Simulator};
use considerate_nav::sim::world::StaticWorld;
use considerate_nav::slam::{Mapper, SlamParams};
use considerate_nav::{Pose2D, Twist};
use std::sync::Arc;

const USAGE: &str = "usage: spin_bias MAP.yaml X Y [RAD_PER_S] [STT] [ODOM_NOISE_ROT]";

fn fail(msg: String) -> ! {
    eprintln!("spin_bias: {msg}\n{USAGE}");
    std::process::exit(2)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number = |i: usize, default: Option<f64>| -> f64 {
        match (args.get(i), default) {
            (Some(s), _) => s.parse().unwrap_or_else(|_| fail(format!("'{s}' is not a number"))),
            (None, Some(d)) => d,
            (None, None) => fail("missing arguments".into()),
        }
    };
    let map = args.first().unwrap_or_else(|| fail("no map".into()));
    let start = Pose2D::new(number(1, None), number(2, None), 0.0);
    let stt_default = SlamParams::default().stt;
    let (rate, stt, noise) =
        (number(3, Some(1.0)), number(4, Some(stt_default)), number(5, Some(0.0)));
    if rate == 0.0 {
        fail("the turn rate must not be 0".into());
    }
    let (_, grid) = load_map(std::path::Path::new(map)).unwrap_or_else(|e| fail(e.to_string()));
    let sim_params = SimParams {
        odom_noise_trans: 0.0,
        odom_noise_rot: noise,
        odom_noise_rot_per_m: 0.0,
        ..SimParams::default()
    };
    let mut sim = Simulator::new(Arc::new(StaticWorld::from_grid(&grid)), sim_params, start);
    let mut mapper = Mapper::new(SlamParams { loop_closure: false, stt, ..SlamParams::default() });
    sim.set_cmd_vel(Twist::new(0.0, 0.0, rate)).unwrap_or_else(|e| fail(e.to_string()));
    let dt = 0.05;
    let steps = (4.0 * std::f64::consts::PI / rate.abs() / dt).ceil() as usize;
    for k in 1..=steps {
        sim.step(dt);
        let t = k as f64 * dt;
        if k % 2 == 0 {
            // the laser's 10 Hz
            let scan = sim.scan();
            mapper.add_scan(t, sim.odom(), &scan);
        }
        if k % 20 == 0 {
            let truth = start.relative(&sim.ground_truth());
            let slam = normalize_angle(mapper.pose().theta - truth.theta).to_degrees();
            let odom = normalize_angle(sim.odom().theta - truth.theta).to_degrees();
            println!(
                "t {t:.1} s, heading {:.0} deg: mapper off by {slam:.3} deg, odometry {odom:.3}",
                truth.theta.to_degrees()
            );
        }
    }
}
