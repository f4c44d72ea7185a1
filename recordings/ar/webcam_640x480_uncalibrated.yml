%YAML:1.0
---
# A typical 640x480 webcam (60 degrees across), NOT a calibration: calibrate
# your own camera with `c3d-ar calibrate`. Used by the examples and tests.
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 5.5425625842204079e+02, 0., 3.1950000000000000e+02, 0.,
       5.5425625842204079e+02, 2.3950000000000000e+02, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0., 0., 0., 0., 0. ]
