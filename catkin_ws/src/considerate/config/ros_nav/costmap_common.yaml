# Loaded into both move_base/global_costmap and move_base/local_costmap (nav_backend:=ros).
robot_base_frame: base_footprint
transform_tolerance: 0.5
# Pepper's footprint disc about base_footprint (the URDF's bumper ring held in every heading:
# considerate_nav::pepper::CIRCUMSCRIBED_RADIUS), padded by 3 cm. Ours keeps a 0.07 m planning
# margin, but DWA scores the padded footprint as lethal: with 0.07 it drove into spots (kitchen
# corners) where no rotation or trajectory was left and aborted; 0.03 plus occdist_scale 0.1
# (move_base.yaml) drove the whole tour with 0.089 m of real clearance at the closest.
robot_radius: 0.265
footprint_padding: 0.03
obstacle_layer:
  observation_sources: scan
  scan:
    topic: scan
    sensor_frame: base_footprint  # naoqi_driver reports the laser in base_footprint
    data_type: LaserScan
    marking: true
    clearing: true
    inf_is_valid: true            # no echo within 3 m is free space up to range_max
    obstacle_range: 2.5
    raytrace_range: 3.0
inflation_layer:
  inflation_radius: 0.55
  cost_scaling_factor: 20.0       # ours: a steeper fall-off than the default 10
