//! amcl-like localization: KLD-sampling Monte Carlo localization on a known map.
//!
//! * [`params`]: [`AmclParams`], field names and defaults as amcl's.
//! * [`motion`]: the omni odometry motion model (odom_alpha1..5).
//! * [`field`]: the likelihood-field laser model (laser_z_hit, laser_z_rand,
//!   laser_sigma_hit, laser_likelihood_max_dist).
//! * [`kld`]: KLD-sampling's histogram bins and sample-count bound (kld_err, kld_z).
//! * [`estimate`]: clustering the particles into a pose estimate with covariance.
//! * [`localizer`]: the filter: update gating, resampling, augmented MCL recovery,
//!   global localization.
//! * [`amcl_node`]: amcl's node without ROS: odometry at the scan's stamp, the beam count,
//!   what to publish; initial poses and the services.

pub mod amcl_node;
pub mod estimate;
pub mod field;
pub mod kld;
pub mod localizer;
pub mod motion;
pub mod params;

pub use amcl_node::{AmclNode, AmclOutput, InitialPose};
pub use estimate::PoseEstimate;
pub use field::LikelihoodField;
pub use localizer::{Localizer, Particle};
pub use params::AmclParams;
