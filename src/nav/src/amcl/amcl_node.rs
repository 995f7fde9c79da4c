//! amcl's node without ROS: what its laser callback decides around the filter (the
//! odometry at the scan's stamp, a constant beam count, when to publish the estimate and
//! tf map -> odom), how it takes an initial pose (frame, covariance), and its services.
//! The node turns the outputs into messages.
use crate::amcl::{AmclParams, LikelihoodField, Localizer};
use crate::error::{Error, Result};
use crate::geometry::{Pose2D, Twist};
use crate::odom_history::OdomHistory;
use crate::scan::LaserScan;
use considerate_map::OccupancyGrid;
use std::sync::Arc;

/// How far from a scan's stamp its odometry may be, s.
pub const ODOM_TOLERANCE: f64 = 0.2;

/// What the node publishes or says.
#[derive(Debug, Clone, PartialEq)]
pub enum AmclOutput {
    /// amcl_pose and particlecloud (the filter's estimate and particles now)
    Estimate,
    /// tf global frame -> odom frame, for the scan just handled
    MapToOdom(Pose2D),
    Info(String),
    Warn(String),
    /// a warning that repeats with every scan while it lasts (the node rate-limits it)
    WarnRepeated(String),
}

/// A checked /initialpose: the pose and its x, y, yaw covariance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialPose {
    pub pose: Pose2D,
    pub covariance: [[f64; 3]; 3],
}

impl InitialPose {
    /// From the message's frame, pose (None: NaN or an invalid quaternion) and 6x6
    /// row-major covariance, which amcl takes only in the global frame.
    pub fn check(
        frame: &str,
        global_frame: &str,
        pose: Option<Pose2D>,
        covariance: &[f64],
    ) -> Result<InitialPose> {
        let frame = frame.trim_start_matches('/');
        if frame != global_frame {
            return Err(Error::InitialPoseFrame {
                frame: frame.to_string(),
                global: global_frame.to_string(),
            });
        }
        let pose = pose.ok_or(Error::InvalidInitialPose)?;
        let c = covariance;
        if c.len() != 36 {
            return Err(Error::InitialCovariance(c.len()));
        }
        // x, y and yaw are rows and columns 0, 1 and 5
        let covariance = [[c[0], c[1], c[5]], [c[6], c[7], c[11]], [c[30], c[31], c[35]]];
        Ok(InitialPose { pose, covariance })
    }
}

pub struct AmclNode {
    loc: Localizer,
    odom: OdomHistory,
    /// the beam count of the first scan: amcl's sensor model is built for it
    expected_beams: Option<usize>,
    tf_broadcast: bool,
    /// the map the likelihood field is built on (to rebuild it for new parameters)
    map: Option<OccupancyGrid>,
}

impl AmclNode {
    /// `tf_broadcast`: publish map -> odom (amcl's `tf_broadcast`).
    pub fn new(loc: Localizer, tf_broadcast: bool) -> Self {
        AmclNode {
            loc,
            odom: OdomHistory::default(),
            expected_beams: None,
            tf_broadcast,
            map: None,
        }
    }

    /// The map the localizer's field was built on.
    pub fn with_map(mut self, map: OccupancyGrid) -> Self {
        self.map = Some(map);
        self
    }

    pub fn localizer(&self) -> &Localizer {
        &self.loc
    }

    /// Odometry stamped `stamp`.
    pub fn odom(&mut self, stamp: f64, pose: Pose2D, vel: Twist) {
        self.odom.push(stamp, pose, vel);
    }

    /// amcl's laser callback: the filter update at the odometry of the scan's stamp, the
    /// estimate when the filter ran, and map -> odom on every scan it used.
    pub fn scan(&mut self, stamp: f64, scan: &LaserScan) -> Vec<AmclOutput> {
        let Some(odom) = self.odom.at(stamp, ODOM_TOLERANCE) else {
            return vec![AmclOutput::WarnRepeated(
                Error::NoOdometryAtScan(ODOM_TOLERANCE).to_string(),
            )];
        };
        let got = scan.ranges.len();
        match self.expected_beams {
            None => self.expected_beams = Some(got),
            Some(expected) if expected != got => {
                let e = Error::BeamCountChanged { got, expected };
                return vec![AmclOutput::Warn(e.to_string())];
            }
            Some(_) => {}
        }
        let mut out = vec![];
        match self.loc.update(odom, scan) {
            Ok(true) => out.push(AmclOutput::Estimate),
            Ok(false) => {}
            Err(e) => out.push(AmclOutput::Warn(e.to_string())),
        }
        if self.tf_broadcast {
            out.push(AmclOutput::MapToOdom(self.loc.map_to_odom()));
        }
        out
    }

    /// /initialpose (checked with [`InitialPose::check`]): the filter starts over around it.
    pub fn set_initial_pose(&mut self, p: InitialPose) -> Vec<AmclOutput> {
        match self.loc.set_initial_pose(p.pose, p.covariance) {
            Ok(()) => {
                let (x, y, a) = (p.pose.x, p.pose.y, p.pose.theta);
                let text = format!("initial pose ({x:.2}, {y:.2}, {a:.2})");
                vec![AmclOutput::Info(text), AmclOutput::Estimate]
            }
            Err(e) => vec![AmclOutput::Warn(e.to_string())],
        }
    }

    /// The global_localization service: particles over all the free space.
    pub fn global_localization(&mut self) -> Vec<AmclOutput> {
        self.loc.global_localization();
        let n = self.loc.particles().len();
        let text = format!("global localization, {n} particles spread over the free space");
        vec![AmclOutput::Info(text), AmclOutput::Estimate]
    }

    /// The request_nomotion_update service: the next scan runs the filter.
    pub fn request_nomotion_update(&mut self) {
        self.loc.request_nomotion_update();
    }

    /// The set_map service: a new map and where to start on it. Err: the pose is unusable
    /// there; the filter keeps its map.
    pub fn set_map(&mut self, map: OccupancyGrid, p: InitialPose) -> Result<Vec<AmclOutput>> {
        let max_dist = self.loc.params().laser_likelihood_max_dist;
        let field = Arc::new(LikelihoodField::new(&map, max_dist));
        self.loc.set_map(field, p.pose, p.covariance)?;
        let (x, y, a) = (p.pose.x, p.pose.y, p.pose.theta);
        let text = format!(
            "new map ({}x{} cells), initial pose ({x:.2}, {y:.2}, {a:.2})",
            map.width, map.height
        );
        self.map = Some(map);
        Ok(vec![AmclOutput::Info(text), AmclOutput::Estimate])
    }

    /// New parameters (dynamic_reconfigure), at once; a changed laser_likelihood_max_dist
    /// rebuilds the likelihood field on the map.
    pub fn reconfigure(&mut self, params: AmclParams) {
        let rebuild =
            params.laser_likelihood_max_dist != self.loc.params().laser_likelihood_max_dist;
        let field = match (&self.map, rebuild) {
            (Some(m), true) => {
                Some(Arc::new(LikelihoodField::new(m, params.laser_likelihood_max_dist)))
            }
            _ => None,
        };
        self.loc.reconfigure(params, field);
    }

    /// amcl's diagnostic "Standard deviation": the estimate's standard deviations of x, y
    /// and yaw, and whether one is above its warning level.
    pub fn spread(&self, warn: (f64, f64, f64)) -> Spread {
        let c = &self.loc.estimate().covariance;
        let (x, y, yaw) =
            (c[0][0].max(0.0).sqrt(), c[1][1].max(0.0).sqrt(), c[2][2].max(0.0).sqrt());
        Spread { x, y, yaw, too_large: x > warn.0 || y > warn.1 || yaw > warn.2 }
    }
}

/// The spread of the estimate (amcl's "Standard deviation" diagnostic).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spread {
    pub x: f64,
    pub y: f64,
    pub yaw: f64,
    pub too_large: bool,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::amcl::{AmclParams, LikelihoodField};
    use crate::sim::{SimParams, Simulator, StaticWorld};
    use considerate_map::OccupancyGrid;
    use std::sync::Arc;

    fn room() -> OccupancyGrid {
        OccupancyGrid::walled(80, 60, 0.05, [0.0, 0.0, 0.0], |x, y| x == 40 && y < 30)
    }

    fn setup(tf: bool) -> (AmclNode, Simulator) {
        let g = room();
        let start = Pose2D::new(1.0, 1.5, 0.0);
        let params =
            AmclParams { initial_pose_x: start.x, initial_pose_y: start.y, ..AmclParams::pepper() };
        let field = Arc::new(LikelihoodField::new(&g, params.laser_likelihood_max_dist));
        let sim = Simulator::new(Arc::new(StaticWorld::from_grid(&g)), SimParams::default(), start);
        (AmclNode::new(Localizer::new(params, field), tf), sim)
    }

    #[test]
    fn a_scan_needs_its_odometry_and_the_first_scans_beam_count() {
        let (mut n, mut sim) = setup(true);
        let scan = sim.scan();
        match &n.scan(1.0, &scan)[..] {
            [AmclOutput::WarnRepeated(w)] => assert!(w.starts_with("no odometry within 0.2 s")),
            o => panic!("{o:?}"),
        }
        n.odom(0.9, sim.odom(), Twist::ZERO);
        let out = n.scan(1.0, &scan);
        assert_eq!(out[0], AmclOutput::Estimate, "the first scan runs the filter");
        assert!(matches!(out[1], AmclOutput::MapToOdom(_)));
        assert_eq!(n.scan(1.05, &scan).len(), 1, "no motion: only map -> odom");
        let mut short = scan.clone();
        short.ranges.pop();
        match &n.scan(1.05, &short)[..] {
            [AmclOutput::Warn(w)] => assert!(w.contains("60 beams, the laser had 61"), "{w}"),
            o => panic!("{o:?}"),
        }
        let (mut quiet, _) = setup(false);
        quiet.odom(1.0, sim.odom(), Twist::ZERO);
        assert_eq!(quiet.scan(1.0, &scan), [AmclOutput::Estimate]);
    }

    #[test]
    fn an_initial_pose_only_in_the_global_frame_with_a_full_covariance() {
        let p = Some(Pose2D::new(1.2, 1.4, 0.1));
        let mut cov = vec![0.0; 36];
        (cov[0], cov[7], cov[35], cov[1]) = (0.25, 0.16, 0.07, 0.01);
        let ok = InitialPose::check("/map", "map", p, &cov).unwrap();
        assert_eq!(ok.covariance, [[0.25, 0.01, 0.0], [0.0, 0.16, 0.0], [0.0, 0.0, 0.07]]);
        let e = InitialPose::check("odom", "map", p, &cov).unwrap_err();
        assert_eq!(e.to_string(), "ignoring initial pose in frame 'odom'; it must be 'map'");
        assert_eq!(InitialPose::check("map", "map", None, &cov), Err(Error::InvalidInitialPose));
        assert_eq!(
            InitialPose::check("map", "map", p, &cov[..9]),
            Err(Error::InitialCovariance(9))
        );
        let (mut n, _) = setup(true);
        let out = n.set_initial_pose(ok);
        assert_eq!(
            out,
            [AmclOutput::Info("initial pose (1.20, 1.40, 0.10)".into()), AmclOutput::Estimate]
        );
        let wall = InitialPose { pose: Pose2D::new(2.0, 0.5, 0.0), ..ok };
        assert!(
            matches!(&n.set_initial_pose(wall)[..], [AmclOutput::Warn(w)] if w.contains("not on a free cell"))
        );
        assert!(
            matches!(&n.global_localization()[..], [AmclOutput::Info(t), AmclOutput::Estimate] if t.starts_with("global localization, 5000 particles"))
        );
    }
}
