# The docking ring's ground truth at one render time, as leosim's labels.csv holds it: the ring frame
# in the camera frame (cam_from_ring) and the image ellipse of the ring's centre line (pixels, the
# image's origin at its top-left corner; the ellipse fields are 0 where ellipse_valid is false).
Header header
bool visible
bool in_front
float64[3] translation_m
float64[4] rotation_wxyz
bool ellipse_valid
bool ellipse_exact
float64 ellipse_cx_px
float64 ellipse_cy_px
float64 ellipse_a_px
float64 ellipse_b_px
float64 ellipse_angle_deg
float64 centre_u_px
float64 centre_v_px
