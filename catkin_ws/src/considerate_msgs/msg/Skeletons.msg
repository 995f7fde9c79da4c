Header header               # as BoundingBoxes.header of the same frame
Skeleton[] skeletons
