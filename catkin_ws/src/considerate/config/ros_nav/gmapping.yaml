# Upstream slam_gmapping on Pepper (nav_backend:=ros mapping:=true). gmapping's defaults except
# where a line says why. Pepper's laser (naoqi_driver) is short and sparse: 3 m reach, 61 beams
# over 240 degrees of which 16 are blanks (-1). test/mapping_ros.test measures the result
# (docs/eval/mapping.md).
base_frame: base_footprint
odom_frame: odom
map_frame: map
map_update_interval: 2.0          # s between map publications
maxUrange: 2.9                    # use ranges below the laser's 3 m maximum
# gmapping turns readings under range_min (naoqi's -1 blanks) into range_max; maxRange below
# range_max makes them "no return". At 3.0 each blank drew 2.9 m of free space through walls
# (the map agreed with the true one on 52 % of its cells).
maxRange: 2.99
sigma: 0.05
kernelSize: 1
lstep: 0.05
astep: 0.05
iterations: 5
lsigma: 0.075
ogain: 3.0
lskip: 0
# A scan-match score is at most the number of beams (45 here): below 40 the match is not
# trusted and odometry is kept. Along a corridor longer than the laser's reach (the alley)
# the sparse beams leave dotted walls and weaker matches pull the pose back onto the old dots:
# with gmapping's default 0 the estimate was 0.4-0.8 m off after the first room, with 25
# 0.3-0.5 m, with 40 under 0.1 m.
minimumScore: 40.0
# odometry error model, as amcl.yaml's odom_alpha (0.05): gmapping's defaults (0.1/0.2)
# spread the particles faster than the sparse scans can narrow them
srr: 0.05
srt: 0.05
str: 0.05
stt: 0.05
# process a scan every 0.1 m / 0.1 rad (defaults 1 m / 0.5 rad; a room is 3.5 m across):
# many small corrections instead of few large ones. 91 % agreement against 85 % at 0.3/0.4.
linearUpdate: 0.1
angularUpdate: 0.1
temporalUpdate: -1.0
resampleThreshold: 0.5
particles: 30
# the initial map: 20 m x 20 m about the start (gmapping grows it when a scan leaves it)
xmin: -10.0
ymin: -10.0
xmax: 10.0
ymax: 10.0
delta: 0.05
llsamplerange: 0.01
llsamplestep: 0.01
lasamplerange: 0.005
lasamplestep: 0.005
transform_publish_period: 0.05
