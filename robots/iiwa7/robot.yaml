# What the skills need of this robot beyond iiwa7.urdf (robots/README.md).
name: iiwa7
gripper:
  graspable_width_m: 0.080  # the pads open to 0.085 m; less a margin
  pad_reach_m: 0.019        # pads extend this far along the tool axis from the tcp
  hang_m: 0.045             # tcp to the lowest point of the empty gripper, tool down
elbow:
  joint: 2                  # A3 (0-based): swung aside when the forearm meets a tall object
  swing_rad: 0.8
# A2 and A6 bent, A4 at -1.4 rad: the shoulder (A2 = 0) and the wrist (A6 = 0)
# stay off their singularities.
skill_posture_rad: [0.0, 0.7, 0.0, -1.4, 0.0, 0.9, 0.0]
# The home pose a trial starts from, tool down: the tcp this far in front of
# the base and this high above the table top.
# The joints are commanded no faster than this while a skill runs (about the
# iiwa's joint speed limits).
max_joint_speed_rad_s: 3.0
# Planned joint-space paths are timed with at most this joint acceleration
# (rad/s^2; the URDF gives only speed limits), times the skill tuning's
# joint_path_speed_fraction.
max_joint_acceleration_rad_s2: 5.0
home:
  reach_m: 0.52
  above_table_m: 0.30
# Where on a table the arm works with the tool down near the top, as horizontal
# distances from the base axis to a cell centre: its elbow (A4) stops at 120
# degrees, so the wrist cannot come nearer to the shoulder than about 0.40 m.
# A scene that names the robot by package alone (`robot: iiwa7`) is laid out
# with these.
workspace:
  reach_m: 0.75
  min_reach_m: 0.42
