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
  double joint_plan_time_limit_s =
      0.25;  ///< joint-space planning: the search of one segment stops after this (s)
  double joint_plan_check_step_rad =
      0.02;  ///< joint-space planning: states checked along a motion lie this close (rad)
  double joint_plan_goal_solutions =
      4;  ///< joint-space planning: IK solutions of a segment's pose tried as goals (1)
  double joint_plan_max_tilt_rad = 0.35;   ///< joint-space planning: a held object tilts at most
                                           ///< this beyond its start's and goal's tilts (rad)
  double joint_path_speed_fraction = 0.4;  ///< executor: planned joint paths run at this fraction
                                           ///< of the joint speed and acceleration limits (1)
  double straight_runs_in_joint_space =
      0.0;  ///< 1: a run of free-space segments that goes straight is played along its checked
            ///< IK samples in one motion (joint_path_speed_fraction); 0: as DMPs, one per
            ///< segment (1)
  double joint_path_pass_corner_rad =
      0.5;  ///< a run of free-space segments is played in one motion, at rest only where
            ///< the tcp path turns by more than this (rad)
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
  double release_hold_s = 0.5;  ///< the gripper opens on a release and holds this long (s)
  double clear_rise_m =
      0.05;  ///< a clear segment rises this much above the retreat (or lift) before it (m)
  double level_rise_m = 0.08;  ///< the level segment that turns the tool back rises this much (m)
  double rotate_grasp_above_axis_m = 0.012;  ///< righting grasp: the tcp this far above the lying
                                             ///< body's axis (the tilted palm clears it) (m)
  double rotate_grasp_higher_m = 0.012;  ///< righting grasp: the candidates raised this much more
                                         ///< (the palm's lower edge clears the body) (m)
  double rotate_grasp_shift_m =
      0.025;  ///< righting grasp: the candidates shifted this far either way along the body (m)
  double rotate_pitch_offset_small_rad = 0.17;   ///< righting grasp: the pitch candidates this much
                                                 ///< steeper and flatter than the first (rad)
  double rotate_pitch_offset_medium_rad = 0.35;  ///< righting grasp: then this much steeper (rad)
  double rotate_pitch_offset_large_rad = 0.52;   ///< righting grasp: last this much steeper (rad)
  double rotate_yaw_offset_small_rad = 0.785;  ///< righted object: the tool turned this far either
                                               ///< way from pointing away from the robot ... (rad)
  double rotate_yaw_offset_large_rad = 1.571;  ///< ... then this far (rad)
  double rotate_lift_clearance_m =
      0.06;  ///< righting: the lifted body's lower end clears the table by about this (m)
  double rotate_turn_min_duration_s =
      1.5;  ///< righting: the turn upright takes at least this long (s)
  double rotate_lower_min_duration_s =
      0.8;  ///< righting: the lowering onto the table takes at least this long (s)
  double stir_tip_inset_m = 0.01;     ///< the spoon's tip: this far in from the end of its body (m)
  double stir_narrow_width_m = 0.12;  ///< a container narrower inside than this is stirred steeply,
                                      ///< near its bottom, in small circles (m)
  double stir_dip_narrow_rad =
      75.0 * 3.14159265358979323846 /
      180;  ///< the spoon's dip below horizontal in a narrow container (rad)
  double stir_dip_wide_rad = 55.0 * 3.14159265358979323846 /
                             180;  ///< the spoon's dip below horizontal in a wide container (rad)
  double stir_flatter_rad = 0.35;  ///< stir candidates: the dip this much flatter ... (rad)
  double stir_steeper_rad = 0.26;  ///< ... or this much steeper (rad)
  double stir_nearer_m =
      0.05;  ///< stir candidates in a wide container: the tip this much nearer the robot (m)
  double stir_wall_margin_m =
      0.05;  ///< a tip moved nearer the robot stays this far inside the container's wall (m)
  double stir_tip_above_bottom_narrow_m =
      0.05;  ///< the stirring tip this far above a narrow container's inner bottom (m)
  double stir_tip_above_bottom_wide_m =
      0.03;  ///< the stirring tip this far above a wide container's inner bottom (m)
  double stir_above_contents_m =
      0.005;  ///< the stirring tip this far above food lying in a wide container ... (m)
  double stir_below_rim_m = 0.025;  ///< ... but at least this far below its rim (m)
  double stir_above_rim_m =
      0.05;  ///< the spoon's tip comes in and leaves this far above the container's rim (m)
  double stir_dip_min_duration_s =
      1.0;  ///< the dip into the container takes at least this long (s)
  double stir_lift_min_duration_s =
      1.0;  ///< the lift out of the container takes at least this long (s)
  double stir_radius_narrow_m = 0.008;  ///< the stirring circle's radius in a narrow container (m)
  double stir_radius_wide_m = 0.03;     ///< the stirring circle's radius in a wide container (m)
  double cut_above_food_m =
      0.03;  ///< the blade comes in and leaves this far above the food's top (m)
  double cut_above_board_m =
      0.006;  ///< a cut stroke ends with the dipped tip this far above the board (m)
  double cut_tip_beyond_point_m =
      0.005;  ///< the knife's dipped tip lies this far beyond its cutting point (m)
  double cut_stroke_rise_m =
      0.02;  ///< between strokes the blade rises this far above the food's top (m)
  double cut_stroke_min_duration_s = 0.8;  ///< a cut stroke down takes at least this long (s)
  double cut_up_min_duration_s =
      0.6;  ///< the blade's way up after a stroke takes at least this long (s)
  double cut_clear_rise_m =
      0.04;  ///< after the strokes the blade rises this much above where it came in (m)
  double insert_turn_corridor_m = 0.08;  ///< turning the item's free end down: the neighbours it
                                         ///< clears lie this near the way to the glass (m)
  double insert_turn_clearance_m =
      0.04;  ///< turning the item's free end down: the end clears them by this (m)
  double insert_turn_above_cap_m = 0.05;  ///< the turn may go this much above the transport cap (m)
  double insert_carry_above_m =
      0.02;  ///< an insert carries the item this much above its pose over the glass (m)
  double insert_min_duration_s = 1.0;  ///< the lowering into the glass takes at least this long (s)
  double insert_retreat_m = 0.10;      ///< after an insert the hand backs off this far (m)
  double insert_clear_above_rim_m =
      0.10;  ///< after an insert the hand clears the glass's rim by this (m)
  double insert_hanging_clear_m =
      0.05;  ///< after an insert of a hanging item its end clears the glass's rim by this (m)
  double insert_hanging_max_angle_rad =
      3.14159265358979323846 / 6;  ///< a held item whose free end lies within this angle of the
                                   ///< tool axis hangs from the hand (rad)
  double pour_side_grasp_max_cos = 0.8;  ///< a held source whose tool axis makes a cosine below
                                         ///< this with the vertical is held by a side grasp (1)
  double pour_neighbour_margin_m =
      0.01;  ///< the neighbours a pouring source clears lie within its footprint plus this (m)
  double pour_above_floor_m = 0.03;  ///< the upright source beside the receiver: its bottom this
                                     ///< far above what stands there ... (m)
  double pour_above_rim_m = 0.03;    ///< ... and its top this far above the receiver's rim (m)
  double pour_body_clearance_m =
      0.015;  ///< the tilted source's body clears the neighbours beneath by this (m)
  double pour_hand_length_m =
      0.25;  ///< pour hand check: the hand and wrist reach this far behind the tcp ... (m)
  double pour_hand_sample_step_m = 0.025;  ///< ... sampled every this far (m)
  double pour_hand_rim_margin_m =
      0.06;  ///< pour hand check: no sample within the receiver's footprint plus this ... (m)
  double pour_hand_thickness_m =
      0.05;  ///< ... whose lower side (this far below the sample) ... (m)
  double pour_hand_above_rim_m = 0.01;  ///< ... is less than this above the receiver's rim (m)
  double place_clear_corridor_m =
      0.06;  ///< after a release: the neighbours the hand clears lie this near it ... (m)
  double place_clear_above_m = 0.08;  ///< ... and it rises this far above them (m)
  double board_spot_x_ratio =
      0.3;  ///< the spots on a board: its middle and this fraction of its length either way ... (1)
  double board_spot_y_ratio = 0.25;  ///< ... and this fraction of its width either way (1)
  double board_neighbour_height_m =
      0.15;  ///< what lies on a board: centres within this height of its top (m)
  double square_footprint_tolerance_m = 0.005;  ///< a box whose footprint sides differ by less than
                                                ///< this is square (turned by quarter turns) (m)
  double side_grasp_inset_m =
      0.005;  ///< side grasps: the tcp this far past the object's centre (m)
  double side_grasp_below_top_m =
      0.03;  ///< side grasps: the tcp at least this far below the object's top ... (m)
  double side_grasp_min_height_m = 0.035;  ///< ... at least this far above its bottom ... (m)
  double side_grasp_height_ratio = 0.55;   ///< ... else at this fraction of its height (1)
  double long_grasp_roll_raise_m =
      0.006;                             ///< a rolled grasp of a long item is raised this much (m)
  double cylinder_lean_raise_m = 0.008;  ///< a leaning top grasp of a cylinder is raised this much
                                         ///< (the pads' lower corners) (m)
  double held_corridor_margin_m = 0.03;  ///< a transport with an object held clears the neighbours
                                         ///< within its footprint plus this (m)
  double pour_min_tilt_rad = 60.0 * 3.14159265358979323846 /
                             180.0;  ///< executor: a source tilted more than this pours (rad)
  double pour_needed_s = 0.5;  ///< executor: a pour succeeds when the tilted opening stays over the
                               ///< receiver this long (s)
  double pour_max_height_m =
      0.20;  ///< executor: highest opening above the receiver's that still pours into it (m)
  double pour_over_opening_margin_m = 0.01;  ///< executor: the opening counts as over the receiver
                                             ///< within its opening's radius plus this ... (m)
  double pour_below_opening_m = 0.005;  ///< ... and at most this below the receiver's opening (m)
  double stir_needed_m = 0.04;  ///< executor: a stir succeeds when the spoon's tip moved this far
                                ///< inside the container (m)
  double container_inside_tolerance_m =
      0.002;  ///< executor: a point this near a container's inner volume counts as inside it (m)
  double target_follow_max_m = 0.03;  ///< executor: a pick follows its target's perceived shift up
                                      ///< to this far (farther means re-plan) (m)
  double knocked_min_move_m = 0.02;   ///< executor: an object the action does not handle that moves
                                      ///< farther counts as knocked (m)
  double ik_step_per_iteration_rad =
      0.02;  ///< executor: the tracking IK moves the joints at most this far per iteration (rad)
  double ik_max_joint_jump_rad = 1.0;  ///< executor: a tracking IK solution jumping farther in a
                                       ///< joint is another branch and is not followed (rad)
  double track_lag_m_per_rad = 0.1;    ///< executor: the command's lag counts this many metres per
                                       ///< radian of orientation error (m/rad)
  double track_lag_scale_m = 0.005;    ///< executor: phase stopping: the DMP runs at half speed at
                                       ///< this lag, a tenth at three times it (m)
  double max_phase_stretch =
      4.0;  ///< executor: a segment takes at most this many times its duration (1)
  double settle_tolerance_m =
      0.0;  ///< executor: a segment's settling ends once the command and the tcp are this near
            ///< its goal ... (0: it lasts the executor's settle_s) (m)
  double settle_speed_m_s = 0.01;        ///< ... and the tcp moves slower than this (m/s)
  double gripper_still_speed_m_s = 0.0;  ///< executor: a gripper hold ends once the fingers move
                                         ///< slower than this ... (0: it lasts its hold time) (m/s)
  double gripper_still_s = 0.05;         ///< ... for this long (s)
  double gripper_hold_min_s =
      0.1;  ///< executor: a gripper hold lasts at least this long (at most its hold time) (s)
};

/// One tunable number: a field of SkillTuning with its description.
struct TuningParameter {
  std::string name;  ///< snake_case, the field's name and the YAML key
  std::string unit;  ///< "m", "rad", "s", "m/s", "rad/s", "m/rad", "1", "count"
  double default_value = 0.0;
  double min = 0.0;  ///< inclusive bounds
  double max = 0.0;
  std::string help;  ///< one line
  double SkillTuning::*field = nullptr;
};

/// Every parameter, in a stable order (the order --print-tuning prints).
const std::vector<TuningParameter>& skill_tuning_parameters();

}  // namespace foon::skills
