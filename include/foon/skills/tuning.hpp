// foon::skills::SkillTuning: every number that tunes how the skills move
// (clearances, back-offs, heights, tilt angles, speeds, thresholds such as
// "upright" and "knocked"), declared once. Each field has one entry in
// skill_tuning_parameters(): its name (the key of a --tuning YAML file), unit,
// default, bounds and one line of help. One field per concept, named by what
// it means: "tipped" (upright_min_cos), "stands upright, may be set down
// turned" (stands_upright_min_cos), "upright enough for the exact footprint"
// (footprint_upright_min_cos) are three concepts, not one threshold.
//
// Robot-specific numbers (the gripper's opening and finger geometry, which
// joint is the elbow) are not tuning: they come from the robot description
// (foon/motion/robot_description.hpp).
//
// Units: metres, radians, seconds, as the field names say (_m, _rad, _s);
// dimensionless ratios and cosines have unit "1".
#pragma once

#include <string>
#include <vector>

namespace foon::skills {

struct SkillTuning {
  // Each field: a default here and one row in src/skills/tuning.cpp.
  double transport_clearance_m = 0.05;  ///< transport height above what lies near the path (m)
  double upright_min_cos = 0.7;  ///< an object whose z axis makes a cosine below this with world z
                                 ///< is tipped (lies on a side) (1)
  double stands_upright_min_cos =
      0.95;  ///< a held object whose z axis is this near world z stands upright: it may be set down
             ///< turned about its vertical (1)
  double footprint_upright_min_cos = 0.98;  ///< an upright cylinder or box this near world z has
                                            ///< its exact footprint (else its world AABB's) (1)
  double segment_speed_m_s = 0.30;        ///< segment durations: tcp speed along the segment (m/s)
  double segment_turn_speed_rad_s = 1.2;  ///< segment durations: tcp turning speed (rad/s)
  double segment_min_duration_s = 0.5;    ///< shortest segment (s)
  double max_segment_turn_rad =
      2.4;  ///< a segment turning the hand farther is split in two halves (rad)
  double approach_backoff_m =
      0.08;  ///< pre-grasp and post-release poses back off this far along the tool axis (m)
  double place_gap_m = 0.004;  ///< a placed object's bottom above the surface when released (m)
  double place_in_container_gap_m =
      0.015;  ///< a placed object's bottom above the container's top when released into it (m)
  double transport_cap_m = 0.45;   ///< highest tcp above the table top during a transport (m)
  double high_transport_m = 0.25;  ///< a transport this high above the table ... (m)
  double high_reach_m = 0.60;  ///< ... keeps the tcp this close to the base axis (horizontally) (m)
  double min_transport_radius_m =
      0.50;  ///< transports keep the tcp this far from the base axis (else they go round it) (m)
  double arc_step_rad =
      0.35;  ///< a transport round the base goes along an arc in steps of at most this (rad)
  double transport_corridor_m =
      0.06;  ///< half width of the corridor along a transport whose objects the height clears (m)
  double arm_clearance_m = 0.002;      ///< planned arm links keep this far from everything (m)
  double path_sample_step_m = 0.01;    ///< path checks sample the tcp path every this far ... (m)
  double path_sample_step_rad = 0.05;  ///< ... and every this much turn (rad)
  double path_max_joint_jump_rad = 0.08;  ///< a path sample whose IK solution jumps by more in a
                                          ///< joint counts as unreachable (rad)
  double side_grasp_pitch_rad =
      0.52;  ///< side grasps point this far down: the wrist clears the table (rad)
  double long_grasp_roll_rad =
      0.44;  ///< a long item's grasp may lean this far about its axis (rad)
  double cylinder_grasp_lean_rad =
      0.35;  ///< a top grasp of an upright cylinder may lean this far (rad)
  double cylinder_turn_large_rad = 1.571;  ///< an upright cylinder is grasped or set down turned by
                                           ///< +-this about its axis ... (rad)
  double cylinder_turn_small_rad = 0.785;  ///< ... then by +-this (rad)
  double cut_wrist_margin_rad = 0.35;  ///< a knife grasp leaving the last joint nearer its limit
                                       ///< than this is swapped before a cut (rad)
  double pour_wrist_margin_gain_rad =
      0.3;  ///< the other grasp of a source or knife is taken when it leaves the last joint this
            ///< much farther from its limits (rad)
  double cut_pitch_rad = 0.44;  ///< the knife's far end points down this far while cutting (rad)
  double cut_point_inset_m =
      0.015;  ///< the cutting point of the blade, from the knife's far end (m)
  double pour_tilt_side_grasp_rad = 2.0;  ///< pour tilt about the tool axis of a side grasp
                                          ///< (pitched down: the source tilts about 88 deg) (rad)
  double pour_tilt_top_grasp_rad = 1.31;  ///< pour tilt of a top or rim grasp (rad)
  double pour_hold_s = 1.2;               ///< a pour holds the tilt this long (s)
  double sprinkle_extra_hold_s =
      0.3;                         ///< a sprinkle holds the tilt this much longer than a pour (s)
  double pour_clearance_m = 0.01;  ///< a tilting source keeps this far from the receiver (m)
  double untilt_rise_m = 0.03;     ///< the untilt ends this much above where the tilt began (m)
  double rotate_grasp_pitch_rad =
      0.87;  ///< righting a tipped object: the first grasp pitch (from vertical) (rad)
  double grasp_hold_s = 0.6;          ///< the gripper closes on the object and holds this long (s)
  double grasp_min_duration_s = 0.8;  ///< the last approach to a grasp takes at least this long (s)
  double grip_depth_m =
      0.03;  ///< top grasps grip this far below the object's top (at most half its height) (m)
  double pad_floor_clearance_m =
      0.002;  ///< the pads' lowest point stays this far above the support (m)
  double long_grasp_end_inset_m = 0.035;  ///< a long item is grasped this far in from one end (m)
  double rim_grasp_depth_m = 0.012;  ///< a rim grasp grips this far below the container's top (m)
  double rim_pregrasp_margin_m =
      0.05;  ///< a rim grasp opens the pads this much wider than the wall (m)
  double pregrasp_margin_m =
      0.03;  ///< before a grasp the pads open this much wider than the object (m)
  double pregrasp_min_opening_m = 0.04;  ///< before a grasp the pads open at least this far (m)
  double release_margin_m = 0.03;  ///< a release opens the pads this much wider than they stand (m)
  double lift_min_rise_m = 0.08;   ///< a lift raises the tcp at least this far (m)
  double lift_clearance_m = 0.03;  ///< a lifted object's bottom clears its neighbours by this (m)
  double lift_corridor_m =
      0.04;  ///< the neighbours a lift clears lie within the object's footprint plus this (m)
  double place_above_m =
      0.06;  ///< a place lowers the object from this far above its release pose (m)
  double release_min_duration_s =
      0.6;  ///< the last lowering before a release takes at least this long (s)
  double release_retreat_m =
      0.06;  ///< after a release the hand backs off this far along the tool axis (m)
  double reach_drop_m = 0.10;  ///< a transport pulled in towards the base comes down at most this
                               ///< far before it reaches out (m)
  double open_while_rising_hold_s = 0.3;  ///< a rise that opens the gripper holds this long (s)
  double pour_gap_m =
      0.02;  ///< the source stands this far beside the receiver (between their footprints) (m)
  double pour_reach_in_m =
      0.05;  ///< into a wide receiver the opening goes no farther than this inside its rim (m)
  double pour_tilt_min_duration_s = 1.6;    ///< a tilt takes at least this long (s)
  double pour_untilt_min_duration_s = 1.2;  ///< an untilt takes at least this long (s)
  double stir_period_s = 1.0;               ///< one stirring circle takes this long (s)
  double stir_duration_s = 3.0;             ///< the stirring lasts this long (s)
  double cut_stroke_spacing_m = 0.015;      ///< cut strokes lie this far apart (m)
  double insert_above_rim_m =
      0.03;  ///< an insert brings the item's free end this far above the glass's rim (m)
  double insert_above_bottom_m =
      0.02;  ///< an insert releases with the free end this far above the glass's inner bottom (m)
};

/// One tunable number: a field of SkillTuning with its description.
struct TuningParameter {
  std::string name;  ///< snake_case, the field's name and the YAML key
  std::string unit;  ///< "m", "rad", "s", "m/s", "rad/s", "1", "count"
  double default_value = 0.0;
  double min = 0.0;  ///< inclusive bounds
  double max = 0.0;
  std::string help;  ///< one line
  double SkillTuning::*field = nullptr;
};

/// Every parameter, in a stable order (the order --print-tuning prints).
const std::vector<TuningParameter>& skill_tuning_parameters();

}  // namespace foon::skills
