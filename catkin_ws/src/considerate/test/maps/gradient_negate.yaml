image: gradient.pgm
negate: 1
mode: trinary
resolution: 0.1
origin: [1.5, -2.0, 0.3]
occupied_thresh: 0.65
free_thresh: 0.196
