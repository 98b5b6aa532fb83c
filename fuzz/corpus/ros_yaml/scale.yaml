image: m.pgm
resolution: 0.05
origin: [-1.0, 2.0, 0.0]
negate: 1
occupied_thresh: 0.65
free_thresh: 0.25
mode: scale
