# All detections of one stitched frame (as darknet_ros_msgs/BoundingBoxes).
Header header               # when the detection was made; frame_id = the top camera's optical frame
Header image_header         # header of the top camera image the detection ran on
BoundingBox[] bounding_boxes
