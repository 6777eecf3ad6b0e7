# A batch of DVS events, as the DAVIS ROS driver publishes them on /dvs/events; the image's origin
# is its top-left corner.
Header header
uint32 height
uint32 width
Event[] events
