%YAML:1.0
---
# The ideal camera of the closed loop's synthetic video (75 degrees across,
# no distortion): what `c3d-ar synth-video` films with and `run` tracks with.
image_width: 1280
image_height: 720
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 834.0642386183716, 0., 639.5, 0., 834.0642386183716, 359.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
