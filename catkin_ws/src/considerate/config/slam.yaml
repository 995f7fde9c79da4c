# Our SLAM node (`slam`, named slam_gmapping in the launch files: its interface) on Pepper,
# by slam_gmapping's parameter names. Not read (gmapping's particle filter and its optimiser
# have no counterpart here): particles, resampleThreshold, ogain, lskip, lstep, astep,
# iterations, lsigma, kernelSize, llsample*/lasample*, maxRange (readings are classified by
# the scan's own range_min/range_max: blanks and NaN are skipped, no return clears up to
# maxUrange).
base_frame: base_footprint
odom_frame: odom
map_frame: map
map_update_interval: 2.0          # s between map publications
delta: 0.05                       # m per cell
maxUrange: 2.9                    # readings up to here are hits; no return clears up to here
linearUpdate: 0.1                 # match and add a scan every 0.1 m ...
angularUpdate: 0.1                # ... or 0.1 rad
temporalUpdate: -1.0              # and not by time when standing still
# odometry error model (as amcl's odom_alpha 0.05; rotation from rotation 0.1): the prior's
# width, and so the window searched about the prediction (3 sigma). stt 0.1 lets the matcher
# take more of the odometry's heading error out through turns; at 0.05 it followed it
# (docs/eval/mapping.md, "Over the simulator's noise")
srr: 0.05
srt: 0.05
str: 0.05
stt: 0.1
sigma: 0.2                        # endpoint spread as the matcher weighs it, m (see SlamParams)
minimumScore: 0.0                 # the odometry prior already keeps weak matches in place
xmin: -10.0                       # the initial map about the start (it grows as needed)
ymin: -10.0
xmax: 10.0
ymax: 10.0
transform_publish_period: 0.05
# Ours, not gmapping's: the pose graph behind the scan matcher. Every 0.5 m of the drive the
# pose becomes a node; back within loopSearchRadius of a node left at least loopMinPath of
# driving ago, the scan is matched against that visit's scans, and a tight match closes the
# loop (the graph is optimised and the map rebuilt from the moved scans).
# Off in the launch files for now: one new_home.test run had the loop-closed map turned 2.5 deg
# against the start pose (anchored agreement 0.88 < 0.90, aligned 0.99); bench/slam_bench.py
# measures it with _loopClosure:=true. Three more runs with it on (the node logs each closure):
# anchored 0.954 (turned 1 deg) and 0.989, and one that stuck in the flat's 0.70 m door.
loopClosure: false
loopSearchRadius: 1.5             # m
loopMinPath: 5.0                  # m
