# One DVS event, as the DAVIS ROS driver (rpg_dvs_ros) publishes it: pixel column and row, the
# time it fired, and its polarity (true: ON, brighter).
uint16 x
uint16 y
time ts
bool polarity
