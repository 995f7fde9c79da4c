# Upstream move_base on Pepper (nav_backend:=ros): navfn + DWA, with the values our navigator
# uses (considerate_nav::navigator::NavParams::pepper), under move_base's parameter names.
base_global_planner: navfn/NavfnROS
base_local_planner: dwa_local_planner/DWAPlannerROS
planner_frequency: 1.0            # replan the global path once a second while driving
controller_frequency: 10.0        # cmd_vel at 10 Hz (naoqi_driver takes any rate)
planner_patience: 5.0             # s without a valid plan before recoveries
controller_patience: 15.0         # s without a valid command before recoveries
max_planning_retries: -1
oscillation_timeout: 10.0         # s without oscillation_distance of progress -> recoveries
oscillation_distance: 0.2
conservative_reset_dist: 3.0      # the first recovery clears obstacles beyond this
clearing_rotation_allowed: true   # Pepper turns on the spot
recovery_behavior_enabled: true
shutdown_costmaps: false

NavfnROS:
  allow_unknown: false            # the household map is fully known
  default_tolerance: 0.0
  visualize_potential: false

DWAPlannerROS:
  # Pepper's limits (ALMotion.move: 0.35 m/s in x and y, 1 rad/s; gentle accelerations so a
  # 28 kg robot on omni wheels does not tip) -- considerate_nav::pepper
  max_vel_x: 0.35
  min_vel_x: -0.1
  max_vel_y: 0.35                 # holonomic: sideways as fast as forwards
  min_vel_y: -0.35
  max_vel_trans: 0.35
  min_vel_trans: 0.05
  max_vel_theta: 1.0
  min_vel_theta: 0.1
  acc_lim_x: 0.6
  acc_lim_y: 0.6
  acc_lim_trans: 0.6
  acc_lim_theta: 1.5
  # trajectory simulation and scoring (dwa_local_planner's defaults but occdist_scale)
  sim_time: 1.7
  sim_granularity: 0.025
  angular_sim_granularity: 0.1
  vx_samples: 3
  vy_samples: 10
  vth_samples: 20
  path_distance_bias: 32.0
  goal_distance_bias: 24.0
  occdist_scale: 0.1              # ours 0.05, default 0.01: away from walls (costmap_common.yaml)
  forward_point_distance: 0.325
  stop_time_buffer: 0.2
  oscillation_reset_dist: 0.05
  # goal tolerance: the same as ours and the task planner's expectation
  xy_goal_tolerance: 0.1
  yaw_goal_tolerance: 0.1
  # as ours: once within xy_goal_tolerance, only turn to the goal's heading. Unlatched, the
  # turn drifted the robot out again and DWA went back and forth until move_base called it
  # oscillating and aborted 0.14 m from the goal (nav_tour_ros failed so once in a CI run)
  latch_xy_goal_tolerance: true
  trans_stopped_vel: 0.1
  theta_stopped_vel: 0.1
  prune_plan: true
  publish_traj_pc: false
  publish_cost_grid_pc: false
