image: map.png
resolution: 0.05
origin: [-10.0, -5.5, 0.0]
negate: 1
occupied_thresh: 0.65
free_thresh: 0.196
mode: scale
