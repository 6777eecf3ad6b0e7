# ROS's standard header: a sequence number, the stamp (seconds and nanoseconds), and the frame the
# data is in. Here only so that the message generator can compute EventArray's MD5 sum, which
# depends on these fields and not on comments.
uint32 seq
time stamp
string frame_id
