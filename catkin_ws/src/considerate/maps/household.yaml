# The thesis household (Section 5.1, Fig. 4-4), drawn by `considerate_map generate`.
image: household.pgm
resolution: 0.05
origin: [-0.5, -0.5, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
