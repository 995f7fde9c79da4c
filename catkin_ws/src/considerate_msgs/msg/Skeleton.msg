# One person's joints in the OpenPose-18 order the thesis's algorithms index (Fig. 3-4):
# 0 nose, 1 neck, 2-4 right shoulder/elbow/wrist, 5-7 left shoulder/elbow/wrist,
# 8-10 right hip/knee/ankle, 11-13 left hip/knee/ankle, 14/15 right/left eye, 16/17 right/left ear.
# From MoveNet's 17 COCO keypoints; the neck is the shoulders' midpoint. Stitched-image pixels.
int32 box                   # index of the person's box in the frame's BoundingBoxes
float32[] x                 # 18 values
float32[] y                 # 18 values
float32[] score             # 18 values, 0..1; below the node's ~keypoint_score = not found
