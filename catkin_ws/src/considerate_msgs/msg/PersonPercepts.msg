Header header               # stamp of the frame; frame_id = "map"
PersonPercept[] people
