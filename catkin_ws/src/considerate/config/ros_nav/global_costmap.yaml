# move_base/global_costmap (nav_backend:=ros): the map with the laser's obstacles, inflated.
global_frame: map
update_frequency: 1.0
publish_frequency: 1.0
rolling_window: false
track_unknown_space: false
plugins:
  - {name: static_layer, type: "costmap_2d::StaticLayer"}
  - {name: obstacle_layer, type: "costmap_2d::ObstacleLayer"}
  - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
