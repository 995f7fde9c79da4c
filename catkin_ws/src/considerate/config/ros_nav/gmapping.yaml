# Upstream slam_gmapping on Pepper (nav_backend:=ros mapping:=true). gmapping's defaults, but
# the laser's real reach (naoqi_driver: 3 m) and room for a home in any direction from
# where mapping starts (gmapping's map frame is the start pose; it grows the map if needed).
base_frame: base_footprint
odom_frame: odom
map_frame: map
map_update_interval: 2.0          # s between map publications
maxUrange: 2.9                    # use ranges below the laser's 3 m maximum
maxRange: 3.0
sigma: 0.05
kernelSize: 1
lstep: 0.05
astep: 0.05
iterations: 5
lsigma: 0.075
ogain: 3.0
lskip: 0
minimumScore: 50.0                # a short 61-beam scan matches poorly: trust odometry more
srr: 0.1
srt: 0.2
str: 0.1
stt: 0.2
linearUpdate: 0.3
angularUpdate: 0.4
temporalUpdate: -1.0
resampleThreshold: 0.5
particles: 30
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
