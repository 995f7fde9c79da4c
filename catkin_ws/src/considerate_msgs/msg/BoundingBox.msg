# One detected object, shaped like darknet_ros_msgs/BoundingBox so its tools feel familiar.
# Pixels of the stitched image (top camera rows first, then the bottom camera's).
float64 probability         # detector confidence: objectness x class probability
int64 xmin
int64 ymin
int64 xmax
int64 ymax
int16 id                    # COCO class index (0 = person)
string Class                # COCO class name (Darknet spelling, e.g. "tvmonitor", "sofa")
