# Upstream amcl on Pepper (nav_backend:=ros, launch/navigation.launch). Where it works, the same
# values as our localizer uses (considerate_nav::amcl::AmclParams and navigation.launch), so the
# side-by-side benchmark compares implementations; where amcl needed others on Pepper's sparse
# laser, the line says so. The initial pose comes from the launch file.
global_frame_id: map
odom_frame_id: odom
base_frame_id: base_footprint     # naoqi_driver's base frame (REP 120 name)
use_map_topic: false              # call static_map once, as our localizer does
first_map_only: true
tf_broadcast: true
transform_tolerance: 0.5          # map -> odom is stamped scan time + 0.5 s: move_base looks it up
                                  # at "now", and amcl answers a scan some 0.1-0.2 s (simulated) after
                                  # it was taken (ours: 0.1, in lockstep it answers within the step)
gui_publish_rate: 10.0            # particlecloud for rviz, Hz
save_pose_rate: 0.5

# filter (amcl's defaults but max_particles: see navigation.launch for why 10000)
min_particles: 100
max_particles: 10000
kld_err: 0.01
kld_z: 0.99
update_min_d: 0.1                 # m of travel between filter updates (ours: 0.1); with
                                  # amcl's 0.2 amcl came out of the alley into the office door 0.2 m
                                  # off along the corridor, its footprint in the door jamb: DWA
                                  # had no valid command, the robot never moved again, and amcl,
                                  # which updates only on motion, never corrected (nav_tour_ros,
                                  # 1 run in 3 beside stress-ng)
update_min_a: 0.1                 # rad; amcl's pi/6 (ours) let the heading drift 0.4 rad while
                                  # Pepper turned on the spot: with 31 usable beams a late update
                                  # could not pull it back (0.2 held it, ours; 0.1 measured with
                                  # update_min_d 0.1: 3 of 3 tours beside stress-ng)
resample_interval: 1              # ours: 2
recovery_alpha_slow: 0.001        # random particles when the fit drops (kidnap recovery);
recovery_alpha_fast: 0.1          # amcl's default 0 disables it, ours has it on

# motion: Pepper's base is holonomic (three omni wheels). amcl's default alphas (0.2, ours) spread
# the cloud faster than 31 usable beams narrow it: a strafe across the alley left amcl 0.35 m off
# (ours: 0.03 m). 0.05 matches the simulated odometry's few per cent of noise (pepper_sim's
# ~odom_noise_*), and kept amcl within 0.07 m on the same moves.
odom_model_type: omni-corrected
odom_alpha1: 0.05                 # rotation noise from rotation
odom_alpha2: 0.05                 # rotation noise from translation
odom_alpha3: 0.05                 # translation noise from translation
odom_alpha4: 0.05                 # translation noise from rotation
odom_alpha5: 0.05                 # strafe noise (omni model only)

# laser: naoqi_driver's 61 beams over 240 deg, 0.1-3.0 m, blanks as -1 (below range_min: skipped)
laser_model_type: likelihood_field
laser_max_beams: 61               # all of naoqi's beams (ours: 30, amcl's default)
laser_min_range: -1.0             # -1: the scan's own range_min / range_max
laser_max_range: -1.0
laser_z_hit: 0.95
laser_z_rand: 0.05
laser_sigma_hit: 0.2
laser_likelihood_max_dist: 2.0
