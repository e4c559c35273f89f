# TUM RGB-D freiburg1 (Kinect "fr1"): the benchmark's published intrinsics and distortion
# (https://cvg.cit.tum.de/data/datasets/rgbd-dataset/file_formats, "ROS default" d0..d4 = k1 k2 p1 p2 k3).
fx: 517.3
fy: 516.5
cx: 318.6
cy: 255.3
depth_scale: 5000.0
width: 640
height: 480
k1: 0.2624
k2: -0.9531
p1: -0.0054
p2: 0.0026
k3: 1.1633
