# move_base/local_costmap (nav_backend:=ros): 4 m x 4 m about the robot in odom, with the map
# as well as the laser (its 61 beams have two 50-degree blind sectors; the walls there must
# still be known to DWA), inflated.
global_frame: odom
update_frequency: 5.0
publish_frequency: 2.0
rolling_window: true
width: 4.0
height: 4.0
resolution: 0.05
track_unknown_space: false
plugins:
  - {name: static_layer, type: "costmap_2d::StaticLayer"}
  - {name: obstacle_layer, type: "costmap_2d::ObstacleLayer"}
  - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
